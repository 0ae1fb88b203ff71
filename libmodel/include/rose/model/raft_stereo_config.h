#pragma once

// The options of RAFT-Stereo (Lipson et al., 3DV 2021) that its official code exposes and users
// change, with the official defaults. `validate()` turns a combination the network cannot be
// built with into a clear error instead of a shape mismatch deep inside a forward.

#include <array>
#include <string>

namespace rose::model {

enum class NormKind { kGroup, kBatch, kInstance, kNone };
enum class CorrelationKind {
  kAllPairs,  // the official "reg": the full 1-D cost volume, then lookups (fast, memory W^2)
  kOnTheFly   // the official "alt": each lookup correlates on the fly (memory-saving, slower)
};

struct RaftStereoConfig {
  std::array<int, 3> hidden_dims{128, 128, 128};  // per GRU level: 1/4, 1/8, 1/16 at n_downsample 2
  int n_gru_layers = 3;
  int corr_levels = 4;
  int corr_radius = 4;
  int n_downsample = 2;            // the disparity field is at 1/2^n_downsample
  NormKind context_norm = NormKind::kBatch;
  CorrelationKind correlation = CorrelationKind::kAllPairs;
  bool shared_backbone = false;    // one backbone for context and matching features
  bool slow_fast_gru = false;      // iterate the low-resolution GRUs more often

  // Throws std::invalid_argument naming the option.
  void validate() const;
};

NormKind norm_kind_from_name(const std::string& name);  // "group", "batch", "instance", "none"
CorrelationKind correlation_kind_from_name(const std::string& name);  // "reg", "alt"

}  // namespace rose::model
