#pragma once

// Reading one value of a network configuration given as JSON, or as the text --param gives:
// every error names `what` (the configuration) and the key.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rose::model::config_values {

int integer_of(const std::string& what, const std::string& key, const nlohmann::json& value);
bool boolean_of(const std::string& what, const std::string& key, const nlohmann::json& value);
std::string name_of(const std::string& what, const std::string& key, const nlohmann::json& value);
// A list of `count` integers, or one integer for all of them.
std::vector<int> integers_of(const std::string& what, const std::string& key,
                             const nlohmann::json& value, std::size_t count);

}  // namespace rose::model::config_values
