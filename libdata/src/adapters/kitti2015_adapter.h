#pragma once

#include "rose/data/dataset_adapter.h"

namespace rose::data::adapters {

// KITTI 2015 stereo: training/{image_2, image_3, disp_occ_0, disp_noc_0, obj_map,
// calib_cam_to_cam}; testing/ has images and calibration only.
class Kitti2015Adapter : public DatasetAdapter {
 public:
  std::string name() const override { return "kitti2015"; }
  ScanResult scan(const std::filesystem::path& root) const override;
  Calibration read_calibration(const std::filesystem::path& root,
                               const StereoSample& sample) const override;
};

}  // namespace rose::data::adapters
