#include "rose/data/dataset_manifest.h"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <set>
#include <string>

#include "rose/core/error.h"
#include "rose/data/yaml_file.h"

namespace rose::data {

DatasetManifest load_dataset_manifest(const std::filesystem::path& path) {
  const YAML::Node root = load_yaml_map(path, "a dataset manifest");
  if (!root["name"]) throw core::FileError(path, "manifest has no 'name'");
  try {
    DatasetManifest manifest;
    manifest.name = root["name"].as<std::string>();
    manifest.description = root["description"].as<std::string>("");
    manifest.layout = root["layout"].as<std::string>("");
    manifest.max_disparity = root["max_disparity"].as<double>(manifest.max_disparity);
    manifest.disparity_scale = root["disparity_scale"].as<double>(manifest.disparity_scale);
    manifest.splits = root["splits"].as<std::vector<std::string>>(std::vector<std::string>{});
    manifest.weather = root["weather"].as<std::vector<std::string>>(std::vector<std::string>{});
    manifest.sequence_lists =
        root["sequence_lists"].as<std::map<std::string, std::vector<std::string>>>(
            std::map<std::string, std::vector<std::string>>{});
    return manifest;
  } catch (const YAML::Exception& error) {
    throw core::FileError(path, std::string("malformed manifest: ") + error.what());
  }
}

std::vector<std::string> resolve_sequence_names(const std::optional<std::string>& dataset,
                                                const std::vector<std::string>& entries) {
  if (entries.empty() || !dataset) return entries;
  const std::filesystem::path manifest =
      default_manifest_folder() / "datasets" / (*dataset + ".yaml");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(manifest, ec)) return entries;
  const std::map<std::string, std::vector<std::string>> lists =
      load_dataset_manifest(manifest).sequence_lists;
  std::vector<std::string> sequences;
  for (const std::string& entry : entries) {
    const auto list = lists.find(entry);
    if (list == lists.end()) {
      sequences.push_back(entry);
      continue;
    }
    if (list->second.empty())
      throw core::FileError(manifest, "sequence_lists: " + entry + " is empty");
    sequences.insert(sequences.end(), list->second.begin(), list->second.end());
  }
  return sequences;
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
  const fs::path folder = default_manifest_folder() / kind;
  const fs::path in_manifests = folder / (name_or_path + ".yaml");
  if (fs::is_regular_file(in_manifests)) return in_manifests;
  if (as_path.has_parent_path() || as_path.extension() == ".yaml")
    throw core::FileError(as_path, "no such " + what + " file");
  std::set<std::string> names;
  std::error_code ignored;
  for (const auto& entry : fs::directory_iterator(folder, ignored))
    if (entry.path().extension() == ".yaml") names.insert(entry.path().stem().string());
  std::string listed;
  for (const std::string& name : names) listed += (listed.empty() ? "" : ", ") + name;
  throw core::UsageError("no " + what + " named '" + name_or_path + "' (in " + folder.string() +
                         ": " + (listed.empty() ? "none" : listed) + "; or give a file)");
}

}  // namespace rose::data
