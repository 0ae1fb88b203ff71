#include "rose/model/raft_stereo_config.h"

#include <algorithm>
#include <stdexcept>

#include "config_reader.h"

namespace rose::model {

void RaftStereoConfig::validate() const {
  const auto fail = [](const std::string& message) {
    throw std::invalid_argument("RAFT-Stereo config: " + message);
  };
  if (n_gru_layers < 1 || n_gru_layers > 3) fail("n_gru_layers must be 1, 2 or 3");
  // At most twice the official 128: a configuration read from a file cannot ask for a network
  // far larger than any genuine one.
  for (const int dim : hidden_dims)
    if (dim < 1 || dim > 256) fail("hidden_dims must be 1 to 256");
  if (corr_levels < 1 || corr_levels > 8) fail("corr_levels must be 1 to 8");
  if (corr_radius < 0 || corr_radius > 32) fail("corr_radius must be 0 to 32");
  if (n_downsample < 0 || n_downsample > 3) fail("n_downsample must be 0 to 3");
}

NormKind norm_kind_from_name(const std::string& name) {
  if (name == "group") return NormKind::kGroup;
  if (name == "batch") return NormKind::kBatch;
  if (name == "instance") return NormKind::kInstance;
  if (name == "none") return NormKind::kNone;
  throw std::invalid_argument("unknown norm '" + name + "' (group, batch, instance, none)");
}

std::string norm_kind_name(NormKind kind) {
  switch (kind) {
    case NormKind::kGroup:
      return "group";
    case NormKind::kBatch:
      return "batch";
    case NormKind::kInstance:
      return "instance";
    case NormKind::kNone:
      return "none";
  }
  return "";
}

CorrelationKind correlation_kind_from_name(const std::string& name) {
  if (name == "reg") return CorrelationKind::kAllPairs;
  if (name == "alt") return CorrelationKind::kOnTheFly;
  throw std::invalid_argument("unknown correlation '" + name +
                              "' (reg: all pairs, alt: on the fly; the CUDA kernels are not here)");
}

namespace {

std::string correlation_name(CorrelationKind kind) {
  return kind == CorrelationKind::kOnTheFly ? "alt" : "reg";
}

const std::string kRaftStereoConfigWhat = "RAFT-Stereo config";

}  // namespace

const core::OptionTable<RaftStereoConfig>& raft_stereo_config_options() {
  using Config = RaftStereoConfig;
  static const core::OptionTable<Config> table(
      kRaftStereoConfigWhat,
      {
          core::numbers_option("hidden_dims", &Config::hidden_dims,
                               "GRU channels per level (1/4, 1/8, 1/16): three numbers or one"),
          core::number_option("n_gru_layers", &Config::n_gru_layers, "GRU levels, 1 to 3"),
          core::number_option("corr_levels", &Config::corr_levels,
                              "Levels of the correlation pyramid, 1 to 8"),
          core::number_option("corr_radius", &Config::corr_radius,
                              "Lookup radius per level, 0 to 32"),
          core::number_option("n_downsample", &Config::n_downsample,
                              "The disparity field is at 1/2^n_downsample, 0 to 3"),
          core::named_option("context_norm", &Config::context_norm, norm_kind_from_name,
                             norm_kind_name, "Context encoder norm: group, batch, instance, none"),
          core::named_option("corr_implementation", &Config::correlation,
                             correlation_kind_from_name, correlation_name,
                             "reg (the full cost volume) or alt (correlated on the fly)"),
          core::switch_option("shared_backbone", &Config::shared_backbone,
                              "One backbone for context and matching features"),
          core::switch_option("slow_fast_gru", &Config::slow_fast_gru,
                              "Iterate the low-resolution GRUs more often"),
      });
  return table;
}

nlohmann::json to_json(const RaftStereoConfig& config) {
  return raft_stereo_config_options().record(config);
}

RaftStereoConfig raft_stereo_config_from_json(const nlohmann::json& json, RaftStereoConfig config) {
  core::SettingsReader read = config_reader(kRaftStereoConfigWhat, json);
  raft_stereo_config_options().read(read, config);
  refuse_unknown_config_keys(read, kRaftStereoConfigWhat, raft_stereo_config_options().keys());
  config.validate();
  return config;
}

}  // namespace rose::model
