#pragma once

// The options of RAFT-Stereo (Lipson et al., 3DV 2021) that its official code exposes and users
// change, with the official defaults. `validate()` turns a combination the network cannot be
// built with into a clear error instead of a shape mismatch deep inside a forward.

#include <array>
#include <nlohmann/json.hpp>
#include <string>

#include "rose/core/option_table.h"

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
  int n_downsample = 2;  // the disparity field is at 1/2^n_downsample
  NormKind context_norm = NormKind::kBatch;
  CorrelationKind correlation = CorrelationKind::kAllPairs;
  bool shared_backbone = false;  // one backbone for context and matching features
  bool slow_fast_gru = false;    // iterate the low-resolution GRUs more often

  // Throws std::invalid_argument naming the option.
  void validate() const;
};

NormKind norm_kind_from_name(const std::string& name);  // "group", "batch", "instance", "none"
std::string norm_kind_name(NormKind kind);
CorrelationKind correlation_kind_from_name(const std::string& name);  // "reg", "alt"

// The options by their official argument names (hidden_dims, n_gru_layers, corr_levels, ...):
// what a checkpoint, a recipe's network: and raft-stereo:'s --param give.
const core::OptionTable<RaftStereoConfig>& raft_stereo_config_options();

nlohmann::json to_json(const RaftStereoConfig& config);
// Starts from `base` and applies the keys of `json` (numbers, booleans, names, or strings of
// them as --param gives them; hidden_dims as one number or three). Throws std::invalid_argument
// naming an unknown key or a bad value; the result is validated.
RaftStereoConfig raft_stereo_config_from_json(const nlohmann::json& json,
                                              RaftStereoConfig base = {});

}  // namespace rose::model
