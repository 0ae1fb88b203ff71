#pragma once

#include "rose/data/dataset_adapter.h"

namespace rose::data::adapters {

// SceneFlow (FlyingThings3D, Monkaa, Driving): every frames_finalpass folder below the root (or
// frames_cleanpass where a subset has no final pass) with its sibling disparity/ folder:
//   frames_finalpass/<path>/left/NNNN.png, .../right/NNNN.png
//   disparity/<path>/left/NNNN.pfm, disparity/<path>/right/NNNN.pfm
// The split is TRAIN/TEST from the path ("train" where the subset has none). There is no
// calibration file: the renderer's virtual rig is fx = fy = 1050 px (450 px for Driving's 15 mm
// sequences), principal point (479.5, 269.5), baseline 1 scene unit. Disparity is read as its
// absolute value, since some subsets store it negated.
class SceneFlowAdapter : public DatasetAdapter {
 public:
  std::string name() const override { return "sceneflow"; }
  ScanResult scan(const std::filesystem::path& root) const override;
  Calibration read_calibration(const std::filesystem::path& root,
                               const StereoSample& sample) const override;
  StereoFrame load_ground_truth(const std::filesystem::path& root,
                                const StereoSample& sample) const override;
};

}  // namespace rose::data::adapters
