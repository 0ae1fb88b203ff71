#include "rose/translate/weather_spec.h"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include <nlohmann/json.hpp>
#include <sstream>

#include "rose/data/error.h"
#include "rose/data/setting_text.h"
#include "rose/data/yaml_file.h"
#include "rose/translate/camera_model.h"

namespace rose::translate {

using data::FileError;
using data::UsageError;

double WeatherSpec::get(const std::string& key) const {
  const auto it = parameters.find(key);
  if (it == parameters.end())
    throw UsageError("weather '" + weather + "' has no parameter '" + key + "'");
  return it->second;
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
    const std::string key = data::yaml_key_text(path, entry.first, where);
    try {
      numbers[key] = entry.second.as<double>();
    } catch (const YAML::Exception&) {
      throw FileError(path, "'" + where + "." + key + "' is not a number");
    }
  }
  return numbers;
}

std::string number_text(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

// Why `value` is not valid for `key`, or "" when it is.
std::string range_problem(const WeatherPreset& preset, const std::string& key, double value) {
  const auto range = preset.ranges.find(key);
  if (range == preset.ranges.end())
    return "'" + key + "' has no entry in " + preset.weather + "'s 'ranges'";
  if (!std::isfinite(value)) return key + " must be a finite number, not " + number_text(value);
  if (value < range->second.min || value > range->second.max)
    return key + " = " + number_text(value) + " is outside " + preset.weather + "'s range [" +
           number_text(range->second.min) + ", " + number_text(range->second.max) + "]";
  return "";
}

std::string order_problem(const WeatherPreset& preset, const std::map<std::string, double>& values) {
  for (const auto& group : preset.increasing)
    for (std::size_t i = 1; i < group.size(); ++i) {
      const auto low = values.find(group[i - 1]);
      const auto high = values.find(group[i]);
      if (low != values.end() && high != values.end() && !(low->second < high->second))
        return group[i - 1] + " (" + number_text(low->second) + ") must be less than " + group[i] +
               " (" + number_text(high->second) + ")";
    }
  return "";
}

void read_schema(const std::filesystem::path& path, const YAML::Node& root, WeatherPreset& preset) {
  const YAML::Node ranges = root["ranges"];
  if (ranges && !ranges.IsMap()) throw FileError(path, "'ranges' must be a map of key: [min, max]");
  for (const auto& entry : ranges) {
    const std::string key = data::yaml_key_text(path, entry.first, "ranges");
    try {
      if (!entry.second.IsSequence() || entry.second.size() != 2) throw YAML::Exception({}, "");
      ParameterRange range{entry.second[0].as<double>(), entry.second[1].as<double>()};
      if (!(range.min <= range.max)) throw YAML::Exception({}, "");
      preset.ranges[key] = range;
    } catch (const YAML::Exception&) {
      throw FileError(path, "'ranges." + key + "' must be [min, max] with min <= max");
    }
  }
  for (const auto& group : root["increasing"]) {
    std::vector<std::string> keys;
    for (const auto& key : group) keys.push_back(key.as<std::string>());
    for (const std::string& key : keys)
      if (!preset.has_parameter(key))
        throw FileError(path, "'increasing' names '" + key + "', which has no range");
    preset.increasing.push_back(keys);
  }
  const auto check = [&](const std::map<std::string, double>& values, const std::string& where) {
    for (const auto& [key, value] : values)
      if (const std::string problem = range_problem(preset, key, value); !problem.empty())
        throw FileError(path, where + ": " + problem);
  };
  check(preset.shared, "parameters");
  // The presets are the one place a weather's values live: a translator has no fallbacks.
  for (const auto& [key, range] : preset.ranges) {
    if (preset.shared.count(key)) continue;
    if (preset.severities.empty())
      throw FileError(path, "'" + key + "' has a range and no value (give it in 'parameters')");
    for (const auto& [level, values] : preset.severities)
      if (!values.count(key))
        throw FileError(path, "'" + key + "' has a range and no value at severity " +
                                  std::to_string(level) +
                                  " (give it in 'parameters' or in every severity)");
  }
  for (const auto& [level, values] : preset.severities) {
    std::map<std::string, double> resolved = preset.shared;
    for (const auto& [key, value] : values) resolved[key] = value;
    check(values, "severities." + std::to_string(level));
    if (const std::string problem = order_problem(preset, resolved); !problem.empty())
      throw FileError(path, "severities." + std::to_string(level) + ": " + problem);
  }
}

WeatherPreset read_preset(const std::filesystem::path& path, const YAML::Node& root) {
  WeatherPreset preset;
  if (!root["weather"]) throw FileError(path, "preset has no 'weather'");
  preset.weather = root["weather"].as<std::string>();
  // as<int>(fallback) would take "high" for the fallback: a present value must be an integer.
  if (root["default_severity"]) preset.default_severity = root["default_severity"].as<int>();
  preset.shared = read_numbers(path, root["parameters"], "parameters");
  if (root["camera"]) {
    if (!root["camera"].IsScalar()) throw FileError(path, "'camera' must be true or false");
    preset.camera = root["camera"].as<bool>();
  }
  // The camera's keys come with their defaults and ranges; the preset may still set or narrow them.
  if (preset.camera)
    for (const auto& [key, parameter] : camera_parameter_defaults()) {
      preset.shared.emplace(key, parameter.value);
      preset.ranges[key] = {parameter.min, parameter.max};
    }
  if (root["severities"]) {
    for (const auto& entry : root["severities"]) {
      const int level = entry.first.as<int>();
      preset.severities[level] =
          read_numbers(path, entry.second, "severities." + std::to_string(level));
    }
  }
  read_schema(path, root, preset);
  return preset;
}

}  // namespace

