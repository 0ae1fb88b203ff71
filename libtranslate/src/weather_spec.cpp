#include "rose/translate/weather_spec.h"

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include "rose/data/error.h"
#include "rose/data/yaml_file.h"

namespace rose::translate {

using data::FileError;
using data::UsageError;

double WeatherSpec::get(const std::string& key) const {
  const auto it = parameters.find(key);
  if (it == parameters.end())
    throw UsageError("weather '" + weather + "' has no parameter '" + key + "'");
  return it->second;
}

double WeatherSpec::get(const std::string& key, double fallback) const {
  const auto it = parameters.find(key);
  return it == parameters.end() ? fallback : it->second;
}

std::string WeatherSpec::parameters_json() const {
  nlohmann::json json = nlohmann::json::object();
  for (const auto& [key, value] : parameters) json[key] = value;
  return json.dump();
}

namespace {

std::map<std::string, double> read_numbers(const std::filesystem::path& path, const YAML::Node& node,
                                           const std::string& where) {
  std::map<std::string, double> numbers;
  if (!node) return numbers;
  if (!node.IsMap()) throw FileError(path, "'" + where + "' must be a map of key: number");
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    try {
      numbers[key] = entry.second.as<double>();
    } catch (const YAML::Exception&) {
      throw FileError(path, "'" + where + "." + key + "' is not a number");
    }
  }
  return numbers;
}

}  // namespace

WeatherPreset load_weather_preset(const std::filesystem::path& path) {
  const YAML::Node root = data::load_yaml_file(path);
  WeatherPreset preset;
  if (!root["weather"]) throw FileError(path, "preset has no 'weather'");
  preset.weather = root["weather"].as<std::string>();
  preset.default_severity = root["default_severity"].as<int>(3);
  preset.shared = read_numbers(path, root["parameters"], "parameters");
  if (root["severities"]) {
    for (const auto& entry : root["severities"]) {
      const int level = entry.first.as<int>();
      preset.severities[level] =
          read_numbers(path, entry.second, "severities." + std::to_string(level));
    }
  }
  return preset;
}

WeatherSpec resolve_weather(const WeatherPreset& preset, int severity,
                            const std::map<std::string, double>& overrides) {
  WeatherSpec spec;
  spec.weather = preset.weather;
  spec.severity = severity == 0 ? preset.default_severity : severity;
  spec.parameters = preset.shared;
  if (!preset.severities.empty()) {
    const auto level = preset.severities.find(spec.severity);
    if (level == preset.severities.end())
      throw UsageError("weather '" + preset.weather + "' has no severity " +
                       std::to_string(spec.severity) + " (presets define 1-" +
                       std::to_string(preset.severities.rbegin()->first) + ")");
    for (const auto& [key, value] : level->second) spec.parameters[key] = value;
  }
  for (const auto& [key, value] : overrides) spec.parameters[key] = value;
  return spec;
}

std::pair<std::string, double> parse_override(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0)
    throw UsageError("'" + text + "' is not key=value");
  const std::string value = text.substr(equals + 1);
  char* end = nullptr;
  const double number = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0') throw UsageError("'" + text + "': the value is not a number");
  return {text.substr(0, equals), number};
}

std::map<std::string, double> load_overrides(const std::filesystem::path& path) {
  return read_numbers(path, data::load_yaml_file(path), "overrides");
}

}  // namespace rose::translate
