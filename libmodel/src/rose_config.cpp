#include "rose/model/rose_config.h"

#include <stdexcept>

#include "config_reader.h"

namespace rose::model {

namespace {

const std::string kRoseConfigWhat = "RoSe config";

bool is_raft_key(const std::string& key) {
  return raft_stereo_config_options().find(key) != nullptr;
}

bool is_vfm_key(const std::string& key) {
  return foundation_model_config_options().find(key) != nullptr;
}

}  // namespace

RaftStereoConfig RoseConfig::default_raft() {
  RaftStereoConfig raft;
  raft.context_norm = NormKind::kInstance;
  return raft;
}

void RoseConfig::validate() const {
  raft.validate();
  vfm.validate();
  // The foundation features are fused at 1/4, 1/8 and 1/16: the GRU levels at n_downsample 2.
  if (raft.n_downsample != 2)
    throw std::invalid_argument(kRoseConfigWhat + ": n_downsample must be 2");
  if (raft.shared_backbone)
    throw std::invalid_argument(kRoseConfigWhat +
                                ": shared_backbone is not part of RoSe (the matching "
                                "features come from their own encoder)");
}

RoseVariant rose_variant_from_name(const std::string& name) {
  if (name == "paper") return RoseVariant::kPaper;
  if (name == "released") return RoseVariant::kReleased;
  throw std::invalid_argument(kRoseConfigWhat + ": unknown variant '" + name +
                              "' (paper, released)");
}

std::string rose_variant_name(RoseVariant variant) {
  return variant == RoseVariant::kPaper ? "paper" : "released";
}

FeatureExtractor feature_extractor_from_name(const std::string& name) {
  if (name == "fpn+vfm") return FeatureExtractor::kFpnAndVfm;
  if (name == "fpn") return FeatureExtractor::kFpn;
  if (name == "vfm") return FeatureExtractor::kVfm;
  throw std::invalid_argument(kRoseConfigWhat + ": unknown feature_extractor '" + name +
                              "' (fpn+vfm, fpn, vfm)");
}

std::string feature_extractor_name(FeatureExtractor extractor) {
  switch (extractor) {
    case FeatureExtractor::kFpn:
      return "fpn";
    case FeatureExtractor::kVfm:
      return "vfm";
    case FeatureExtractor::kFpnAndVfm:
      break;
  }
  return "fpn+vfm";
}

const core::OptionTable<RoseConfig>& rose_config_options() {
  static const core::OptionTable<RoseConfig> table(
      kRoseConfigWhat,
      {
          core::switch_option("enhancement", &RoseConfig::enhancement,
                              "AFEM (the anti-adverse feature enhancement) on the adverse view"),
          core::named_option("variant", &RoseConfig::variant, rose_variant_from_name,
                             rose_variant_name,
                             "paper (the paper's equations) or released (the released code's)"),
          core::named_option("feature_extractor", &RoseConfig::feature_extractor,
                             feature_extractor_from_name, feature_extractor_name,
                             "The context features: fpn+vfm (the paper's), fpn or vfm alone "
                             "(the ablation's rows)")
              .recorded_only_when_changed(),
      });
  return table;
}

nlohmann::json to_json(const RoseConfig& config) {
  nlohmann::json json = rose_config_options().record(config);
  json["raft"] = to_json(config.raft);
  json["vfm"] = to_json(config.vfm);
  return json;
}

RoseConfig rose_config_from_json(const nlohmann::json& json, RoseConfig config) {
  core::SettingsReader read = config_reader(kRoseConfigWhat, json);
  // Each part's keys as a map of their own ("raft": {...}) or beside the others.
  nlohmann::json raft = nlohmann::json::object(), vfm = nlohmann::json::object();
  for (auto [key, part] : {std::pair{"raft", &raft}, std::pair{"vfm", &vfm}}) {
    if (!read.has(key)) continue;
    const nlohmann::json nested = read.raw(key);
    if (!nested.is_object()) read.fail(key, "must be a map of options");
    part->update(nested);
  }
  rose_config_options().read(read, config);
  for (const std::string& key : read.unread_keys()) {
    if (is_raft_key(key))
      raft[key] = read.raw(key);
    else if (is_vfm_key(key))
      vfm[key] = read.raw(key);
  }
  refuse_unknown_config_keys(read, kRoseConfigWhat,
                             "RAFT-Stereo's options, the foundation model's (encoder, embed_dim, "
                             "depth, ...), " +
                                 rose_config_options().keys());
  config.raft = raft_stereo_config_from_json(raft, config.raft);
  config.vfm = foundation_model_config_from_json(vfm, config.vfm);
  config.validate();
  return config;
}

RoseConfig rose_config_of_weights(const StateDict& weights, RoseConfig config) {
  const auto has = [&](const std::string& name) { return weights.count(name) > 0; };
  const auto patch = weights.find("backbone.model.pretrained.patch_embed.proj.weight");
  if (patch != weights.end()) {
    for (const std::string encoder : {"vits", "vitb", "vitl"}) {
      const FoundationModelConfig preset = foundation_model_preset(encoder);
      if (patch->second.size(0) == preset.embed_dim) config.vfm = preset;
    }
  }
  if (has("cnet.norm1.weight"))
    config.raft.context_norm = has("cnet.norm1.running_mean") ? NormKind::kBatch : NormKind::kGroup;
  else
    config.raft.context_norm = NormKind::kInstance;
  int levels = 0;
  for (; levels < 3; ++levels) {
    const auto gates = weights.find("context_zqr_convs." + std::to_string(levels) + ".weight");
    if (gates == weights.end()) break;
    config.raft.hidden_dims[levels] = static_cast<int>(gates->second.size(1));
  }
  if (levels > 0) config.raft.n_gru_layers = levels;
  const auto has_prefix = [&](const std::string& prefix) {
    const auto first = weights.lower_bound(prefix);
    return first != weights.end() && first->first.rfind(prefix, 0) == 0;
  };
  config.enhancement = has_prefix("enhance_block.");
  if (!has_prefix("backbone."))
    config.feature_extractor = FeatureExtractor::kFpn;
  else if (!has("fnet.conv1.weight"))
    config.feature_extractor = FeatureExtractor::kVfm;
  else
    config.feature_extractor = FeatureExtractor::kFpnAndVfm;
  return config;
}

}  // namespace rose::model
