#include "adapters/middlebury2014_adapter.h"

#include "adapters/adapter_support.h"
#include "rose/data/calibration_io.h"

namespace rose::data::adapters {
namespace fs = std::filesystem;

namespace {

std::optional<std::string> first_listed(const FolderListing& listing, const std::string& folder,
                                        std::initializer_list<const char*> names) {
  for (const char* name : names)
    if (auto found = if_listed(listing, folder, name)) return found;
  return std::nullopt;
}

}  // namespace

ScanResult Middlebury2014Adapter::scan(const fs::path& root) const {
  std::vector<fs::path> scenes;
  for (const fs::path& folder : find_folders(root, [](const fs::path&) { return true; }))
    scenes.push_back(folder);
  scenes.insert(scenes.begin(), root);

  ScanResult result;
  for (const fs::path& scene : scenes) {
    const FolderListing files(scene);
    if (!files.contains("im0.png") || !files.contains("calib.txt")) continue;
    const std::string folder = scene == root ? "" : relative_path(scene, root);
    StereoSample sample;
    sample.dataset = name();
    sample.sequence = scene.filename().string();
    sample.frame = "0";
    sample.files.left = *if_listed(files, folder, "im0.png");
    sample.files.right = folder.empty() ? "im1.png" : folder + "/im1.png";
    sample.files.disparity = first_listed(files, folder, {"disp0.pfm", "disp0GT.pfm"});
    sample.files.disparity_right = first_listed(files, folder, {"disp1.pfm", "disp1GT.pfm"});
    sample.files.noc_mask = if_listed(files, folder, "mask0nocc.png");
    sample.files.calibration = *if_listed(files, folder, "calib.txt");
    const bool directly_under_root = scene == root || scene.parent_path() == root;
    sample.split = directly_under_root ? (sample.files.disparity ? "training" : "test")
                                       : scene.parent_path().filename().string();
    result.samples.push_back(std::move(sample));
  }
  if (result.samples.empty())
    throw_not_layout(root, name(), "no scene folder with im0.png and calib.txt below it");
  return result;
}

Calibration Middlebury2014Adapter::read_calibration(const fs::path& root,
                                                    const StereoSample& sample) const {
  return read_middlebury_calibration(root / sample.files.calibration.value());
}

}  // namespace rose::data::adapters
