#pragma once

// RoSe's Fourier degradation suppression (paper §III-A): the features' 2-D spectrum per channel,
// its amplitude filtered by a 1x1 convolution across channels (the weather "style"), its phase
// (the structure) kept, and back by the inverse FFT. The released code comments the filter out,
// so there the block returns its input; `filter_amplitude = false` is that variant. Either way
// the convolution is a parameter (conv_layer), so both load the same state dicts.

#include <torch/torch.h>

namespace rose::model {

class FourierAmplitudeFilterImpl : public torch::nn::Module {
 public:
  FourierAmplitudeFilterImpl(int channels, bool filter_amplitude);
  torch::Tensor forward(const torch::Tensor& x);

 private:
  bool filter_amplitude_;
  torch::nn::Conv2d conv_layer_{nullptr};
};
TORCH_MODULE(FourierAmplitudeFilter);

}  // namespace rose::model
