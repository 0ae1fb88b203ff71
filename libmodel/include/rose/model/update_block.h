#pragma once

// RAFT-Stereo's multi-level update block (the official BasicMultiUpdateBlock): one ConvGRU per
// level, coarse levels fed by the pooled finer state and finer levels by the interpolated coarser
// one; the finest level also takes the motion features and gives the flow update (flow_head) and
// the convex-upsampling weights (mask).

#include <torch/torch.h>

#include <vector>

#include "rose/model/conv_gru.h"
#include "rose/model/motion_encoder.h"
#include "rose/model/raft_stereo_config.h"

namespace rose::model {

// The context through each level's gate convolutions: {cz, cr, cq} per level.
using GateContext = std::vector<std::vector<torch::Tensor>>;

struct UpdateSteps {
  bool level08 = true, level16 = true, level32 = true;
};

class UpdateBlockImpl : public torch::nn::Module {
 public:
  explicit UpdateBlockImpl(const RaftStereoConfig& config);

  // Updates the hidden states `net` (finest first) in place for the chosen levels.
  void update_states(std::vector<torch::Tensor>& net, const GateContext& context,
                     const torch::Tensor& correlation, const torch::Tensor& flow,
                     const UpdateSteps& steps);
  // The flow update and the upsampling mask (scaled by 0.25) from the finest state.
  std::pair<torch::Tensor, torch::Tensor> heads(const torch::Tensor& finest_state);

 private:
  int levels_;
  MotionEncoder encoder_{nullptr};
  ConvGru gru08_{nullptr}, gru16_{nullptr}, gru32_{nullptr};
  torch::nn::Sequential flow_head_{nullptr};
  torch::nn::Sequential mask_{nullptr};
};
TORCH_MODULE(UpdateBlock);

}  // namespace rose::model
