#include "rose/model/recurrent_refinement.h"

#include <cmath>

#include "rose/model/correlation.h"

namespace rose::model {

namespace nn = torch::nn;
namespace F = torch::nn::functional;

torch::Tensor convex_upsample(const torch::Tensor& flow, const torch::Tensor& mask, int factor,
                              double temperature) {
  const int64_t n = flow.size(0), d = flow.size(1), h = flow.size(2), w = flow.size(3);
  torch::Tensor logits = mask.view({n, 1, 9, factor, factor, h, w});
  if (temperature != 1.0) logits = logits / temperature;
  const torch::Tensor weights = torch::softmax(logits, 2);
  torch::Tensor neighbours =
      F::unfold(factor * flow, F::UnfoldFuncOptions({3, 3}).padding(1)).view({n, d, 9, 1, 1, h, w});
  torch::Tensor up = torch::sum(weights * neighbours, 2);
  return up.permute({0, 1, 4, 2, 5, 3}).reshape({n, d, factor * h, factor * w});
}

RecurrentRefinement::RecurrentRefinement(nn::Module& owner, const RaftStereoConfig& config)
    : config_(config) {
  const auto& hidden = config_.hidden_dims;
  update_block_ = owner.register_module("update_block", UpdateBlock(config_));
  context_zqr_convs_ = nn::ModuleList();
  for (int i = 0; i < config_.n_gru_layers; ++i)
    context_zqr_convs_->push_back(
        nn::Conv2d(nn::Conv2dOptions(hidden[i], hidden[i] * 3, 3).padding(1)));
  owner.register_module("context_zqr_convs", context_zqr_convs_);
}

RaftStereoOutput RecurrentRefinement::forward(const ContextFeatures& context,
                                              const torch::Tensor& left_features,
                                              const torch::Tensor& right_features, int iterations,
                                              bool test_mode, const torch::Tensor& initial_flow) {
  const int levels = config_.n_gru_layers;
  std::vector<torch::Tensor> net;
  GateContext gates;
  for (int i = 0; i < levels; ++i) {
    net.push_back(torch::tanh(context.levels[i][0]));
    // The context goes through the GRU's gate convolutions once, not at every iteration.
    const torch::Tensor inp = torch::relu(context.levels[i][1]);
    const auto conv = context_zqr_convs_[i]->as<nn::Conv2d>();
    gates.push_back(conv->forward(inp).split(conv->options.out_channels() / 3, 1));
  }

  const auto correlation =
      make_correlation(config_.correlation, left_features.to(torch::kFloat),
                       right_features.to(torch::kFloat), config_.corr_levels, config_.corr_radius);

  const int64_t batch = net[0].size(0), height = net[0].size(2), width = net[0].size(3);
  const auto grid = torch::meshgrid(
      {torch::arange(height, net[0].options()), torch::arange(width, net[0].options())}, "ij");
  const torch::Tensor coords0 =
      torch::stack({grid[1], grid[0]}, 0).unsqueeze(0).repeat({batch, 1, 1, 1});
  torch::Tensor coords1 = coords0.clone();
  if (initial_flow.defined()) coords1 = coords1 + initial_flow;

  RaftStereoOutput output;
  for (int iteration = 0; iteration < iterations; ++iteration) {
    coords1 = coords1.detach();
    const torch::Tensor lookup = correlation->lookup(coords1);
    const torch::Tensor flow = coords1 - coords0;
    if (levels == 3 && config_.slow_fast_gru)
      update_block_->update_states(net, gates, lookup, flow, {false, false, true});
    if (levels >= 2 && config_.slow_fast_gru)
      update_block_->update_states(net, gates, lookup, flow, {false, true, levels == 3});
    update_block_->update_states(net, gates, lookup, flow, {true, levels >= 2, levels == 3});
    auto [delta, mask] = update_block_->heads(net[0]);
    // Stereo: matches lie on the same row, so the vertical update is dropped.
    delta = torch::cat({delta.slice(1, 0, 1), torch::zeros_like(delta.slice(1, 1, 2))}, 1);
    coords1 = coords1 + delta;
    if (test_mode && iteration < iterations - 1) continue;
    const double temperature = tempered_upsampling_ && !test_mode
                                   ? 1.0 + 1.0 / std::exp(static_cast<double>(iteration) - 1.0)
                                   : 1.0;
    output.flows.push_back(
        convex_upsample(coords1 - coords0, mask, 1 << config_.n_downsample, temperature)
            .slice(1, 0, 1));
  }
  output.low_resolution_flow = coords1 - coords0;
  return output;
}

}  // namespace rose::model
