#include "rose/model/vision_transformer.h"

#include <algorithm>

namespace rose::model {

namespace nn = torch::nn;
namespace F = torch::nn::functional;

VisionTransformerImpl::VisionTransformerImpl(const FoundationModelConfig& config)
    : config_(config) {
  config_.validate();
  const int dim = config_.embed_dim;
  cls_token_ = register_parameter("cls_token", torch::zeros({1, 1, dim}));
  pos_embed_ = register_parameter(
      "pos_embed", torch::zeros({1, config_.position_grid * config_.position_grid + 1, dim}));
  // Used by DINOv2's masked training only; here for its name in the weights.
  mask_token_ = register_parameter("mask_token", torch::zeros({1, dim}));
  const auto patch_embed = register_module("patch_embed", std::make_shared<nn::Module>());
  patch_proj_ = patch_embed->register_module(
      "proj", nn::Conv2d(nn::Conv2dOptions(3, dim, config_.patch_size).stride(config_.patch_size)));
  blocks_ = nn::ModuleList();
  for (int i = 0; i < config_.depth; ++i)
    blocks_->push_back(VitBlock(dim, config_.num_heads, config_.mlp_ratio));
  register_module("blocks", blocks_);
  norm_ = register_module("norm", make_vit_layer_norm(dim));
}

torch::Tensor VisionTransformerImpl::position_embedding(int64_t rows, int64_t cols) const {
  const int64_t grid = config_.position_grid, dim = config_.embed_dim;
  if (rows == grid && cols == grid) return pos_embed_;
  // The official offset: it keeps floor(grid * factor) at the wanted size despite rounding.
  constexpr double kOffset = 0.1;
  const torch::Tensor patches =
      pos_embed_.slice(1, 1).reshape({1, grid, grid, dim}).permute({0, 3, 1, 2});
  const torch::Tensor resized = F::interpolate(
      patches, F::InterpolateFuncOptions()
                   .scale_factor(std::vector<double>{
                       (static_cast<double>(rows) + kOffset) / static_cast<double>(grid),
                       (static_cast<double>(cols) + kOffset) / static_cast<double>(grid)})
                   .mode(torch::kBicubic)
                   .align_corners(false)
                   .recompute_scale_factor(false));
  TORCH_CHECK(resized.size(2) == rows && resized.size(3) == cols, "position embedding resized to ",
              resized.sizes(), ", not ", rows, "x", cols);
  return torch::cat(
      {pos_embed_.slice(1, 0, 1), resized.permute({0, 2, 3, 1}).reshape({1, -1, dim})}, 1);
}

std::vector<torch::Tensor> VisionTransformerImpl::intermediate_layers(
    const torch::Tensor& images, const std::vector<int>& taps) {
  const int64_t rows = images.size(2) / config_.patch_size;
  const int64_t cols = images.size(3) / config_.patch_size;
  torch::Tensor x = patch_proj_->forward(images).flatten(2).transpose(1, 2);
  x = torch::cat({cls_token_.expand({x.size(0), -1, -1}), x}, 1) + position_embedding(rows, cols);
  std::vector<torch::Tensor> outputs;
  const int last = *std::max_element(taps.begin(), taps.end());
  for (int i = 0; i <= last; ++i) {
    x = blocks_[i]->as<VitBlock>()->forward(x);
    if (std::find(taps.begin(), taps.end(), i) != taps.end())
      outputs.push_back(norm_->forward(x).slice(1, 1));
  }
  return outputs;
}

}  // namespace rose::model
