#include "rose/model/vit_block.h"

#include <cmath>

namespace rose::model {

namespace nn = torch::nn;

SelfAttentionImpl::SelfAttentionImpl(int dim, int num_heads)
    : num_heads_(num_heads), scale_(1.0 / std::sqrt(static_cast<double>(dim / num_heads))) {
  qkv_ = register_module("qkv", nn::Linear(dim, 3 * dim));
  proj_ = register_module("proj", nn::Linear(dim, dim));
}

torch::Tensor SelfAttentionImpl::forward(const torch::Tensor& tokens) {
  const int64_t batch = tokens.size(0), count = tokens.size(1), channels = tokens.size(2);
  const torch::Tensor qkv = qkv_->forward(tokens)
                                .reshape({batch, count, 3, num_heads_, channels / num_heads_})
                                .permute({2, 0, 3, 1, 4});
  const torch::Tensor attention =
      torch::softmax(torch::matmul(qkv[0] * scale_, qkv[1].transpose(-2, -1)), -1);
  return proj_->forward(
      torch::matmul(attention, qkv[2]).transpose(1, 2).reshape({batch, count, channels}));
}

LayerScaleImpl::LayerScaleImpl(int dim, double initial) {
  gamma_ = register_parameter("gamma", torch::full({dim}, initial));
}

nn::LayerNorm make_vit_layer_norm(int dim) {
  return nn::LayerNorm(nn::LayerNormOptions({dim}).eps(1e-6));
}

VitBlockImpl::VitBlockImpl(int dim, int num_heads, int mlp_ratio) {
  norm1_ = register_module("norm1", make_vit_layer_norm(dim));
  attn_ = register_module("attn", SelfAttention(dim, num_heads));
  ls1_ = register_module("ls1", LayerScale(dim));
  norm2_ = register_module("norm2", make_vit_layer_norm(dim));
  const auto mlp = register_module("mlp", std::make_shared<nn::Module>());
  fc1_ = mlp->register_module("fc1", nn::Linear(dim, dim * mlp_ratio));
  fc2_ = mlp->register_module("fc2", nn::Linear(dim * mlp_ratio, dim));
  ls2_ = register_module("ls2", LayerScale(dim));
}

torch::Tensor VitBlockImpl::forward(const torch::Tensor& tokens) {
  torch::Tensor x = tokens + ls1_->forward(attn_->forward(norm1_->forward(tokens)));
  const torch::Tensor hidden = torch::gelu(fc1_->forward(norm2_->forward(x)));
  return x + ls2_->forward(fc2_->forward(hidden));
}

}  // namespace rose::model
