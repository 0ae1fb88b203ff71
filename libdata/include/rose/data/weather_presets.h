#pragma once

// Where the presets of weathers (manifests/weather) and rig corruptions (manifests/rig) are, and
// what a reader of a catalog needs of one without synthesising anything: the physical measure its
// severities stand for (`axis`: visibility in metres for fog, a vertical shift in pixels, ...),
// which reports put on the x axis of robustness curves. The rest of a preset is
// libtranslate's (weather_spec.h).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace rose::data {

// The folders presets are looked up in, first to last: <manifests>/weather, <manifests>/rig.
std::vector<std::filesystem::path> preset_folders(const std::filesystem::path& manifest_folder);

// <folder>/<name>.yaml in the first of `folders` that has it; throws core::UsageError naming the
// name and the folders when none has.
std::filesystem::path find_weather_preset(const std::vector<std::filesystem::path>& folders,
                                          const std::string& name);

struct SeverityAxis {
  std::string parameter;  // the preset parameter each severity sets: "visibility_m"
  std::string label;      // with its unit, for an axis: "visibility (m)"
};

// A preset's `axis: {parameter: ..., label: ...}` (its text tree, yaml_file.h); nothing when
// absent. Throws core::FileError naming `path` when it is not such a map.
std::optional<SeverityAxis> severity_axis_of(const std::filesystem::path& path,
                                             const nlohmann::json& axis);

// The axis of the preset file `path` (nothing when it has none); throws core::FileError naming it
// when it cannot be read.
std::optional<SeverityAxis> read_severity_axis(const std::filesystem::path& path);

}  // namespace rose::data
