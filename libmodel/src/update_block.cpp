#include "rose/model/update_block.h"

namespace rose::model {

namespace nn = torch::nn;
namespace F = torch::nn::functional;

namespace {

torch::Tensor pool2x(const torch::Tensor& x) {
  return F::avg_pool2d(x, F::AvgPool2dFuncOptions(3).stride(2).padding(1));
}

torch::Tensor resized_like(const torch::Tensor& x, const torch::Tensor& destination) {
  return F::interpolate(x, F::InterpolateFuncOptions()
                               .size(std::vector<int64_t>{destination.size(2), destination.size(3)})
                               .mode(torch::kBilinear)
                               .align_corners(true));
}

// A parameter-free ReLU in a Sequential keeps the official child indices (mask.0, mask.2).
nn::Sequential conv_relu_conv(int in, int hidden, int out, int kernel2, int padding2) {
  return nn::Sequential(nn::Conv2d(nn::Conv2dOptions(in, hidden, 3).padding(1)),
                        nn::ReLU(nn::ReLUOptions(true)),
                        nn::Conv2d(nn::Conv2dOptions(hidden, out, kernel2).padding(padding2)));
}

}  // namespace

UpdateBlockImpl::UpdateBlockImpl(const RaftStereoConfig& config) : levels_(config.n_gru_layers) {
  const auto& hidden = config.hidden_dims;
  constexpr int kMotionChannels = 128;
  encoder_ =
      register_module("encoder", MotionEncoder(config.corr_levels * (2 * config.corr_radius + 1)));
  gru08_ =
      register_module("gru08", ConvGru(hidden[2], kMotionChannels + hidden[1] * (levels_ > 1)));
  gru16_ = register_module("gru16", ConvGru(hidden[1], hidden[0] * (levels_ == 3) + hidden[2]));
  gru32_ = register_module("gru32", ConvGru(hidden[0], hidden[1]));
  // flow_head holds conv1 and conv2 in the official code; a Sequential would name them 0 and 2.
  flow_head_ = nn::Sequential();
  flow_head_->push_back("conv1", nn::Conv2d(nn::Conv2dOptions(hidden[2], 256, 3).padding(1)));
  flow_head_->push_back("relu", nn::ReLU(nn::ReLUOptions(true)));
  flow_head_->push_back("conv2", nn::Conv2d(nn::Conv2dOptions(256, 2, 3).padding(1)));
  register_module("flow_head", flow_head_);
  const int factor = 1 << config.n_downsample;
  mask_ = register_module("mask", conv_relu_conv(hidden[2], 256, factor * factor * 9, 1, 0));
}

void UpdateBlockImpl::update_states(std::vector<torch::Tensor>& net, const GateContext& context,
                                    const torch::Tensor& correlation, const torch::Tensor& flow,
                                    const UpdateSteps& steps) {
  const auto gates = [&](int level) -> const std::vector<torch::Tensor>& { return context[level]; };
  if (steps.level32) {
    const auto& c = gates(2);
    net[2] = gru32_->forward(net[2], c[0], c[1], c[2], {pool2x(net[1])});
  }
  if (steps.level16) {
    const auto& c = gates(1);
    if (levels_ > 2)
      net[1] =
          gru16_->forward(net[1], c[0], c[1], c[2], {pool2x(net[0]), resized_like(net[2], net[1])});
    else
      net[1] = gru16_->forward(net[1], c[0], c[1], c[2], {pool2x(net[0])});
  }
  if (steps.level08) {
    const auto& c = gates(0);
    const torch::Tensor motion = encoder_->forward(flow, correlation);
    if (levels_ > 1)
      net[0] = gru08_->forward(net[0], c[0], c[1], c[2], {motion, resized_like(net[1], net[0])});
    else
      net[0] = gru08_->forward(net[0], c[0], c[1], c[2], {motion});
  }
}

std::pair<torch::Tensor, torch::Tensor> UpdateBlockImpl::heads(const torch::Tensor& finest_state) {
  // The 0.25 balances the mask's gradients, as in the official code.
  return {flow_head_->forward(finest_state), 0.25 * mask_->forward(finest_state)};
}

}  // namespace rose::model
