#pragma once

// The part of Depth Anything V2's DPT head that RoSe reuses: per tapped transformer block, the
// patch tokens as a feature map, a 1x1 projection, a resize to 1/4 (transposed conv, 4x), 1/8
// (2x), 1/16 (identity) or 1/32 (3x3 stride-2 conv) of the input, and a 3x3 convolution to
// `features` channels (scratch.layerN_rn). The fusion blocks and depth output of the head are
// not built; their weights are left out by name when a Depth Anything file is loaded.

#include <torch/torch.h>

#include <array>
#include <map>
#include <string>
#include <vector>

#include "rose/model/foundation_model_config.h"

namespace rose::model {

class DptFeaturesImpl : public torch::nn::Module {
 public:
  explicit DptFeaturesImpl(const FoundationModelConfig& config);

  // Four token maps [B, rows cols, C] -> features at 1/4, 1/8, 1/16, 1/32 (finest first).
  std::vector<torch::Tensor> forward(const std::vector<torch::Tensor>& tokens, int64_t rows,
                                     int64_t cols);

 private:
  torch::nn::ModuleList projects_{nullptr}, resize_layers_{nullptr};
  std::vector<torch::nn::Conv2d> layer_rn_;
};
TORCH_MODULE(DptFeatures);

// The state-dict prefixes, under the head, of the DPT parts RoSe does not use.
const std::vector<std::string>& unused_dpt_head_prefixes();

// Those parts' entries (names under the head, shapes of Depth Anything V2's fusion blocks and
// depth output for `features` channels), filled with zeros: what code that builds the whole head
// needs to load a state dict strictly. RoSe never runs them, so their values change nothing.
std::map<std::string, torch::Tensor> unused_dpt_head_placeholders(int features);

}  // namespace rose::model
