#include "adapters/vkitti2_adapter.h"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <limits>
#include <map>

#include "adapters/adapter_support.h"
#include "rose/core/error.h"
#include "rose/data/calibration_io.h"
#include "rose/data/disparity_png.h"
#include "rose/data/image_io.h"

namespace rose::data::adapters {
namespace fs = std::filesystem;

namespace {

const std::string kLeftCamera = "Camera_0";
const std::string kRightCamera = "Camera_1";
// The depth renderer clips at 655.35 m: this value marks the sky and everything beyond.
constexpr int kBeyondRange = 65535;

bool all_digits(const std::string& text) {
  return !text.empty() &&
         std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
}

bool is_scene_folder(const fs::path& folder) {
  const std::string name = folder.filename().string();
  return name.size() > 5 && name.compare(0, 5, "Scene") == 0 && all_digits(name.substr(5));
}

// The digits of "rgb_NNNNN.jpg", or "" for a name that is not a frame's.
std::string frame_of(const std::string& image) {
  const std::string stem = stem_of(image);
  if (stem.size() <= 4 || stem.compare(0, 4, "rgb_") != 0) return "";
  const std::string digits = stem.substr(4);
  return all_digits(digits) ? digits : "";
}

// What the variation renders: fog and rain are those weathers (under DrivingStereo's labels, so
// that one label means one weather in every catalog); clone, the camera rotations, morning,
// overcast and sunset show clear weather.
std::string weather_of(const std::string& variation) {
  if (variation == "fog") return "foggy";
  if (variation == "rain") return "rainy";
  return "clear";
}

// The folder ("" for the root, else "<folder below the root>/") holding each kind of file of one
// scene variation: the images, the depth, the text ground truth (intrinsic.txt, extrinsic.txt).
struct VariationTrees {
  std::optional<std::string> images, depth, text;
};

// SceneNN/<variation> -> where its files are, for every SceneNN/<variation>/ folder in the root
// (a merged tree) or in a folder directly below it (the archives unpacked side by side).
std::map<std::string, VariationTrees> find_variations(const fs::path& root) {
  const auto levels_below_root = [&](const fs::path& folder) {
    const fs::path relative = folder.lexically_relative(root);
    return std::distance(relative.begin(), relative.end());
  };
  const auto is_variation_folder = [&](const fs::path& folder) {
    const auto levels = levels_below_root(folder);
    return (levels == 2 || levels == 3) && is_scene_folder(folder.parent_path());
  };
  std::map<std::string, VariationTrees> variations;
  for (const fs::path& folder : find_folders(root, is_variation_folder)) {
    const fs::path tree_folder = folder.parent_path().parent_path();
    const bool merged = levels_below_root(folder) == 2;  // SceneNN/<variation> in the root itself
    const std::string tree = merged ? "" : relative_path(tree_folder, root) + "/";
    VariationTrees& trees = variations[relative_path(folder, tree_folder)];
    const fs::path frames = folder / "frames";
    if (!trees.images && folder_exists(frames / "rgb" / kLeftCamera)) trees.images = tree;
    if (!trees.depth && folder_exists(frames / "depth" / kLeftCamera)) trees.depth = tree;
    if (!trees.text && FolderListing(folder).contains("intrinsic.txt")) trees.text = tree;
  }
  return variations;
}

int frame_number(const fs::path& root, const StereoSample& sample) {
  if (!all_digits(sample.frame) || sample.frame.size() > 9)
    throw core::FileError(root / sample.files.left,
                          "frame '" + sample.frame + "' is not a Virtual KITTI 2 frame number");
  return std::stoi(sample.frame);
}

// A Virtual KITTI 2 depth map in metres: a 16-bit grey PNG in centimetres, where 0 (no depth) and
// kBeyondRange are unknown (NaN).
cv::Mat1f read_depth_metres(const fs::path& path) {
  const cv::Mat centimetres = read_image(path);
  if (centimetres.type() != CV_16UC1)
    throw core::FileError(path,
                          "a Virtual KITTI 2 depth map must be a 16-bit single-channel PNG "
                          "(depth in centimetres)");
  // The 16-bit PNG codec of disparity maps: value / scale, 0 -> NaN.
  cv::Mat1f metres = decode_disparity_png_values(centimetres, 100.0);
  metres.setTo(std::numeric_limits<float>::quiet_NaN(), centimetres == kBeyondRange);
  return metres;
}

// The rig Virtual KITTI 2 publishes for every scene and variation (1242x375 images).
Calibration published_calibration() {
  Calibration calibration;
  calibration.fx = calibration.fy = 725.0087;
  calibration.cx = 620.5;
  calibration.cy = 187.0;
  calibration.baseline_m = 0.532725;
  return calibration;
}

}  // namespace

ScanResult Vkitti2Adapter::scan(const fs::path& root) const {
  ScanResult result;
  for (const auto& [variation_path, trees] : find_variations(root)) {
    if (!trees.images) continue;
    const std::string variation = fs::path(variation_path).filename().string();
    const std::string images = *trees.images + variation_path + "/frames/rgb/";
    const std::string depth_folder =
        trees.depth ? *trees.depth + variation_path + "/frames/depth/" + kLeftCamera : "";
    const FolderListing depths = trees.depth ? FolderListing(root / depth_folder) : FolderListing();
    const FolderListing left_images(root / (images + kLeftCamera));
    for (const std::string& image : left_images.sorted({".jpg", ".png"})) {
      const std::string left = images + kLeftCamera + "/" + image;
      const std::string frame = frame_of(image);
      if (frame.empty()) {
        result.problems.push_back({left, "not a Virtual KITTI 2 frame (rgb_NNNNN.jpg)"});
        continue;
      }
      StereoSample sample;
      sample.dataset = name();
      sample.split = "train";
      sample.sequence = variation_path;
      sample.frame = frame;
      sample.weather = weather_of(variation);
      sample.files.left = left;
      sample.files.right = images + kRightCamera + "/" + image;
      sample.files.depth = if_listed(depths, depth_folder, "depth_" + frame + ".png");
      if (trees.text) sample.files.calibration = *trees.text + variation_path + "/intrinsic.txt";
      result.samples.push_back(std::move(sample));
    }
  }
  if (result.samples.empty())
    throw_not_layout(root, name(),
                     "no SceneNN/<variation>/frames/rgb/Camera_0/rgb_NNNNN.jpg in it or in a "
                     "folder directly below it (such as vkitti_2.0.3_rgb/)");
  return result;
}

Calibration Vkitti2Adapter::read_calibration(const fs::path& root,
                                             const StereoSample& sample) const {
  if (!sample.files.calibration) return published_calibration();
  const fs::path intrinsics = root / *sample.files.calibration;
  return read_vkitti2_calibration(intrinsics, intrinsics.parent_path() / "extrinsic.txt",
                                  frame_number(root, sample));
}

StereoFrame Vkitti2Adapter::load_ground_truth(const fs::path& root,
                                              const StereoSample& sample) const {
  StereoFrame frame;
  frame.calibration = sample.calibration;
  if (sample.files.depth)
    frame.disparity =
        disparity_from_depth(read_depth_metres(root / *sample.files.depth), sample.calibration);
  return frame;
}

}  // namespace rose::data::adapters
