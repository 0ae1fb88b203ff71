#pragma once

// Reading the toolkit's YAML files (manifests, presets, suites): a file that cannot be opened or
// parsed gives a FileError naming it.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace rose::data {

YAML::Node load_yaml_file(const std::filesystem::path& path);

// load_yaml_file for files whose top level is a map of keys; anything else (a list, a scalar, an
// empty file) is a FileError that says `what` ("a benchmark suite") must be one.
YAML::Node load_yaml_map(const std::filesystem::path& path, const std::string& what);

// The text of a map key; a key that is itself a map or a list (YAML's `? [a, b]: ...`) is a
// FileError naming `where`.
std::string yaml_key_text(const std::filesystem::path& path, const YAML::Node& key,
                          const std::string& where);

// The node as JSON whose scalars are the YAML text (null for an empty value), so that a value
// from a file and one from the command line read alike (settings_reader.h). `where` names the
// node in errors about its keys.
nlohmann::json yaml_as_text_tree(const std::filesystem::path& path, const YAML::Node& node,
                                 const std::string& where);

}  // namespace rose::data
