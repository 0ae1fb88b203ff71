#include "rose/model/context_encoder.h"

#include "rose/model/residual_block.h"

namespace rose::model {

namespace nn = torch::nn;

nn::ModuleList make_context_heads(const std::vector<std::array<int, 3>>& output_dims, NormKind norm,
                                  int level) {
  nn::ModuleList heads;
  for (const std::array<int, 3>& dims : output_dims) {
    // output_dims run coarsest first, as the official arguments do.
    const nn::Conv2d conv(nn::Conv2dOptions(128, dims[2 - level], 3).padding(1));
    if (level < 2)
      heads->push_back(nn::Sequential(ResidualBlock(128, 128, norm, 1), conv));
    else
      heads->push_back(conv);
  }
  return heads;
}

std::vector<torch::Tensor> apply_context_heads(nn::ModuleList& heads, const torch::Tensor& x) {
  std::vector<torch::Tensor> outputs;
  for (const auto& head : *heads) {
    if (auto sequential = head->as<nn::Sequential>())
      outputs.push_back(sequential->forward(x));
    else
      outputs.push_back(head->as<nn::Conv2d>()->forward(x));
  }
  return outputs;
}

ContextEncoderImpl::ContextEncoderImpl(const std::vector<std::array<int, 3>>& output_dims,
                                       NormKind norm, int downsample)
    : trunk_(*this, norm, downsample) {
  layer4_ = register_module("layer4", make_residual_layer(128, 128, norm, 2));
  layer5_ = register_module("layer5", make_residual_layer(128, 128, norm, 2));
  outputs08_ = register_module("outputs08", make_context_heads(output_dims, norm, 0));
  outputs16_ = register_module("outputs16", make_context_heads(output_dims, norm, 1));
  outputs32_ = register_module("outputs32", make_context_heads(output_dims, norm, 2));
}

ContextFeatures ContextEncoderImpl::forward(const torch::Tensor& input, int num_layers,
                                            bool dual_input) {
  ContextFeatures features;
  torch::Tensor x = trunk_.forward(input);
  if (dual_input) {
    features.trunk = x;
    x = x.slice(0, 0, x.size(0) / 2);
  }
  features.levels.push_back(apply_context_heads(outputs08_, x));
  if (num_layers == 1) return features;
  const torch::Tensor y = layer4_->forward(x);
  features.levels.push_back(apply_context_heads(outputs16_, y));
  if (num_layers == 2) return features;
  const torch::Tensor z = layer5_->forward(y);
  features.levels.push_back(apply_context_heads(outputs32_, z));
  return features;
}

}  // namespace rose::model
