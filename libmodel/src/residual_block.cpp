#include "rose/model/residual_block.h"

#include "rose/model/norm_layer.h"

namespace rose::model {

namespace nn = torch::nn;

ResidualBlockImpl::ResidualBlockImpl(int in_planes, int planes, NormKind norm, int stride) {
  conv1_ = register_module(
      "conv1", nn::Conv2d(nn::Conv2dOptions(in_planes, planes, 3).padding(1).stride(stride)));
  conv2_ = register_module("conv2", nn::Conv2d(nn::Conv2dOptions(planes, planes, 3).padding(1)));
  norm1_ = make_norm(norm, planes);
  norm2_ = make_norm(norm, planes);
  register_module("norm1", norm1_.ptr());
  register_module("norm2", norm2_.ptr());
  if (stride != 1 || in_planes != planes) {
    // The official block registers its third norm twice, as norm3 and inside downsample, so its
    // state dicts carry both names for the same tensors.
    nn::AnyModule norm3 = make_norm(norm, planes);
    register_module("norm3", norm3.ptr());
    downsample_ = register_module(
        "downsample",
        nn::Sequential(nn::Conv2d(nn::Conv2dOptions(in_planes, planes, 1).stride(stride)), norm3));
  }
}

torch::Tensor ResidualBlockImpl::forward(const torch::Tensor& x) {
  // In place, as the official blocks do: each ReLU writes over a fresh tensor, which saves an
  // allocation and a pass over memory at full and half resolution.
  torch::Tensor y = norm1_.forward(conv1_->forward(x)).relu_();
  y = norm2_.forward(conv2_->forward(y)).relu_();
  return ((downsample_ ? downsample_->forward(x) : x) + y).relu_();
}

nn::Sequential make_residual_layer(int in_planes, int planes, NormKind norm, int stride) {
  return nn::Sequential(ResidualBlock(in_planes, planes, norm, stride),
                        ResidualBlock(planes, planes, norm, 1));
}

}  // namespace rose::model
