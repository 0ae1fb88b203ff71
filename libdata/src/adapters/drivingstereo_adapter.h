#pragma once

#include "rose/data/dataset_adapter.h"

namespace rose::data::adapters {

// DrivingStereo. Image folders are found by name wherever they sit below the root:
//   train-left-image/<seq>/<seq>_<time>.jpg          (split "train", weather "clear")
//   test-left-image/left-image-half-size/<seq>/...   (split "test", weather "clear")
//   <sunny|cloudy|foggy|rainy>/.../left-image-half-size/[<seq>/]...  (split = weather = the label)
// The right image, disparity and depth of a left image sit at the same relative path with
// "left-image" replaced by "right-image", "disparity-map" and "depth-map". Disparity PNGs are
// value/256 at half size and value/128 in "full-size" folders. Calibration is <seq>.txt in any
// folder whose name contains "calib" (a "full" folder is preferred for full-size images).
class DrivingStereoAdapter : public DatasetAdapter {
 public:
  std::string name() const override { return "drivingstereo"; }
  ScanResult scan(const std::filesystem::path& root) const override;
  Calibration read_calibration(const std::filesystem::path& root,
                               const StereoSample& sample) const override;
};

}  // namespace rose::data::adapters
