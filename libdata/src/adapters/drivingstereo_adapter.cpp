#include "adapters/drivingstereo_adapter.h"

#include <algorithm>
#include <map>

#include "adapters/adapter_support.h"
#include "rose/core/error.h"
#include "rose/data/calibration_io.h"

namespace rose::data::adapters {
namespace fs = std::filesystem;

namespace {

const char* const kWeatherFolders[] = {"sunny", "cloudy", "foggy", "rainy"};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// The deepest folders whose name contains "left-image" (test-left-image/left-image-half-size
// gives the inner one).
std::vector<fs::path> left_image_roots(const fs::path& root) {
  const auto candidates = find_folders(root, [](const fs::path& folder) {
    return contains(folder.filename().string(), "left-image");
  });
  std::vector<fs::path> deepest;
  for (const fs::path& candidate : candidates) {
    const std::string prefix = candidate.string() + "/";
    const bool has_inner =
        std::any_of(candidates.begin(), candidates.end(), [&](const fs::path& other) {
          return other.string().compare(0, prefix.size(), prefix) == 0;
        });
    if (!has_inner) deepest.push_back(candidate);
  }
  return deepest;
}

struct Labels {
  std::string split;
  std::string weather;
};

Labels labels_for(const std::string& relative_folder) {
  for (const auto& component : fs::path(relative_folder)) {
    for (const char* weather : kWeatherFolders)
      if (component == weather) return {weather, weather};
  }
  const std::string first = fs::path(relative_folder).begin()->string();
  if (first.rfind("train", 0) == 0) return {"train", "clear"};
  if (first.rfind("test", 0) == 0) return {"test", "clear"};
  return {"all", "clear"};
}

// sequence name -> calibration files (root-relative) found for it.
std::map<std::string, std::vector<std::string>> calibration_files(const fs::path& root) {
  std::map<std::string, std::vector<std::string>> files;
  for (const fs::path& folder : find_folders(
           root, [](const fs::path& f) { return contains(f.filename().string(), "calib"); })) {
    for (const std::string& name : FolderListing(folder).sorted({".txt"}))
      files[stem_of(name)].push_back(relative_path(folder / name, root));
  }
  return files;
}

std::optional<std::string> pick_calibration(const std::vector<std::string>& candidates,
                                            bool full_size) {
  if (candidates.empty()) return std::nullopt;
  for (const std::string& candidate : candidates)
    if (contains(candidate, "full") == full_size) return candidate;
  return candidates.front();
}

}  // namespace

ScanResult DrivingStereoAdapter::scan(const fs::path& root) const {
  const auto left_roots = left_image_roots(root);
  if (left_roots.empty())
    throw_not_layout(root, name(),
                     "no folder named like train-left-image or left-image-half-size below it");
  const auto calibrations = calibration_files(root);

  ScanResult result;
  for (const fs::path& left_root : left_roots) {
    const std::string left_relative = relative_path(left_root, root);
    const Labels labels = labels_for(left_relative);
    const bool full_size =
        contains(left_relative, "full-size") || contains(left_relative, "full-image");

    // Images sit either in <seq>/ subfolders or directly in the left-image folder.
    std::vector<std::pair<std::string, fs::path>> folders{{"", left_root}};
    for (const fs::path& sub :
         find_folders(left_root, [&](const fs::path& f) { return f.parent_path() == left_root; }))
      folders.emplace_back(sub.filename().string(), sub);

    for (const auto& [sequence_folder, folder] : folders) {
      const std::string relative = relative_path(folder, root);
      const std::string right_folder = replace_all(relative, "left-image", "right-image");
      const std::string disparity_folder = replace_all(relative, "left-image", "disparity-map");
      const std::string depth_folder = replace_all(relative, "left-image", "depth-map");
      const FolderListing disparities(root / disparity_folder);
      const FolderListing depths(root / depth_folder);
      for (const std::string& image : FolderListing(folder).sorted({".jpg", ".png"})) {
        StereoSample sample;
        sample.dataset = name();
        sample.split = labels.split;
        sample.weather = labels.weather;
        const std::string stem = stem_of(image);
        sample.sequence =
            sequence_folder.empty() ? stem.substr(0, stem.find('_')) : sequence_folder;
        sample.frame = stem;
        sample.files.left = relative + "/" + image;
        sample.files.right = right_folder + "/" + image;
        sample.files.disparity = if_listed(disparities, disparity_folder, stem + ".png");
        sample.files.depth = if_listed(depths, depth_folder, stem + ".png");
        sample.disparity_scale = full_size ? 128.0 : 256.0;
        const auto found = calibrations.find(sample.sequence);
        if (found != calibrations.end())
          sample.files.calibration = pick_calibration(found->second, full_size);
        result.samples.push_back(std::move(sample));
      }
    }
  }
  return result;
}

Calibration DrivingStereoAdapter::read_calibration(const fs::path& root,
                                                   const StereoSample& sample) const {
  if (!sample.files.calibration)
    throw core::FileError(root / sample.files.left, "no calibration file for sequence '" +
                                                        sample.sequence + "' (looked for " +
                                                        sample.sequence +
                                                        ".txt in every folder named *calib*)");
  return read_drivingstereo_calibration(root / *sample.files.calibration);
}

}  // namespace rose::data::adapters
