#include "rose/model/foundation_model_config.h"

#include <algorithm>
#include <stdexcept>

#include "config_reader.h"

namespace rose::model {

namespace {

const std::string kFoundationConfigWhat = "foundation model config";

}  // namespace

void FoundationModelConfig::validate() const {
  const auto fail = [](const std::string& message) {
    throw std::invalid_argument(kFoundationConfigWhat + ": " + message);
  };
  // The upper bounds are ViT-L's (the largest Depth Anything V2 the toolkit builds), so that a
  // configuration read from a file cannot ask for a larger network than any genuine one.
  if (embed_dim < 1 || num_heads < 1 || embed_dim % num_heads != 0 || embed_dim > 1024)
    fail("embed_dim must be a positive multiple of num_heads, at most 1024");
  if (depth < 1 || depth > 24) fail("depth must be 1 to 24");
  if (mlp_ratio < 1 || mlp_ratio > 4) fail("mlp_ratio must be 1 to 4");
  if (patch_size != 14) fail("patch_size must be 14 (the 7/8 input resize relies on it)");
  if (position_grid < 1 || position_grid > 64) fail("position_grid must be 1 to 64");
  for (std::size_t i = 0; i < taps.size(); ++i) {
    if (taps[i] < 0 || taps[i] >= depth)
      fail("taps must name blocks 0 to depth - 1 (" + std::to_string(depth - 1) + ")");
    if (i > 0 && taps[i] <= taps[i - 1]) fail("taps must increase");
  }
  for (const int channels : dpt_channels)
    if (channels < 1 || channels > 1024) fail("dpt_channels must be 1 to 1024");
  if (features < 1 || features > 256) fail("features must be 1 to 256");
}

FoundationModelConfig foundation_model_preset(const std::string& encoder) {
  FoundationModelConfig config;
  config.encoder = encoder;
  if (encoder == "vits") {
    config.embed_dim = 384;
    config.num_heads = 6;
    config.dpt_channels = {48, 96, 192, 384};
    config.features = 64;
  } else if (encoder == "vitb") {
    // the defaults
  } else if (encoder == "vitl") {
    config.embed_dim = 1024;
    config.depth = 24;
    config.num_heads = 16;
    config.taps = {4, 11, 17, 23};
    config.dpt_channels = {256, 512, 1024, 1024};
    config.features = 256;
  } else {
    throw std::invalid_argument(kFoundationConfigWhat + ": unknown encoder '" + encoder +
                                "' (vits, vitb, vitl)");
  }
  return config;
}

const core::OptionTable<FoundationModelConfig>& foundation_model_config_options() {
  using Config = FoundationModelConfig;
  // The encoder first: a preset name sets every option, the keys after it change some.
  static const core::OptionTable<Config> table(
      kFoundationConfigWhat,
      {
          core::make_option<Config>(
              "encoder", "vits, vitb or vitl (Depth Anything V2's presets), or custom",
              core::OptionForm::kValue,
              [](core::SettingsReader& from, Config& into) {
                const std::string encoder = from.text("encoder", "");
                // custom keeps the options so far; what differs from a preset is named
                // custom once every key is read.
                if (encoder != "custom") into = foundation_model_preset(encoder);
              },
              [](const Config& config) { return nlohmann::json(config.encoder); }),
          core::number_option("embed_dim", &Config::embed_dim, "Token width"),
          core::number_option("depth", &Config::depth, "Transformer blocks"),
          core::number_option("num_heads", &Config::num_heads, "Attention heads"),
          core::number_option("mlp_ratio", &Config::mlp_ratio, "MLP width / token width"),
          core::number_option("position_grid", &Config::position_grid,
                              "Side of the position embedding's grid (37: 518 px)"),
          core::numbers_option("taps", &Config::taps,
                               "The four blocks whose outputs feed the DPT layers"),
          core::numbers_option("dpt_channels", &Config::dpt_channels,
                               "Channels of the four DPT projections"),
          core::number_option("features", &Config::features,
                              "Channels of each scale given to RoSe"),
      });
  return table;
}

nlohmann::json to_json(const FoundationModelConfig& config) {
  return foundation_model_config_options().record(config);
}

FoundationModelConfig foundation_model_config_from_json(const nlohmann::json& json,
                                                        FoundationModelConfig config) {
  core::SettingsReader read = config_reader(kFoundationConfigWhat, json);
  const bool customised = json.size() > (json.contains("encoder") ? 1u : 0u);
  foundation_model_config_options().read(read, config);
  refuse_unknown_config_keys(read, kFoundationConfigWhat, foundation_model_config_options().keys());
  if (customised && config.encoder != "custom") {
    const FoundationModelConfig preset = foundation_model_preset(config.encoder);
    if (to_json(preset) != to_json(config)) config.encoder = "custom";
  }
  config.validate();
  return config;
}

}  // namespace rose::model
