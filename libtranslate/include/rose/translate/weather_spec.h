#pragma once

// What to synthesise: a weather, its severity (1-5, ImageNet-C style) and the resolved physical
// parameters. Presets per weather and severity live in manifests/weather/<weather>.yaml:
//
//   weather: fog
//   default_severity: 3
//   parameters: {heterogeneity: 0.3, ...}     # shared by every severity
//   severities:
//     1: {visibility_m: 1000}
//     ...
//
// A run may override any parameter (`--set key=value` or a YAML file of key: value pairs).

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace rose::translate {

struct WeatherSpec {
  std::string weather;  // "fog", "rain", "night", "snow", "identity"
  int severity = 3;
  std::map<std::string, double> parameters;

  // Throws rose::data::UsageError naming the weather and the key when it is missing.
  double get(const std::string& key) const;
  double get(const std::string& key, double fallback) const;
  // Parameters as a JSON object string, keys sorted (what the catalog records).
  std::string parameters_json() const;
};

struct WeatherPreset {
  std::string weather;
  int default_severity = 3;
  std::map<std::string, double> shared;
  std::map<int, std::map<std::string, double>> severities;
};

// Reads one preset file; throws rose::data::FileError naming the file.
WeatherPreset load_weather_preset(const std::filesystem::path& path);

// Preset + severity (0 = the preset's default) + overrides -> a resolved spec. Throws UsageError for
// a severity the preset does not define.
WeatherSpec resolve_weather(const WeatherPreset& preset, int severity,
                            const std::map<std::string, double>& overrides = {});

// "key=value" -> (key, value); throws UsageError otherwise.
std::pair<std::string, double> parse_override(const std::string& text);
// A YAML file of key: number pairs; throws FileError.
std::map<std::string, double> load_overrides(const std::filesystem::path& path);

}  // namespace rose::translate
