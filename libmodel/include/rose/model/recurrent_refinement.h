#pragma once

// RAFT-Stereo's recurrent part, shared by RAFT-Stereo and RoSe: the context through the GRU gate
// convolutions, the correlation pyramid of the matching features, the iterative updates of the
// flow and the convex upsampling. It registers `update_block` and `context_zqr_convs` on its
// owner, the official names.

#include <torch/torch.h>

#include <vector>

#include "rose/model/context_encoder.h"
#include "rose/model/raft_stereo_config.h"
#include "rose/model/update_block.h"

namespace rose::model {

struct RaftStereoOutput {
  torch::Tensor low_resolution_flow;  // [B, 2, H / f, W / f] of the last iteration
  std::vector<torch::Tensor> flows;   // [B, 1, H, W] per iteration (only the last in test mode)
  // Disparity (positive, left to right) of the last iteration: -flows.back().
  torch::Tensor disparity() const { return -flows.back(); }
};

// Each fine pixel a convex combination of its coarse pixel's 3x3 neighbourhood: flow [B, D, h, w]
// and mask [B, 9 f f, h, w] -> [B, D, f h, f w].
// `temperature` divides the mask's logits before the softmax.
torch::Tensor convex_upsample(const torch::Tensor& flow, const torch::Tensor& mask, int factor,
                              double temperature = 1.0);

class RecurrentRefinement {
 public:
  RecurrentRefinement(torch::nn::Module& owner, const RaftStereoConfig& config);

  // `context.levels` from a context encoder (finest first), matching features of both views at
  // 1/2^n_downsample. `test_mode` upsamples only the last iteration.
  RaftStereoOutput forward(const ContextFeatures& context, const torch::Tensor& left_features,
                           const torch::Tensor& right_features, int iterations, bool test_mode,
                           const torch::Tensor& initial_flow);

  // The released RoSe training forward softens iteration i's upsampling mask by the temperature
  // 1 + 1/exp(i - 1) (i from 0); test-mode forwards never do.
  void set_tempered_upsampling(bool on) { tempered_upsampling_ = on; }

 private:
  RaftStereoConfig config_;
  bool tempered_upsampling_ = false;
  UpdateBlock update_block_{nullptr};
  torch::nn::ModuleList context_zqr_convs_{nullptr};
};

}  // namespace rose::model
