#pragma once

// RAFT's feature encoder (the official BasicEncoder): a 7x7 stem and three residual layers down to
// 1/2^downsample, then a 1x1 projection. RAFT-Stereo runs it on both views with instance norm to
// get the matching features.

#include <torch/torch.h>

#include <vector>

#include "rose/model/raft_stereo_config.h"

namespace rose::model {

// The stem and the three residual layers shared by both encoders.
struct EncoderTrunk {
  torch::nn::Conv2d conv1{nullptr};
  torch::nn::AnyModule norm1;
  torch::nn::Sequential layer1{nullptr}, layer2{nullptr}, layer3{nullptr};

  // Registers the parts under the official names on `owner`.
  EncoderTrunk(torch::nn::Module& owner, NormKind norm, int downsample);
  torch::Tensor forward(const torch::Tensor& x);
};

class FeatureEncoderImpl : public torch::nn::Module {
 public:
  FeatureEncoderImpl(int output_dim, NormKind norm, int downsample);
  torch::Tensor forward(const torch::Tensor& x);
  // Both views in one batch, split again: what the official forward does with a list.
  std::vector<torch::Tensor> forward_views(const torch::Tensor& left, const torch::Tensor& right);

 private:
  EncoderTrunk trunk_;
  torch::nn::Conv2d conv2_{nullptr};
};
TORCH_MODULE(FeatureEncoder);

}  // namespace rose::model
