#include "rose/data/dataset_manifest.h"

#include <yaml-cpp/yaml.h>

#include <cstdlib>

#include "rose/data/error.h"
#include "rose/data/yaml_file.h"

namespace rose::data {

DatasetManifest load_dataset_manifest(const std::filesystem::path& path) {
  const YAML::Node root = load_yaml_file(path);
  if (!root.IsMap()) throw FileError(path, "a dataset manifest must be a map of key: value");
  if (!root["name"]) throw FileError(path, "manifest has no 'name'");
  try {
    DatasetManifest manifest;
    manifest.name = root["name"].as<std::string>();
    manifest.description = root["description"].as<std::string>("");
    manifest.layout = root["layout"].as<std::string>("");
    manifest.max_disparity = root["max_disparity"].as<double>(manifest.max_disparity);
    manifest.disparity_scale = root["disparity_scale"].as<double>(manifest.disparity_scale);
    manifest.splits = root["splits"].as<std::vector<std::string>>(std::vector<std::string>{});
    manifest.weather = root["weather"].as<std::vector<std::string>>(std::vector<std::string>{});
    return manifest;
  } catch (const YAML::Exception& error) {
    throw FileError(path, std::string("malformed manifest: ") + error.what());
  }
}

std::filesystem::path default_manifest_folder() {
  if (const char* folder = std::getenv("ROSE_MANIFESTS")) return folder;
  return ROSE_SOURCE_MANIFESTS;
}

}  // namespace rose::data

namespace rose::data {

std::filesystem::path find_manifest(const std::string& kind, const std::string& name_or_path,
                                    const std::string& what) {
  namespace fs = std::filesystem;
  const fs::path as_path(name_or_path);
  if (fs::is_regular_file(as_path)) return as_path;
  const fs::path in_manifests = default_manifest_folder() / kind / (name_or_path + ".yaml");
  if (fs::is_regular_file(in_manifests)) return in_manifests;
  throw FileError(in_manifests, "no such " + what + " (give a name from " +
                                    in_manifests.parent_path().string() + " or a file)");
}

}  // namespace rose::data
