#include "adapters/kitti_layout.h"

#include <algorithm>
#include <cctype>

#include "adapters/adapter_support.h"

namespace rose::data::adapters {
namespace fs = std::filesystem;

namespace {

bool is_reference_frame(const std::string& name) {
  // %06d_10.png
  if (name.size() != 13 || name.compare(6, 7, "_10.png") != 0) return false;
  return std::all_of(name.begin(), name.begin() + 6, [](char c) { return std::isdigit(c); });
}

}  // namespace

ScanResult scan_kitti_layout(const fs::path& root, const KittiLayout& layout) {
  ScanResult result;
  bool found_split = false;
  for (const std::string split : {"training", "testing"}) {
    const fs::path split_root = root / split;
    if (!folder_exists(split_root / layout.left_folder)) continue;
    found_split = true;
    const FolderListing left(split_root / layout.left_folder);
    const FolderListing disparity(split_root / layout.disparity_folder);
    const FolderListing noc(split_root / layout.noc_folder);
    const FolderListing objects = layout.object_map_folder.empty()
                                      ? FolderListing()
                                      : FolderListing(split_root / layout.object_map_folder);
    for (const std::string& name : left.sorted({".png"})) {
      if (!is_reference_frame(name)) continue;
      StereoSample sample;
      sample.dataset = layout.dataset;
      sample.split = split;
      sample.frame = stem_of(name);
      const std::string prefix = split + "/";
      sample.files.left = prefix + layout.left_folder + "/" + name;
      sample.files.right = prefix + layout.right_folder + "/" + name;
      sample.files.disparity = if_listed(disparity, prefix + layout.disparity_folder, name);
      sample.files.disparity_noc = if_listed(noc, prefix + layout.noc_folder, name);
      if (!layout.object_map_folder.empty())
        sample.files.object_map = if_listed(objects, prefix + layout.object_map_folder, name);
      sample.files.calibration =
          prefix + layout.calibration_folder + "/" + name.substr(0, 6) + ".txt";
      result.samples.push_back(std::move(sample));
    }
  }
  if (!found_split)
    throw_not_layout(
        root, layout.dataset,
        "expected training/" + layout.left_folder + " or testing/" + layout.left_folder);
  return result;
}

}  // namespace rose::data::adapters
