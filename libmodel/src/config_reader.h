#pragma once

// Network configurations (given as JSON in a checkpoint or a recipe, or as the text --param
// gives) read by the toolkit's settings reader: every problem is an std::invalid_argument naming
// `what` (the configuration) and the key, which the caller reports with the file it came from.

#include <nlohmann/json.hpp>
#include <string>

#include "rose/core/settings_reader.h"

namespace rose::model {

core::SettingsReader config_reader(const std::string& what, const nlohmann::json& config);

// Throws for the first key no read asked for, listing the keys the configuration has.
void refuse_unknown_config_keys(const core::SettingsReader& read, const std::string& what,
                                const std::string& known);

}  // namespace rose::model
