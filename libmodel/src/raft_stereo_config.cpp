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

CorrelationKind correlation_kind_from_name(const std::string& name) {
  if (name == "reg") return CorrelationKind::kAllPairs;
  if (name == "alt") return CorrelationKind::kOnTheFly;
  throw std::invalid_argument("unknown correlation '" + name +
                              "' (reg: all pairs, alt: on the fly; the CUDA kernels are not here)");
}

namespace {

std::string norm_name(NormKind kind) {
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

const std::string kRaftStereoConfigWhat = "RAFT-Stereo config";

}  // namespace

nlohmann::json to_json(const RaftStereoConfig& config) {
  return {{"hidden_dims", config.hidden_dims},
          {"n_gru_layers", config.n_gru_layers},
          {"corr_levels", config.corr_levels},
          {"corr_radius", config.corr_radius},
          {"n_downsample", config.n_downsample},
          {"context_norm", norm_name(config.context_norm)},
          {"corr_implementation", config.correlation == CorrelationKind::kOnTheFly ? "alt" : "reg"},
          {"shared_backbone", config.shared_backbone},
          {"slow_fast_gru", config.slow_fast_gru}};
}

RaftStereoConfig raft_stereo_config_from_json(const nlohmann::json& json, RaftStereoConfig config) {
  core::SettingsReader read = config_reader(kRaftStereoConfigWhat, json);
  if (read.has("hidden_dims")) {
    const std::vector<int> dims = read.numbers<int>("hidden_dims", config.hidden_dims.size());
    std::copy(dims.begin(), dims.end(), config.hidden_dims.begin());
  }
  config.n_gru_layers = read.number<int>("n_gru_layers", config.n_gru_layers);
  config.corr_levels = read.number<int>("corr_levels", config.corr_levels);
  config.corr_radius = read.number<int>("corr_radius", config.corr_radius);
  config.n_downsample = read.number<int>("n_downsample", config.n_downsample);
  if (read.has("context_norm"))
    config.context_norm = read.named("context_norm", "", norm_kind_from_name);
  if (read.has("corr_implementation"))
    config.correlation = read.named("corr_implementation", "", correlation_kind_from_name);
  config.shared_backbone = read.flag("shared_backbone", config.shared_backbone);
  config.slow_fast_gru = read.flag("slow_fast_gru", config.slow_fast_gru);
  refuse_unknown_config_keys(read, kRaftStereoConfigWhat,
                             "hidden_dims, n_gru_layers, corr_levels, corr_radius, n_downsample, "
                             "context_norm, corr_implementation, shared_backbone, slow_fast_gru");
  config.validate();
  return config;
}

}  // namespace rose::model
