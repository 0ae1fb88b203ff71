#pragma once

// Dataset manifests (manifests/datasets/<name>.yaml): a dataset's layout described for people,
// and its defaults for the tools (maximum disparity, PNG disparity scale, splits).

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rose::data {

struct DatasetManifest {
  std::string name;  // the adapter name
  std::string description;
  std::string layout;          // free text
  double max_disparity = 192;  // pixels; ground truth at or above is not scored by default
  double disparity_scale = 256;
  std::vector<std::string> splits;
  std::vector<std::string> weather;  // weather labels the data itself carries
  // Named lists of sequences, facts about the data (e.g. DrivingStereo's good-visibility training
  // sequences as the RoSe authors list them), that recipes select by name (training.md).
  std::map<std::string, std::vector<std::string>> sequence_lists;
};

// Throws FileError naming the file for a YAML error or a missing required key ("name").
DatasetManifest load_dataset_manifest(const std::filesystem::path& path);

// Sequence names from a selection as users write it: an entry that names one of the dataset's
// sequence_lists (manifests/datasets/<dataset>.yaml) stands for its sequences, any other entry is
// a sequence. Throws FileError naming the manifest when a named list is empty.
std::vector<std::string> resolve_sequence_names(const std::optional<std::string>& dataset,
                                                const std::vector<std::string>& entries);

// The manifests/ folder: $ROSE_MANIFESTS when set, else the source tree's manifests/.
std::filesystem::path default_manifest_folder();

// A manifest given by name (manifests/<kind>/<name>.yaml) or by path, called `what` in errors
// ("benchmark suite", ...): an unknown name is a UsageError that lists the names there are; a
// path (one with a folder or a .yaml extension) that is no file is a FileError naming it.
std::filesystem::path find_manifest(const std::string& kind, const std::string& name_or_path,
                                    const std::string& what);

}  // namespace rose::data
