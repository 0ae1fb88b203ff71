#include "adapters/sceneflow_adapter.h"

#include "adapters/adapter_support.h"

namespace rose::data::adapters {
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> render_pass_folders(const fs::path& root) {
  auto passes =
      find_folders(root, [](const fs::path& f) { return f.filename() == "frames_finalpass"; });
  for (const fs::path& clean :
       find_folders(root, [](const fs::path& f) { return f.filename() == "frames_cleanpass"; })) {
    if (!folder_exists(clean.parent_path() / "frames_finalpass")) passes.push_back(clean);
  }
  return passes;
}

std::string split_of(const std::string& relative) {
  for (const auto& component : fs::path(relative)) {
    if (component == "TRAIN") return "train";
    if (component == "TEST") return "test";
  }
  return "train";
}

}  // namespace

ScanResult SceneFlowAdapter::scan(const fs::path& root) const {
  const auto passes = render_pass_folders(root);
  if (passes.empty())
    throw_not_layout(root, name(), "no frames_finalpass or frames_cleanpass folder below it");
  ScanResult result;
  for (const fs::path& pass : passes) {
    const fs::path disparity_root = pass.parent_path() / "disparity";
    const std::string subset =
        pass.parent_path() == root ? "" : relative_path(pass.parent_path(), root) + "/";
    for (const fs::path& left_folder :
         find_folders(pass, [](const fs::path& f) { return f.filename() == "left"; })) {
      const std::string inner =
          relative_path(left_folder.parent_path(), pass);  // e.g. TRAIN/A/0000
      const FolderListing left(left_folder);
      const FolderListing disparities(disparity_root / inner / "left");
      const FolderListing right_disparities(disparity_root / inner / "right");
      const std::string images = relative_path(left_folder.parent_path(), root) + "/";
      const std::string disparity_folder = relative_path(disparity_root / inner, root) + "/";
      for (const std::string& image : left.sorted({".png", ".webp"})) {
        StereoSample sample;
        sample.dataset = name();
        sample.split = split_of(inner);
        sample.sequence = subset + inner;
        sample.frame = stem_of(image);
        sample.files.left = images + "left/" + image;
        sample.files.right = images + "right/" + image;
        const std::string pfm = sample.frame + ".pfm";
        sample.files.disparity = if_listed(disparities, disparity_folder + "left", pfm);
        sample.files.disparity_right =
            if_listed(right_disparities, disparity_folder + "right", pfm);
        result.samples.push_back(std::move(sample));
      }
    }
  }
  return result;
}

Calibration SceneFlowAdapter::read_calibration(const fs::path&, const StereoSample& sample) const {
  Calibration calibration;
  const bool wide_angle = sample.sequence.find("15mm_focallength") != std::string::npos;
  calibration.fx = calibration.fy = wide_angle ? 450.0 : 1050.0;
  calibration.cx = 479.5;
  calibration.cy = 269.5;
  calibration.baseline_m = 1.0;
  return calibration;
}

StereoFrame SceneFlowAdapter::load_ground_truth(const fs::path& root,
                                                const StereoSample& sample) const {
  StereoFrame frame = DatasetAdapter::load_ground_truth(root, sample);
  if (!frame.disparity.empty()) frame.disparity = cv::abs(frame.disparity);
  if (!frame.disparity_right.empty()) frame.disparity_right = cv::abs(frame.disparity_right);
  return frame;
}

}  // namespace rose::data::adapters
