#include "rose/model/rose_network.h"

namespace rose::model {

namespace {

const RoseConfig& validated(const RoseConfig& config) {
  config.validate();
  return config;
}

// The context heads' channels: hidden state and context, each of the GRU's hidden sizes.
std::vector<std::array<int, 3>> context_dims(const RaftStereoConfig& raft) {
  return {raft.hidden_dims, raft.hidden_dims};
}

}  // namespace

RoseNetworkImpl::RoseNetworkImpl(const RoseConfig& config)
    : config_(validated(config)),
      backbone_(config.has_foundation_model()
                    ? register_module("backbone", FoundationBackbone(config.vfm))
                    : nullptr),
      enhance_block_(config.enhancement
                         ? register_module("enhance_block",
                                           AntiAdverseEnhancement(256, config.filters_amplitude()))
                         : nullptr),
      cnet_(config.has_foundation_model()
                ? register_module("cnet", FusedContextEncoder(
                                              context_dims(config.raft), config.raft.context_norm,
                                              config.vfm.features, config.has_cnn_features()))
                : nullptr),
      raft_cnet_(config.has_foundation_model()
                     ? nullptr
                     : register_module("cnet", ContextEncoder(context_dims(config.raft),
                                                              config.raft.context_norm,
                                                              /*downsample=*/2))),
      refinement_(*this, config.raft) {
  if (config_.has_foundation_model())
    fnet_ = register_module("fnet",
                            MatchingEncoder(config_.vfm.features, 256, config_.has_cnn_features()));
  else
    raft_fnet_ =
        register_module("fnet", FeatureEncoder(256, NormKind::kInstance, /*downsample=*/2));
  // The foundation model stays frozen, in every step.
  if (backbone_)
    for (auto& parameter : backbone_->parameters()) parameter.set_requires_grad(false);
}

std::vector<torch::Tensor> RoseNetworkImpl::foundation_features(const torch::Tensor& both) {
  if (!backbone_) return {};
  return backbone_->forward(both);
}

torch::Tensor RoseNetworkImpl::matching_features_of(const torch::Tensor& both,
                                                    const std::vector<torch::Tensor>& foundation) {
  if (raft_fnet_) return raft_fnet_->forward(both);
  return fnet_->forward(both, foundation[0]);
}

RoseOutput RoseNetworkImpl::forward(const torch::Tensor& left, const torch::Tensor& right,
                                    int iterations, bool test_mode, bool enhance,
                                    const torch::Tensor& initial_flow) {
  TORCH_CHECK(left.sizes() == right.sizes(), "left and right images differ in size: ", left.sizes(),
              " vs ", right.sizes());
  TORCH_CHECK(left.size(2) % 32 == 0 && left.size(3) % 32 == 0,
              "RoSe needs image sizes that are multiples of 32, not ", left.sizes());
  const int64_t batch = left.size(0);
  const torch::Tensor both = torch::cat({left, right}, 0);
  // Both views through the foundation model at once; features finest first (1/4 ... 1/32).
  const std::vector<torch::Tensor> vfm = foundation_features(both);
  ContextFeatures context;
  if (raft_cnet_) {
    context = raft_cnet_->forward(left, config_.raft.n_gru_layers);
  } else {
    std::vector<torch::Tensor> left_vfm;
    for (int level = 0; level < 3; ++level) left_vfm.push_back(vfm[level].slice(0, 0, batch));
    context = cnet_->forward(left, left_vfm, config_.raft.n_gru_layers);
  }

  const auto views = matching_features_of(both, vfm).split(batch, 0);
  RoseOutput output;
  output.left_features = views[0];
  output.right_features = views[1];
  if (enhance_block_ && enhance) {
    output.left_features = enhance_block_->forward(output.left_features);
    output.right_features = enhance_block_->forward(output.right_features);
  }
  static_cast<RaftStereoOutput&>(output) = refinement_.forward(
      context, output.left_features, output.right_features, iterations, test_mode, initial_flow);
  return output;
}

std::pair<torch::Tensor, torch::Tensor> RoseNetworkImpl::matching_features(
    const torch::Tensor& left, const torch::Tensor& right) {
  const torch::Tensor both = torch::cat({left, right}, 0);
  const auto views = matching_features_of(both, foundation_features(both)).split(left.size(0), 0);
  return {views[0], views[1]};
}

torch::Tensor RoseNetworkImpl::enhance(const torch::Tensor& features) {
  TORCH_CHECK(enhance_block_, "this RoSe network has no AFEM (enhancement: false)");
  return enhance_block_->forward(features);
}

torch::Tensor imagenet_normalized(const torch::Tensor& rgb_0_255) {
  const auto options = rgb_0_255.options().dtype(torch::kFloat);
  const torch::Tensor mean = torch::tensor({0.485, 0.456, 0.406}, options).view({1, 3, 1, 1});
  const torch::Tensor std = torch::tensor({0.229, 0.224, 0.225}, options).view({1, 3, 1, 1});
  return (rgb_0_255.to(torch::kFloat) / 255.0 - mean) / std;
}

}  // namespace rose::model
