#include "rose/model/channel_attention.h"

namespace rose::model {

namespace nn = torch::nn;

ChannelAttentionImpl::ChannelAttentionImpl(int channels, int reduction) {
  excitation_ = register_module(
      "excitation", nn::Sequential(nn::Linear(channels, channels / reduction), nn::ReLU(),
                                   nn::Linear(channels / reduction, channels), nn::Sigmoid()));
}

torch::Tensor ChannelAttentionImpl::forward(const torch::Tensor& x) {
  const torch::Tensor means = x.mean({2, 3});
  return x * excitation_->forward(means).view({x.size(0), x.size(1), 1, 1});
}

}  // namespace rose::model
