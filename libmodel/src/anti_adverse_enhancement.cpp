#include "rose/model/anti_adverse_enhancement.h"

namespace rose::model {

namespace nn = torch::nn;

AntiAdverseEnhancementImpl::AntiAdverseEnhancementImpl(int channels, bool filter_amplitude) {
  // The released nesting, kept for its state-dict names: two modules that only hold others.
  const auto combined = register_module("dnc_block_combined", std::make_shared<nn::Module>());
  const auto selective_holder =
      combined->register_module("SEMBlock", std::make_shared<nn::Module>());
  selective_ = SelectiveKernelConv(channels, channels);
  selective_holder->register_module("maxpool_conv", nn::Sequential(selective_));
  channel_attention_ =
      combined->register_module("channel_attention", ChannelAttention(2 * channels));
  fourier_ = register_module("fgm_block", FourierAmplitudeFilter(2 * channels, filter_amplitude));
  const auto conv = [](int in, int out) {
    return nn::Conv2d(nn::Conv2dOptions(in, out, 3).padding(1).bias(false));
  };
  conv_layer_ = register_module(
      "conv_layer", nn::Sequential(conv(2 * channels, channels), nn::InstanceNorm2d(channels),
                                   nn::ReLU(), conv(channels, channels)));
}

torch::Tensor AntiAdverseEnhancementImpl::forward(const torch::Tensor& x) {
  const torch::Tensor combined =
      channel_attention_->forward(torch::cat({x, selective_->forward(x)}, 1));
  return conv_layer_->forward(fourier_->forward(combined));
}

}  // namespace rose::model
