#pragma once

// RAFT's residual block: two 3x3 convolutions with a norm and ReLU each, and a strided 1x1
// projection of the input when the shape changes. Parameter names follow the official code
// (conv1, conv2, norm1, norm2, norm3, downsample.0/1), so its state dicts load by name.

#include <torch/torch.h>

#include "rose/model/raft_stereo_config.h"

namespace rose::model {

class ResidualBlockImpl : public torch::nn::Module {
 public:
  ResidualBlockImpl(int in_planes, int planes, NormKind norm, int stride = 1);
  torch::Tensor forward(const torch::Tensor& x);

 private:
  torch::nn::Conv2d conv1_{nullptr}, conv2_{nullptr};
  torch::nn::AnyModule norm1_, norm2_;
  torch::nn::Sequential downsample_{nullptr};  // null when the shape is kept
};
TORCH_MODULE(ResidualBlock);

// Two residual blocks, the first with `stride`: one "layer" of RAFT's encoders.
torch::nn::Sequential make_residual_layer(int in_planes, int planes, NormKind norm, int stride);

}  // namespace rose::model
