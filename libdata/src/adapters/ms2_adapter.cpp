#include "adapters/ms2_adapter.h"

#include <fstream>
#include <map>
#include <sstream>

#include "adapters/adapter_support.h"
#include "rose/core/regular_file.h"
#include "rose/data/calibration_io.h"

namespace rose::data::adapters {
namespace fs = std::filesystem;

namespace {

// By the words of the split name: "test_night" -> night, "test_rainy" -> rainy ("train" is not
// rain).
std::string weather_of_split(const std::string& split) {
  std::istringstream words(split);
  std::string word;
  while (std::getline(words, word, '_')) {
    if (word == "night") return "night";
    if (word == "rain" || word == "rainy") return "rainy";
  }
  return "clear";
}

// sequence -> split, from the <split>_list.txt files at the root.
std::map<std::string, std::string> read_split_lists(const fs::path& root) {
  std::map<std::string, std::string> splits;
  const std::string suffix = "_list.txt";
  for (const std::string& name : FolderListing(root).sorted({".txt"})) {
    if (name.size() <= suffix.size() ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const std::string split = name.substr(0, name.size() - suffix.size());
    core::regular_file_size(root / name, "a split list");
    std::ifstream in(root / name);
    std::string sequence;
    while (in >> sequence) splits.emplace(sequence, split);
  }
  return splits;
}

}  // namespace

ScanResult Ms2Adapter::scan(const fs::path& root) const {
  if (!folder_exists(root / "sync_data"))
    throw_not_layout(root, name(), "expected a sync_data/ folder");
  const auto splits = read_split_lists(root);

  ScanResult result;
  for (const fs::path& sequence_folder : find_folders(root / "sync_data", [&](const fs::path& f) {
         return f.parent_path() == root / "sync_data";
       })) {
    const std::string sequence = sequence_folder.filename().string();
    const std::string images = "sync_data/" + sequence + "/rgb/";
    const std::string ground_truth = "proj_depth/" + sequence + "/rgb/";
    const FolderListing left(root / (images + "img_left"));
    const FolderListing disparities(root / (ground_truth + "disp_filtered"));
    const FolderListing depths(root / (ground_truth + "depth_filtered"));
    const auto split = splits.find(sequence);
    for (const std::string& image : left.sorted({".png", ".jpg"})) {
      StereoSample sample;
      sample.dataset = name();
      sample.split = split != splits.end() ? split->second : (splits.empty() ? "all" : "unlisted");
      sample.weather = weather_of_split(sample.split);
      sample.sequence = sequence;
      sample.frame = stem_of(image);
      sample.files.left = images + "img_left/" + image;
      sample.files.right = images + "img_right/" + image;
      sample.files.disparity = if_listed(disparities, ground_truth + "disp_filtered", image);
      if (!sample.files.disparity)
        sample.files.depth = if_listed(depths, ground_truth + "depth_filtered", image);
      sample.files.calibration = "sync_data/" + sequence + "/calib.npy";
      result.samples.push_back(std::move(sample));
    }
  }
  return result;
}

Calibration Ms2Adapter::read_calibration(const fs::path& root, const StereoSample& sample) const {
  return read_ms2_calibration(root / sample.files.calibration.value());
}

}  // namespace rose::data::adapters
