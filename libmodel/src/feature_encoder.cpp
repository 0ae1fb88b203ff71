#include "rose/model/feature_encoder.h"

#include "rose/model/norm_layer.h"
#include "rose/model/residual_block.h"

namespace rose::model {

namespace nn = torch::nn;

EncoderTrunk::EncoderTrunk(nn::Module& owner, NormKind norm, int downsample) {
  norm1 = make_norm(norm, 64, 8);  // the stem's group norm has 8 groups
  owner.register_module("norm1", norm1.ptr());
  conv1 = owner.register_module(
      "conv1", nn::Conv2d(nn::Conv2dOptions(3, 64, 7).stride(1 + (downsample > 2)).padding(3)));
  layer1 = owner.register_module("layer1", make_residual_layer(64, 64, norm, 1));
  layer2 = owner.register_module("layer2", make_residual_layer(64, 96, norm, 1 + (downsample > 1)));
  layer3 =
      owner.register_module("layer3", make_residual_layer(96, 128, norm, 1 + (downsample > 0)));
}

torch::Tensor EncoderTrunk::forward(const torch::Tensor& x) {
  torch::Tensor y = norm1.forward(conv1->forward(x)).relu_();
  return layer3->forward(layer2->forward(layer1->forward(y)));
}

FeatureEncoderImpl::FeatureEncoderImpl(int output_dim, NormKind norm, int downsample)
    : trunk_(*this, norm, downsample) {
  conv2_ = register_module("conv2", nn::Conv2d(nn::Conv2dOptions(128, output_dim, 1)));
}

torch::Tensor FeatureEncoderImpl::forward(const torch::Tensor& x) {
  return conv2_->forward(trunk_.forward(x));
}

std::vector<torch::Tensor> FeatureEncoderImpl::forward_views(const torch::Tensor& left,
                                                             const torch::Tensor& right) {
  return forward(torch::cat({left, right}, 0)).split(left.size(0), 0);
}

}  // namespace rose::model
