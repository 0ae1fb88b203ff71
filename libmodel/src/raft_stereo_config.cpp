#include "rose/model/raft_stereo_config.h"

#include <stdexcept>

namespace rose::model {

void RaftStereoConfig::validate() const {
  const auto fail = [](const std::string& message) {
    throw std::invalid_argument("RAFT-Stereo config: " + message);
  };
  if (n_gru_layers < 1 || n_gru_layers > 3) fail("n_gru_layers must be 1, 2 or 3");
  for (const int dim : hidden_dims)
    if (dim < 1) fail("hidden_dims must be positive");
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

}  // namespace rose::model
