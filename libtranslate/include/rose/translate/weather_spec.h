#pragma once

// What to synthesise: a weather, its severity (1-5, ImageNet-C style) and the resolved physical
// parameters. Presets per weather and severity live in manifests/weather/<weather>.yaml, those of
// the stereo-rig corruptions (docs/rig.md), which are not weather, in manifests/rig/<name>.yaml,
// with the same schema:
//
//   weather: fog
//   default_severity: 3
//   parameters: {heterogeneity: 0.3, ...}     # shared by every severity
//   severities:
//     1: {visibility_m: 1000}
//     ...
//   ranges:                                   # the schema: every parameter and its valid range
//     visibility_m: [1, 1000000]
//     ...
//   increasing: [[near_m, far_m]]             # groups that must be strictly increasing
//
// A run may override any parameter of the schema (`--set key=value` or a YAML file of key: value
// pairs); every value, preset or override, must be finite and in its range.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rose/data/weather_presets.h"

namespace rose::translate {

struct WeatherSpec {
  std::string weather;  // "fog", "rain", "night", "snow", "identity"
  int severity = 3;
  std::map<std::string, double> parameters;

  // Throws rose::core::UsageError naming the weather and the key when it is missing: every value
  // comes from the preset (manifests/weather), never from a translator's own default.
  double get(const std::string& key) const;
  // Parameters as a JSON object string, keys sorted (what the catalog records).
  std::string parameters_json() const;
};

struct ParameterRange {
  double min = 0.0;
  double max = 0.0;
};

struct WeatherPreset {
  std::string weather;
  int default_severity = 3;
  std::map<std::string, double> shared;
  std::map<int, std::map<std::string, double>> severities;
  std::map<std::string, ParameterRange> ranges;  // the parameters this weather has
  std::vector<std::vector<std::string>> increasing;
  bool camera = false;  // `camera: true`: photographed with camera_model.h's camera_* parameters
  std::optional<data::SeverityAxis> axis;  // the physical measure of its severities

  bool has_parameter(const std::string& key) const { return ranges.count(key) != 0; }
};

// Reads one preset file and checks its values against its own schema; throws
// rose::core::FileError naming the file.
WeatherPreset load_weather_preset(const std::filesystem::path& path);

// The preset folders and their lookup are libdata's: every reader of presets shares them.
using data::find_weather_preset;
using data::preset_folders;

// Preset + severity (0 = the preset's default) + the overrides of the parameters it has -> a
// resolved spec. Throws UsageError for a severity the preset does not define, and for an override
// that is not finite, is out of its range or breaks an increasing group.
WeatherSpec resolve_weather(const WeatherPreset& preset, int severity,
                            const std::map<std::string, double>& overrides = {});

// Throws UsageError naming the key and listing each weather's parameters when an override is a
// parameter of none of `presets` (a typo must not be ignored silently).
void require_known_overrides(const std::vector<WeatherPreset>& presets,
                             const std::map<std::string, double>& overrides);

// "key=value" -> (key, value); throws UsageError otherwise.
std::pair<std::string, double> parse_override(const std::string& text);
// A YAML file of key: number pairs; throws FileError.
std::map<std::string, double> load_overrides(const std::filesystem::path& path);

}  // namespace rose::translate
