#pragma once

// The frozen vision foundation model RoSe fuses: a DINOv2 ViT/14 encoder as Depth Anything V2
// ships it, and the first layers of its DPT head (per tapped block a 1x1 projection, a resize to
// 1/4, 1/8, 1/16, 1/32 of the input, and a 3x3 convolution to `features` channels). Presets
// vits, vitb (the paper's) and vitl are Depth Anything V2's; "custom" is for small test networks.

#include <array>
#include <nlohmann/json.hpp>
#include <string>

#include "rose/core/option_table.h"

namespace rose::model {

struct FoundationModelConfig {
  std::string encoder = "vitb";
  int embed_dim = 768;
  int depth = 12;
  int num_heads = 12;
  int mlp_ratio = 4;
  int patch_size = 14;
  int position_grid = 37;                // pos_embed holds grid^2 + 1 entries (518 px)
  std::array<int, 4> taps{2, 5, 8, 11};  // blocks whose outputs feed the DPT layers
  std::array<int, 4> dpt_channels{96, 192, 384, 768};
  int features = 128;  // channels of each scale given to RoSe

  // Throws std::invalid_argument naming the option.
  void validate() const;
};

// "vits", "vitb", "vitl"; throws std::invalid_argument for another name.
FoundationModelConfig foundation_model_preset(const std::string& encoder);

// The options by key (encoder, embed_dim, depth, num_heads, mlp_ratio, position_grid, taps,
// dpt_channels, features), as checkpoints record them and rose:'s --param gives them.
const core::OptionTable<FoundationModelConfig>& foundation_model_config_options();

nlohmann::json to_json(const FoundationModelConfig& config);
// `encoder` (a preset name) first, then the other keys over it; anything but a preset name makes
// the encoder "custom". Validated.
FoundationModelConfig foundation_model_config_from_json(const nlohmann::json& json,
                                                        FoundationModelConfig base = {});

}  // namespace rose::model
