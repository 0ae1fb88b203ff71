#pragma once

// One pre-norm transformer block of DINOv2 (Oquab et al., 2023): x + ls1(attn(norm1(x))), then
// x + ls2(mlp(norm2(x))), with multi-head self-attention, a GELU MLP and learned per-channel
// layer scales. Names follow the official code (norm1, attn.qkv, attn.proj, ls1.gamma, norm2,
// mlp.fc1, mlp.fc2, ls2.gamma).

#include <torch/torch.h>

namespace rose::model {

class SelfAttentionImpl : public torch::nn::Module {
 public:
  SelfAttentionImpl(int dim, int num_heads);
  torch::Tensor forward(const torch::Tensor& tokens);  // [B, N, C] -> [B, N, C]

 private:
  int num_heads_;
  double scale_;
  torch::nn::Linear qkv_{nullptr}, proj_{nullptr};
};
TORCH_MODULE(SelfAttention);

class LayerScaleImpl : public torch::nn::Module {
 public:
  explicit LayerScaleImpl(int dim, double initial = 1.0);
  torch::Tensor forward(const torch::Tensor& x) { return x * gamma_; }

 private:
  torch::Tensor gamma_;
};
TORCH_MODULE(LayerScale);

class VitBlockImpl : public torch::nn::Module {
 public:
  VitBlockImpl(int dim, int num_heads, int mlp_ratio);
  torch::Tensor forward(const torch::Tensor& tokens);

 private:
  torch::nn::LayerNorm norm1_{nullptr}, norm2_{nullptr};
  SelfAttention attn_{nullptr};
  LayerScale ls1_{nullptr}, ls2_{nullptr};
  torch::nn::Linear fc1_{nullptr}, fc2_{nullptr};
};
TORCH_MODULE(VitBlock);

// DINOv2's LayerNorm (eps 1e-6).
torch::nn::LayerNorm make_vit_layer_norm(int dim);

}  // namespace rose::model
