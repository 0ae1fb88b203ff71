#pragma once

// Squeeze-and-excitation channel attention (Hu et al., CVPR 2018): each channel scaled by a
// sigmoid gate computed from the channel means through a bottleneck MLP (channels / reduction).
// Names follow RoSe's released code (excitation.0, excitation.2).

#include <torch/torch.h>

namespace rose::model {

class ChannelAttentionImpl : public torch::nn::Module {
 public:
  explicit ChannelAttentionImpl(int channels, int reduction = 16);
  torch::Tensor forward(const torch::Tensor& x);

 private:
  torch::nn::Sequential excitation_{nullptr};
};
TORCH_MODULE(ChannelAttention);

}  // namespace rose::model
