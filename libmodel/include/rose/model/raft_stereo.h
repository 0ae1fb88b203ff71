#pragma once

// RAFT-Stereo (Lipson, Teed, Deng, 3DV 2021) in LibTorch, built as the official implementation
// (princeton-vl/RAFT-Stereo, core/) builds it, with its module and parameter names, so that its
// state dicts load by name and its outputs can be compared number for number.

#include <torch/torch.h>

#include "rose/model/context_encoder.h"
#include "rose/model/feature_encoder.h"
#include "rose/model/raft_stereo_config.h"
#include "rose/model/recurrent_refinement.h"

namespace rose::model {

class RaftStereoImpl : public torch::nn::Module {
 public:
  explicit RaftStereoImpl(const RaftStereoConfig& config = {});

  // Images [B, 3, H, W] in 0..255 (RGB), H and W multiples of 2^(n_downsample + 2) at least; the
  // official code pads to 32. `test_mode` upsamples only the last iteration.
  RaftStereoOutput forward(const torch::Tensor& left, const torch::Tensor& right,
                           int iterations = 12, bool test_mode = false,
                           const torch::Tensor& initial_flow = torch::Tensor());

  const RaftStereoConfig& config() const { return config_; }

 private:
  RaftStereoConfig config_;
  ContextEncoder cnet_{nullptr};
  RecurrentRefinement refinement_;
  FeatureEncoder fnet_{nullptr};          // separate matching encoder
  torch::nn::Sequential conv2_{nullptr};  // or the head on the shared backbone
};
TORCH_MODULE(RaftStereo);

}  // namespace rose::model
