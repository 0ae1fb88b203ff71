#include "rose/model/raft_stereo.h"

#include "rose/model/residual_block.h"

namespace rose::model {

namespace nn = torch::nn;

namespace {

const RaftStereoConfig& validated(const RaftStereoConfig& config) {
  config.validate();
  return config;
}

}  // namespace

RaftStereoImpl::RaftStereoImpl(const RaftStereoConfig& config)
    : config_(validated(config)),
      cnet_(register_module(
          "cnet",
          ContextEncoder(std::vector<std::array<int, 3>>{config.hidden_dims, config.hidden_dims},
                         config.context_norm, config.n_downsample))),
      refinement_(*this, config) {
  if (config_.shared_backbone) {
    conv2_ = register_module("conv2",
                             nn::Sequential(ResidualBlock(128, 128, NormKind::kInstance, 1),
                                            nn::Conv2d(nn::Conv2dOptions(128, 256, 3).padding(1))));
  } else {
    fnet_ = register_module("fnet", FeatureEncoder(256, NormKind::kInstance, config_.n_downsample));
  }
}

RaftStereoOutput RaftStereoImpl::forward(const torch::Tensor& left_image,
                                         const torch::Tensor& right_image, int iterations,
                                         bool test_mode, const torch::Tensor& initial_flow) {
  const int levels = config_.n_gru_layers;
  const torch::Tensor left = (2 * (left_image / 255.0) - 1.0).contiguous();
  const torch::Tensor right = (2 * (right_image / 255.0) - 1.0).contiguous();

  ContextFeatures context;
  torch::Tensor left_features, right_features;
  if (config_.shared_backbone) {
    context = cnet_->forward(torch::cat({left, right}, 0), levels, true);
    auto halves = conv2_->forward(context.trunk).split(context.trunk.size(0) / 2, 0);
    left_features = halves[0];
    right_features = halves[1];
  } else {
    context = cnet_->forward(left, levels);
    auto views = fnet_->forward_views(left, right);
    left_features = views[0];
    right_features = views[1];
  }
  return refinement_.forward(context, left_features, right_features, iterations, test_mode,
                             initial_flow);
}

}  // namespace rose::model
