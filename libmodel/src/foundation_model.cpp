#include "rose/model/foundation_model.h"

#include "rose/model/weights_file.h"

namespace rose::model {

namespace F = torch::nn::functional;

DepthAnythingEncoderImpl::DepthAnythingEncoderImpl(const FoundationModelConfig& config)
    : config_(config) {
  config_.validate();
  pretrained_ = register_module("pretrained", VisionTransformer(config_));
  depth_head_ = register_module("depth_head", DptFeatures(config_));
}

std::vector<torch::Tensor> DepthAnythingEncoderImpl::forward(const torch::Tensor& images) {
  const int64_t rows = images.size(2) / config_.patch_size;
  const int64_t cols = images.size(3) / config_.patch_size;
  const std::vector<int> taps(config_.taps.begin(), config_.taps.end());
  return depth_head_->forward(pretrained_->intermediate_layers(images, taps), rows, cols);
}

FoundationBackboneImpl::FoundationBackboneImpl(const FoundationModelConfig& config) {
  model_ = register_module("model", DepthAnythingEncoder(config));
}

std::vector<torch::Tensor> FoundationBackboneImpl::forward(const torch::Tensor& images) {
  TORCH_CHECK(images.size(2) % 16 == 0 && images.size(3) % 16 == 0,
              "the foundation model needs sizes that are multiples of 16, not ", images.sizes());
  torch::NoGradGuard no_grad;
  // 7/8 of a multiple of 16 is a multiple of 14: the patch grid is exactly 1/16 of the image.
  const torch::Tensor resized = F::interpolate(
      images, F::InterpolateFuncOptions()
                  .size(std::vector<int64_t>{images.size(2) * 7 / 8, images.size(3) * 7 / 8})
                  .mode(torch::kBilinear)
                  .align_corners(false));
  return model_->forward(resized);
}

StateDict without_unused_dpt_weights(const StateDict& weights, const std::string& head_prefix,
                                     std::size_t* left_out) {
  StateDict kept;
  std::size_t dropped = 0;
  for (const auto& [name, tensor] : weights) {
    bool unused = false;
    for (const std::string& part : unused_dpt_head_prefixes())
      unused = unused || name.rfind(head_prefix + part, 0) == 0;
    if (unused)
      ++dropped;
    else
      kept[name] = tensor;
  }
  if (left_out) *left_out = dropped;
  return kept;
}

void load_depth_anything_weights(DepthAnythingEncoder& encoder, const std::filesystem::path& path) {
  const StateDict weights = strip_common_prefix(read_torch_state_dict(path), "module.");
  load_state_dict(*encoder, without_unused_dpt_weights(weights, "depth_head."), path.string());
}

}  // namespace rose::model
