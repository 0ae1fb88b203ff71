#include "rose/model/matching_encoder.h"

#include "rose/model/residual_block.h"

namespace rose::model {

namespace nn = torch::nn;

MatchingEncoderImpl::MatchingEncoderImpl(int vfm_channels, int output_dim, bool with_cnn) {
  constexpr int kCnnChannels = 128;
  if (with_cnn) {
    conv1_ = register_module("conv1", nn::Conv2d(nn::Conv2dOptions(3, 64, 7).stride(2).padding(3)));
    norm1_ = register_module("norm1", nn::InstanceNorm2d(64));
    layer_1_ = register_module("layer_1", make_residual_layer(64, 64, NormKind::kInstance, 1));
    layer_2_ = register_module("layer_2", make_residual_layer(64, 96, NormKind::kInstance, 2));
    layer_3_ =
        register_module("layer_3", make_residual_layer(96, kCnnChannels, NormKind::kInstance, 1));
  }
  const int channels = vfm_channels + (with_cnn ? kCnnChannels : 0);
  final_output_ = register_module(
      "final_output",
      nn::Sequential(nn::Conv2d(nn::Conv2dOptions(channels, 256, 3).padding(1).bias(false)),
                     nn::InstanceNorm2d(256), nn::ReLU(nn::ReLUOptions(true)),
                     nn::Conv2d(nn::Conv2dOptions(256, output_dim, 1))));
}

torch::Tensor MatchingEncoderImpl::forward(const torch::Tensor& images,
                                           const torch::Tensor& vfm_quarter) {
  if (!conv1_) return final_output_->forward(vfm_quarter);
  torch::Tensor x = norm1_->forward(conv1_->forward(images)).relu_();
  x = layer_3_->forward(layer_2_->forward(layer_1_->forward(x)));
  return final_output_->forward(torch::cat({vfm_quarter, x}, 1));
}

}  // namespace rose::model
