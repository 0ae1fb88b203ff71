#include "rose/model/context_encoder.h"

#include "rose/model/residual_block.h"

namespace rose::model {

namespace nn = torch::nn;

ContextEncoderImpl::ContextEncoderImpl(const std::vector<std::array<int, 3>>& output_dims,
                                       NormKind norm, int downsample)
    : trunk_(*this, norm, downsample) {
  layer4_ = register_module("layer4", make_residual_layer(128, 128, norm, 2));
  layer5_ = register_module("layer5", make_residual_layer(128, 128, norm, 2));
  outputs08_ = nn::ModuleList();
  outputs16_ = nn::ModuleList();
  outputs32_ = nn::ModuleList();
  for (const std::array<int, 3>& dims : output_dims) {
    outputs08_->push_back(nn::Sequential(ResidualBlock(128, 128, norm, 1),
                                         nn::Conv2d(nn::Conv2dOptions(128, dims[2], 3).padding(1))));
    outputs16_->push_back(nn::Sequential(ResidualBlock(128, 128, norm, 1),
                                         nn::Conv2d(nn::Conv2dOptions(128, dims[1], 3).padding(1))));
    outputs32_->push_back(nn::Conv2d(nn::Conv2dOptions(128, dims[0], 3).padding(1)));
  }
  register_module("outputs08", outputs08_);
  register_module("outputs16", outputs16_);
  register_module("outputs32", outputs32_);
}

namespace {

std::vector<torch::Tensor> apply_heads(nn::ModuleList& heads, const torch::Tensor& x) {
  std::vector<torch::Tensor> outputs;
  for (const auto& head : *heads) {
    if (auto sequential = head->as<nn::Sequential>()) outputs.push_back(sequential->forward(x));
    else outputs.push_back(head->as<nn::Conv2d>()->forward(x));
  }
  return outputs;
}

}  // namespace

ContextFeatures ContextEncoderImpl::forward(const torch::Tensor& input, int num_layers,
                                            bool dual_input) {
  ContextFeatures features;
  torch::Tensor x = trunk_.forward(input);
  if (dual_input) {
    features.trunk = x;
    x = x.slice(0, 0, x.size(0) / 2);
  }
  features.levels.push_back(apply_heads(outputs08_, x));
  if (num_layers == 1) return features;
  const torch::Tensor y = layer4_->forward(x);
  features.levels.push_back(apply_heads(outputs16_, y));
  if (num_layers == 2) return features;
  const torch::Tensor z = layer5_->forward(y);
  features.levels.push_back(apply_heads(outputs32_, z));
  return features;
}

}  // namespace rose::model
