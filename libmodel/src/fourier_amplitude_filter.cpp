#include "rose/model/fourier_amplitude_filter.h"

namespace rose::model {

namespace nn = torch::nn;

FourierAmplitudeFilterImpl::FourierAmplitudeFilterImpl(int channels, bool filter_amplitude)
    : filter_amplitude_(filter_amplitude) {
  conv_layer_ = register_module("conv_layer",
                                nn::Conv2d(nn::Conv2dOptions(channels, channels, 1).bias(false)));
}

torch::Tensor FourierAmplitudeFilterImpl::forward(const torch::Tensor& x) {
  if (!filter_amplitude_) return x;
  const torch::Tensor spectrum = torch::fft::fftn(x, c10::nullopt, std::vector<int64_t>{-2, -1});
  const torch::Tensor amplitude = torch::abs(spectrum);
  // The new amplitude times the unit phasor F / |F|: the same as rebuilding from angle(), without
  // angle()'s undefined gradient at |F| = 0.
  constexpr double kEpsilon = 1e-12;
  const torch::Tensor phasor = spectrum / (amplitude + kEpsilon);
  const torch::Tensor filtered = phasor * conv_layer_->forward(amplitude);
  return torch::real(torch::fft::ifftn(filtered, c10::nullopt, std::vector<int64_t>{-2, -1}));
}

}  // namespace rose::model
