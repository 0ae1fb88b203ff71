#pragma once

// The RoSe network (Wang et al., "RoSe: Robust Self-supervised Stereo Matching under Adverse
// Weather Conditions", §III-A): RAFT-Stereo whose context and matching encoders fuse the features
// of a frozen Depth Anything V2 encoder, with the Anti-Adverse Feature Enhancement Module on the
// matching features. Module names follow the released code (models/robust_raft.py: backbone,
// cnet, fnet, enhance_block, update_block, context_zqr_convs), so its checkpoints load by name.

#include <torch/torch.h>

#include "rose/model/anti_adverse_enhancement.h"
#include "rose/model/foundation_model.h"
#include "rose/model/fused_context_encoder.h"
#include "rose/model/matching_encoder.h"
#include "rose/model/recurrent_refinement.h"
#include "rose/model/rose_config.h"

namespace rose::model {

struct RoseOutput : RaftStereoOutput {
  torch::Tensor left_features, right_features;  // matching features (after AFEM when it ran)
};

class RoseNetworkImpl : public torch::nn::Module {
 public:
  explicit RoseNetworkImpl(const RoseConfig& config = {});

  // Images [B, 3, H, W], RGB in [0, 1] normalised by the ImageNet mean and std (see
  // imagenet_normalized), H and W multiples of 32. `enhance` runs AFEM on the matching features
  // (always at test time; the training steps choose per branch).
  RoseOutput forward(const torch::Tensor& left, const torch::Tensor& right, int iterations = 16,
                     bool test_mode = false, bool enhance = true,
                     const torch::Tensor& initial_flow = torch::Tensor());

  // The matching features of both views as AFEM receives them, without the recurrent
  // refinement: [B, C, H/4, W/4] each.
  std::pair<torch::Tensor, torch::Tensor> matching_features(const torch::Tensor& left,
                                                            const torch::Tensor& right);
  // AFEM on matching features; the network must have it (config().enhancement).
  torch::Tensor enhance(const torch::Tensor& features);

  const RoseConfig& config() const { return config_; }
  // See RecurrentRefinement::set_tempered_upsampling (a training choice of the released code).
  void set_tempered_upsampling(bool on) { refinement_.set_tempered_upsampling(on); }
  FoundationBackbone& backbone() { return backbone_; }

 private:
  RoseConfig config_;
  FoundationBackbone backbone_{nullptr};
  AntiAdverseEnhancement enhance_block_{nullptr};
  FusedContextEncoder cnet_{nullptr};
  RecurrentRefinement refinement_;
  MatchingEncoder fnet_{nullptr};
};
TORCH_MODULE(RoseNetwork);

// 8-bit RGB values [B, 3, H, W] (0..255) -> the network's input convention.
torch::Tensor imagenet_normalized(const torch::Tensor& rgb_0_255);

}  // namespace rose::model
