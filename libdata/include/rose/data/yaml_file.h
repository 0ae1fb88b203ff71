#pragma once

// Reading the toolkit's YAML files (manifests, presets, suites): a file that cannot be opened or
// parsed gives a FileError naming it.

#include <filesystem>

#include <yaml-cpp/yaml.h>

namespace rose::data {

YAML::Node load_yaml_file(const std::filesystem::path& path);

}  // namespace rose::data