WeatherPreset load_weather_preset(const std::filesystem::path& path) {
  const YAML::Node root = data::load_yaml_map(path, "a weather preset");
  try {
    return read_preset(path, root);
  } catch (const YAML::Exception& error) {
    throw FileError(path, std::string("malformed weather preset: ") + error.what());
  }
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
  for (const auto& [key, value] : overrides) {
    if (!preset.has_parameter(key)) continue;  // another weather's parameter
    if (const std::string problem = range_problem(preset, key, value); !problem.empty())
      throw UsageError("--set/--params: " + problem);
    spec.parameters[key] = value;
  }
  if (const std::string problem = order_problem(preset, spec.parameters); !problem.empty())
    throw UsageError("--set/--params for " + preset.weather + ": " + problem);
  return spec;
}

void require_known_overrides(const std::vector<WeatherPreset>& presets,
                             const std::map<std::string, double>& overrides) {
  for (const auto& [key, value] : overrides) {
    bool known = false;
    for (const WeatherPreset& preset : presets) known = known || preset.has_parameter(key);
    if (known) continue;
    std::string listing;
    for (const WeatherPreset& preset : presets) {
      std::string keys;
      for (const auto& [name, range] : preset.ranges) keys += (keys.empty() ? "" : ", ") + name;
      listing += "\n  " + preset.weather + ": " + (keys.empty() ? "(no parameters)" : keys);
    }
    throw UsageError("--set/--params: '" + key + "' is not a parameter of the weathers asked for;" +
                     " they have:" + listing);
  }
}

std::pair<std::string, double> parse_override(const std::string& text) {
  const auto assignment = data::split_assignment(text);
  if (!assignment) throw UsageError("'" + text + "' is not key=value");
  const std::optional<double> number = data::whole_number<double>(assignment->second);
  if (!number) throw UsageError("'" + text + "': the value is not a finite number");
  return {assignment->first, *number};
}

std::map<std::string, double> load_overrides(const std::filesystem::path& path) {
  const YAML::Node root = data::load_yaml_file(path);
  try {
    return read_numbers(path, root, "overrides");
  } catch (const YAML::Exception& error) {
    throw FileError(path, std::string("malformed overrides: ") + error.what());
  }
}

}  // namespace rose::translate
