#pragma once

// The frozen vision foundation model of RoSe: Depth Anything V2's encoder (DINOv2, `pretrained`)
// and the DPT layers RoSe reuses (`depth_head`), with the input handling of the released code:
// both views in one batch, resized to 7/8 so the 14-px patch grid lands at 1/16 of the image,
// and no gradients.

#include <torch/torch.h>

#include <filesystem>
#include <string>
#include <vector>

#include "rose/model/dpt_features.h"
#include "rose/model/foundation_model_config.h"
#include "rose/model/state_dict.h"
#include "rose/model/vision_transformer.h"

namespace rose::model {

// Depth Anything V2 up to its DPT features; its state dict is that of a Depth Anything V2 file
// without the decoder's unused parts.
class DepthAnythingEncoderImpl : public torch::nn::Module {
 public:
  explicit DepthAnythingEncoderImpl(const FoundationModelConfig& config);

  // images [B, 3, H, W] with H, W multiples of 14, ImageNet-normalised RGB -> features at 1/4,
  // 1/8, 1/16, 1/32 of the (resized) image, `features` channels each, finest first.
  std::vector<torch::Tensor> forward(const torch::Tensor& images);

 private:
  FoundationModelConfig config_;
  VisionTransformer pretrained_{nullptr};
  DptFeatures depth_head_{nullptr};
};
TORCH_MODULE(DepthAnythingEncoder);

// The released code's `backbone` (its child is `model`): resizes, runs without gradients.
class FoundationBackboneImpl : public torch::nn::Module {
 public:
  explicit FoundationBackboneImpl(const FoundationModelConfig& config);

  // images [B, 3, H, W], H and W multiples of 16 -> features at 1/4, 1/8, 1/16, 1/32 of H x W.
  std::vector<torch::Tensor> forward(const torch::Tensor& images);

  DepthAnythingEncoder& model() { return model_; }

 private:
  DepthAnythingEncoder model_{nullptr};
};
TORCH_MODULE(FoundationBackbone);

// `weights` without the DPT decoder parts DepthAnythingEncoder does not build, found by name under
// `head_prefix` ("depth_head." in a Depth Anything V2 file, "backbone.model.depth_head." in a
// RoSe checkpoint); how many were left out goes to `left_out` when given.
StateDict without_unused_dpt_weights(const StateDict& weights, const std::string& head_prefix,
                                     std::size_t* left_out = nullptr);

// Loads depth_anything_v2_vit{s,b,l}.pth as downloaded (a "module." prefix is dropped) into
// `encoder`. Throws FileError naming
// the file, or std::runtime_error listing every mismatch.
void load_depth_anything_weights(DepthAnythingEncoder& encoder, const std::filesystem::path& path);

}  // namespace rose::model
