#include "rose/model/fused_context_encoder.h"

#include "rose/model/residual_block.h"

namespace rose::model {

namespace nn = torch::nn;

FusedContextEncoderImpl::FusedContextEncoderImpl(const std::vector<std::array<int, 3>>& output_dims,
                                                 NormKind norm, int vfm_channels, bool with_cnn) {
  constexpr int kCnnChannels = 128;
  if (with_cnn) {
    trunk_.emplace(*this, norm, /*downsample=*/2);
    layer4_ = register_module("layer4", make_residual_layer(kCnnChannels, kCnnChannels, norm, 2));
    layer5_ = register_module("layer5", make_residual_layer(kCnnChannels, kCnnChannels, norm, 2));
  }
  const int channels = vfm_channels + (with_cnn ? kCnnChannels : 0);
  constexpr const char* kScales[] = {"04", "08", "16"};
  for (int level = 0; level < 3; ++level) {
    fusions_[level] =
        register_module(std::string("vfm_") + kScales[level],
                        nn::Sequential(nn::Conv2d(nn::Conv2dOptions(channels, 128, 3).padding(1)),
                                       nn::InstanceNorm2d(128), nn::ReLU()));
    heads_[level] = register_module(std::string("outputs") + kScales[level],
                                    make_context_heads(output_dims, norm, level));
  }
}

ContextFeatures FusedContextEncoderImpl::forward(const torch::Tensor& image,
                                                 const std::vector<torch::Tensor>& vfm,
                                                 int num_layers) {
  std::array<torch::Tensor, 3> cnn;
  if (trunk_) {
    cnn[0] = trunk_->forward(image);
    if (num_layers > 1) cnn[1] = layer4_->forward(cnn[0]);
    if (num_layers > 2) cnn[2] = layer5_->forward(cnn[1]);
  }
  ContextFeatures features;
  for (int level = 0; level < num_layers; ++level) {
    const torch::Tensor input = trunk_ ? torch::cat({cnn[level], vfm[level]}, 1) : vfm[level];
    const torch::Tensor fused = fusions_[level]->forward(input);
    features.levels.push_back(apply_context_heads(heads_[level], fused));
  }
  return features;
}

}  // namespace rose::model
