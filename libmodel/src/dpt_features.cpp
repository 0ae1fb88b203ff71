#include "rose/model/dpt_features.h"

namespace rose::model {

namespace nn = torch::nn;

DptFeaturesImpl::DptFeaturesImpl(const FoundationModelConfig& config) {
  const auto& channels = config.dpt_channels;
  projects_ = nn::ModuleList();
  for (const int out : channels)
    projects_->push_back(nn::Conv2d(nn::Conv2dOptions(config.embed_dim, out, 1)));
  register_module("projects", projects_);
  resize_layers_ = nn::ModuleList();
  resize_layers_->push_back(
      nn::ConvTranspose2d(nn::ConvTranspose2dOptions(channels[0], channels[0], 4).stride(4)));
  resize_layers_->push_back(
      nn::ConvTranspose2d(nn::ConvTranspose2dOptions(channels[1], channels[1], 2).stride(2)));
  resize_layers_->push_back(nn::Identity());
  resize_layers_->push_back(
      nn::Conv2d(nn::Conv2dOptions(channels[3], channels[3], 3).stride(2).padding(1)));
  register_module("resize_layers", resize_layers_);
  const auto scratch = register_module("scratch", std::make_shared<nn::Module>());
  for (int i = 0; i < 4; ++i)
    layer_rn_.push_back(scratch->register_module(
        "layer" + std::to_string(i + 1) + "_rn",
        nn::Conv2d(nn::Conv2dOptions(channels[i], config.features, 3).padding(1).bias(false))));
}

std::vector<torch::Tensor> DptFeaturesImpl::forward(const std::vector<torch::Tensor>& tokens,
                                                    int64_t rows, int64_t cols) {
  std::vector<torch::Tensor> features;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const torch::Tensor& t = tokens[i];
    torch::Tensor x = t.permute({0, 2, 1}).reshape({t.size(0), t.size(2), rows, cols});
    x = projects_[i]->as<nn::Conv2d>()->forward(x);
    if (i == 0)
      x = resize_layers_[0]->as<nn::ConvTranspose2d>()->forward(x);
    else if (i == 1)
      x = resize_layers_[1]->as<nn::ConvTranspose2d>()->forward(x);
    else if (i == 3)
      x = resize_layers_[3]->as<nn::Conv2d>()->forward(x);
    features.push_back(layer_rn_[i]->forward(x));
  }
  return features;
}

const std::vector<std::string>& unused_dpt_head_prefixes() {
  static const std::vector<std::string> prefixes{"scratch.refinenet1.",   "scratch.refinenet2.",
                                                 "scratch.refinenet3.",   "scratch.refinenet4.",
                                                 "scratch.output_conv1.", "scratch.output_conv2."};
  return prefixes;
}

std::map<std::string, torch::Tensor> unused_dpt_head_placeholders(int features) {
  std::map<std::string, torch::Tensor> entries;
  const auto convolution = [&](const std::string& name, int64_t out, int64_t in, int64_t kernel) {
    entries[name + ".weight"] = torch::zeros({out, in, kernel, kernel});
    entries[name + ".bias"] = torch::zeros({out});
  };
  for (int block = 1; block <= 4; ++block) {
    const std::string fusion = "scratch.refinenet" + std::to_string(block) + ".";
    convolution(fusion + "out_conv", features, features, 1);
    for (const char* unit : {"resConfUnit1.", "resConfUnit2."}) {
      convolution(fusion + unit + "conv1", features, features, 3);
      convolution(fusion + unit + "conv2", features, features, 3);
    }
  }
  // Depth Anything V2's depth output: features -> features/2 -> 32 -> 1.
  constexpr int64_t kDepthHiddenChannels = 32;
  convolution("scratch.output_conv1", features / 2, features, 3);
  convolution("scratch.output_conv2.0", kDepthHiddenChannels, features / 2, 3);
  convolution("scratch.output_conv2.2", 1, kDepthHiddenChannels, 1);
  return entries;
}

}  // namespace rose::model
