#include "rose/data/dataset_layout.h"

#include <algorithm>
#include <vector>

namespace rose::data {

namespace fs = std::filesystem;

namespace {

bool name_contains(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

bool is_one_of(const std::string& name, std::initializer_list<const char*> names) {
  return std::any_of(names.begin(), names.end(), [&](const char* n) { return name == n; });
}

bool path_exists(const fs::path& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

// How many of `names` are in `folder`.
int present(const fs::path& folder, std::initializer_list<const char*> names) {
  return static_cast<int>(std::count_if(
      names.begin(), names.end(), [&](const char* name) { return path_exists(folder / name); }));
}

// Whether `folder` holds an entry whose name contains `part`.
bool holds_entry_with(const fs::path& folder, const char* part) {
  std::error_code ec;
  for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::directory_iterator();
       it.increment(ec))
    if (name_contains(it->path().filename().string(), part)) return true;
  return false;
}

// The KITTI folders below training/ and testing/ (kitti2015_adapter.cpp, kitti2012_adapter.cpp;
// the flow folders of the same archives too). A ground-truth folder is the dataset's wherever it
// is; an image folder only beside another of the layout's folders, since a dir: predictor's tree
// mirrors the left images' paths (training/image_2/...) and is a user's own.
std::string kitti_layout(const std::vector<std::string>& folders, const fs::path& split) {
  if (folders.size() < 2 || !is_one_of(folders[folders.size() - 2], {"training", "testing"}))
    return "";
  const std::string& folder = folders.back();
  if (is_one_of(folder, {"disp_occ_0", "disp_noc_0", "disp_occ_1", "disp_noc_1", "obj_map",
                         "flow_occ", "flow_noc"}))
    return "kitti2015";
  if (is_one_of(folder, {"disp_occ", "disp_noc", "disp_refl_occ", "disp_refl_noc"}))
    return "kitti2012";
  if (is_one_of(folder, {"image_2", "image_3", "calib_cam_to_cam"}) &&
      present(split, {"image_2", "image_3", "disp_occ_0", "calib_cam_to_cam"}) >= 2)
    return "kitti2015";
  if (is_one_of(folder, {"colored_0", "colored_1", "calib"}) &&
      present(split, {"colored_0", "colored_1", "disp_occ", "calib"}) >= 2)
    return "kitti2012";
  return "";
}

// A Middlebury 2014 or ETH3D two-view scene: its file names, in a folder that holds another of
// them (so that a prediction a user calls disp0.pfm in a folder of their own stays theirs).
std::string scene_layout(const fs::path& file) {
  static const std::initializer_list<const char*> kSceneFiles = {
      "im0.png",     "im1.png",       "disp0.pfm",     "disp0GT.pfm", "disp1.pfm",
      "disp1GT.pfm", "mask0nocc.png", "mask1nocc.png", "calib.txt"};
  const std::string name = file.filename().string();
  if (!is_one_of(name, kSceneFiles)) return "";
  for (const char* other : kSceneFiles)
    if (name != other && path_exists(file.parent_path() / other)) return "middlebury2014 or eth3d";
  return "";
}

}  // namespace

std::string dataset_layout_of(const fs::path& file) {
  std::error_code ec;
  const fs::path absolute = fs::weakly_canonical(fs::absolute(file, ec), ec);
  std::vector<std::string> folders;  // from the root down to the file's folder
  std::vector<fs::path> at;          // each as a path
  fs::path walked;
  for (const fs::path& part : absolute.parent_path()) {
    walked /= part;
    folders.push_back(part.string());
    at.push_back(walked);
  }
  if (folders.empty()) return "";
  if (std::string kitti = kitti_layout(folders, at.back().parent_path()); !kitti.empty())
    return kitti;
  if (std::string scene = scene_layout(absolute); !scene.empty()) return scene;
  const std::string& folder = folders.back();
  for (std::size_t i = 1; i < folders.size(); ++i) {
    const std::string& part = folders[i];
    const fs::path& parent = at[i - 1];
    // SceneFlow: <subset>/{disparity,frames_finalpass,frames_cleanpass}/<path>/{left,right}/.
    if (is_one_of(folder, {"left", "right"}) &&
        (is_one_of(part, {"disparity", "disparity_change"}) ||
         (is_one_of(part, {"frames_finalpass", "frames_cleanpass"}) &&
          path_exists(parent / "disparity"))))
      return "sceneflow";
    // DrivingStereo: folders named *-disparity-map*, *-left-image*, ... anywhere below the root.
    if (name_contains(part, "disparity-map") || name_contains(part, "depth-map") ||
        ((name_contains(part, "left-image") || name_contains(part, "right-image")) &&
         holds_entry_with(parent, "disparity-map")))
      return "drivingstereo";
    // MS2: proj_depth/<seq>/... ground truth, sync_data/<seq>/... images beside it.
    if (i + 2 < folders.size() &&
        (part == "proj_depth" || (part == "sync_data" && path_exists(parent / "proj_depth"))))
      return "ms2";
    // Virtual KITTI 2: <scene>/<variation>/frames/<depth|rgb|...>/Camera_<n>/; the rgb images
    // where the depth or the calibration is beside them.
    if (part == "frames" && i + 2 < folders.size() && folders[i + 2].rfind("Camera_", 0) == 0 &&
        (folders[i + 1] == "depth" || path_exists(at[i] / "depth") ||
         path_exists(parent / "intrinsic.txt")))
      return "vkitti2";
  }
  return "";
}

}  // namespace rose::data
