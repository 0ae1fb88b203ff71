#pragma once

// The configuration of the RoSe network (paper §III-A): RAFT-Stereo's options, the foundation
// model, AFEM, and which of the two published forms it follows. Defaults are the paper's.
//
// variant "paper": AFEM's Fourier step filters the amplitude (a 1x1 convolution); in training
//   AFEM runs on the adverse views only (the clear branch is the original feature extractor).
// variant "released": as cocowy1/RoSe's code does it: the amplitude filter is commented out (the
//   Fourier step is an identity) and AFEM also runs on clear passes. Checkpoints saved by its
//   training scripts load and predict as its test-mode forward does.
//
// feature_extractor (the paper's ablation, Table "Ablation", rows 1-3): "fpn+vfm", the paper's
//   network, fuses the foundation model's features into RAFT-Stereo's CNN encoders; "fpn" is
//   RAFT-Stereo's own feature and context encoders (the official BasicEncoder and
//   MultiBasicEncoder, no foundation model: the baseline, row 1); "vfm" projects the foundation
//   features alone, without the CNN branches (row 2). The GRU update rule is the same in all three.

#include <nlohmann/json.hpp>
#include <string>

#include "rose/model/foundation_model_config.h"
#include "rose/model/raft_stereo_config.h"
#include "rose/model/state_dict.h"

namespace rose::model {

enum class RoseVariant { kPaper, kReleased };
enum class FeatureExtractor { kFpnAndVfm, kFpn, kVfm };

struct RoseConfig {
  RaftStereoConfig raft = default_raft();
  FoundationModelConfig vfm;
  bool enhancement = true;  // AFEM on the matching features
  RoseVariant variant = RoseVariant::kPaper;
  FeatureExtractor feature_extractor = FeatureExtractor::kFpnAndVfm;

  bool filters_amplitude() const { return variant == RoseVariant::kPaper; }
  bool has_foundation_model() const { return feature_extractor != FeatureExtractor::kFpn; }
  bool has_cnn_features() const { return feature_extractor != FeatureExtractor::kVfm; }
  bool enhances_clear_views() const { return variant == RoseVariant::kReleased; }

  // Throws std::invalid_argument naming the option.
  void validate() const;

  // RAFT-Stereo's defaults with the released code's instance-norm context encoder.
  static RaftStereoConfig default_raft();
};

RoseVariant rose_variant_from_name(const std::string& name);  // "paper", "released"
std::string rose_variant_name(RoseVariant variant);
FeatureExtractor feature_extractor_from_name(const std::string& name);  // "fpn+vfm", "fpn", "vfm"
std::string feature_extractor_name(FeatureExtractor extractor);

// RoSe's own keys (enhancement, variant, feature_extractor), beside RAFT-Stereo's and the
// foundation model's tables: feature_extractor is recorded only where it is not the paper's, so
// that the configurations checkpoints recorded before it existed still compare equal to the
// recipes that made them.
const core::OptionTable<RoseConfig>& rose_config_options();

// {"raft": {...}, "vfm": {...}, "enhancement": bool, "variant": name[, "feature_extractor":
// name]}.
nlohmann::json to_json(const RoseConfig& config);
// Flat keys as --param gives them: RAFT-Stereo's (hidden_dims, n_gru_layers, ...), the
// foundation model's (encoder, embed_dim, ..., features), enhancement, variant,
// feature_extractor; or the nested
// form to_json writes. Throws std::invalid_argument naming an unknown key or a bad value.
RoseConfig rose_config_from_json(const nlohmann::json& json, RoseConfig base = {});

// What the weights of a released checkpoint tell about the configuration that saved them: the
// foundation model size (from the patch embedding), the context norm (batch norm buffers or
// not), the number of GRU levels, whether AFEM is present and which feature extractor (no
// backbone.*: fpn; no CNN stem in fnet: vfm). Other options keep `base`.
RoseConfig rose_config_of_weights(const StateDict& weights, RoseConfig base);

}  // namespace rose::model
