#include "rose/translate/weather_spec.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rose/core/error.h"
#include "rose/core/setting_text.h"
#include "rose/core/settings_reader.h"
#include "rose/data/yaml_file.h"
#include "rose/translate/camera_model.h"

namespace rose::translate {

using core::FileError;
using core::UsageError;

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

// A map of key: number (a preset's parameters, a severity's, an overrides file).
std::map<std::string, double> read_numbers(const std::filesystem::path& path,
                                           const nlohmann::json& node, const std::string& where) {
  core::SettingsReader read = core::file_settings_reader(path, node, where);
  std::map<std::string, double> numbers;
  for (const std::string& key : read.unread_keys()) {
    if (!read.has(key)) read.fail(key, "has no value");
    numbers[key] = read.number<double>(key, 0.0);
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

std::string order_problem(const WeatherPreset& preset,
                          const std::map<std::string, double>& values) {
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

void read_schema(const std::filesystem::path& path, core::SettingsReader& root,
                 WeatherPreset& preset) {
  core::SettingsReader ranges = core::file_settings_reader(path, root.raw("ranges"), "ranges");
  for (const std::string& key : ranges.unread_keys()) {
    const std::vector<std::string> bounds = ranges.list(key);
    if (bounds.size() != 2) ranges.fail(key, "must be [min, max] with min <= max");
    const ParameterRange range{ranges.parse_number<double>(key, bounds[0]),
                               ranges.parse_number<double>(key, bounds[1])};
    if (!(range.min <= range.max)) ranges.fail(key, "must be [min, max] with min <= max");
    preset.ranges[key] = range;
  }
  const nlohmann::json increasing = root.raw("increasing");
  if (!increasing.is_null() && !increasing.is_array())
    root.fail("increasing", "must be a list of lists of parameters");
  for (const nlohmann::json& group : increasing.is_array() ? increasing : nlohmann::json::array()) {
    if (!group.is_array()) root.fail("increasing", "must be a list of lists of parameters");
    std::vector<std::string> keys;
    for (const nlohmann::json& key : group) {
      if (!key.is_string() || !preset.has_parameter(key.get<std::string>()))
        root.fail("increasing", "names " + key.dump() + ", which has no range");
      keys.push_back(key.get<std::string>());
    }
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

WeatherPreset read_preset(const std::filesystem::path& path, const YAML::Node& document) {
  core::SettingsReader root =
      core::file_settings_reader(path, data::yaml_as_text_tree(path, document, ""));
  WeatherPreset preset;
  if (!root.has("weather")) root.fail("", "preset has no 'weather'");
  preset.weather = root.text("weather", "");
  preset.default_severity = root.number<int>("default_severity", preset.default_severity);
  preset.shared = read_numbers(path, root.raw("parameters"), "parameters");
  preset.camera = root.flag("camera", preset.camera);
  // The camera's keys come with their defaults and ranges; the preset may still set or narrow them.
  if (preset.camera)
    for (const auto& [key, parameter] : camera_parameter_defaults()) {
      preset.shared.emplace(key, parameter.value);
      preset.ranges[key] = {parameter.min, parameter.max};
    }
  core::SettingsReader severities =
      core::file_settings_reader(path, root.raw("severities"), "severities");
  for (const std::string& level : severities.unread_keys())
    preset.severities[severities.parse_number<int>(level, level)] =
        read_numbers(path, severities.raw(level), "severities." + level);
  read_schema(path, root, preset);
  preset.axis = data::severity_axis_of(path, root.raw("axis"));
  if (preset.axis && !preset.has_parameter(preset.axis->parameter))
    throw FileError(path, "axis: parameter '" + preset.axis->parameter + "' has no range");
  root.refuse_unread_keys();
  return preset;
}

}  // namespace

WeatherPreset load_weather_preset(const std::filesystem::path& path) {
  return read_preset(path, data::load_yaml_map(path, "a weather preset"));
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
  const auto assignment = core::split_assignment(text);
  if (!assignment) throw UsageError("'" + text + "' is not key=value");
  const std::optional<double> number = core::whole_number<double>(assignment->second);
  if (!number) throw UsageError("'" + text + "': the value is not a finite number");
  return {assignment->first, *number};
}

std::map<std::string, double> load_overrides(const std::filesystem::path& path) {
  return read_numbers(path, data::yaml_as_text_tree(path, data::load_yaml_file(path), ""), "");
}

}  // namespace rose::translate
