#pragma once

// DINOv2's vision transformer (the encoder of Depth Anything V2): 14x14 patches, a class token,
// learned position embeddings for a square grid, interpolated to the input's grid, and
// pre-norm blocks. Names follow the official code (cls_token, pos_embed, mask_token,
// patch_embed.proj, blocks.N, norm) so its weights load by name.

#include <torch/torch.h>

#include <vector>

#include "rose/model/foundation_model_config.h"
#include "rose/model/vit_block.h"

namespace rose::model {

class VisionTransformerImpl : public torch::nn::Module {
 public:
  explicit VisionTransformerImpl(const FoundationModelConfig& config);

  // The position embeddings of the class token and a rows x cols patch grid [1, 1 + rows cols, C]:
  // the learned grid resized bicubically by the official scale factors ((n + 0.1) / grid), not
  // to a size; the two give different numbers.
  torch::Tensor position_embedding(int64_t rows, int64_t cols) const;

  // images [B, 3, H, W] (H, W multiples of 14) -> the outputs of the blocks `taps`, after the
  // final norm, without the class token: [B, (H/14)(W/14), C] each.
  std::vector<torch::Tensor> intermediate_layers(const torch::Tensor& images,
                                                 const std::vector<int>& taps);

 private:
  FoundationModelConfig config_;
  torch::Tensor cls_token_, pos_embed_, mask_token_;
  torch::nn::Conv2d patch_proj_{nullptr};
  torch::nn::ModuleList blocks_{nullptr};
  torch::nn::LayerNorm norm_{nullptr};
};
TORCH_MODULE(VisionTransformer);

}  // namespace rose::model
