#include "rose/data/weather_presets.h"

#include "rose/core/error.h"
#include "rose/core/settings_reader.h"
#include "rose/data/yaml_file.h"

namespace rose::data {

namespace fs = std::filesystem;

std::vector<fs::path> preset_folders(const fs::path& manifest_folder) {
  return {manifest_folder / "weather", manifest_folder / "rig"};
}

fs::path find_weather_preset(const std::vector<fs::path>& folders, const std::string& name) {
  std::string searched;
  for (const fs::path& folder : folders) {
    const fs::path path = folder / (name + ".yaml");
    std::error_code ec;
    if (fs::is_regular_file(path, ec)) return path;
    searched += (searched.empty() ? "" : ", ") + folder.string();
  }
  throw core::UsageError("no preset for '" + name + "' (looked for " + name + ".yaml in " +
                         (searched.empty() ? std::string("no folder") : searched) + ")");
}

std::optional<SeverityAxis> severity_axis_of(const fs::path& path, const nlohmann::json& axis) {
  if (axis.is_null()) return std::nullopt;
  core::SettingsReader read = core::file_settings_reader(path, axis, "axis");
  for (const char* key : {"parameter", "label"})
    if (!read.has(key)) read.fail(key, "is missing (axis: {parameter: NAME, label: TEXT})");
  SeverityAxis result{read.text("parameter", ""), read.text("label", "")};
  read.refuse_unread_keys();
  return result;
}

std::optional<SeverityAxis> read_severity_axis(const fs::path& path) {
  const nlohmann::json tree = yaml_as_text_tree(path, load_yaml_map(path, "a preset"), "");
  return severity_axis_of(
      path, tree.is_object() && tree.contains("axis") ? tree["axis"] : nlohmann::json());
}

}  // namespace rose::data
