#pragma once

#include "rose/data/dataset_adapter.h"

namespace rose::data::adapters {

// KITTI 2012 stereo: training/{colored_0, colored_1, disp_occ, disp_noc, calib}; testing/ has
// images and calibration only.
class Kitti2012Adapter : public DatasetAdapter {
 public:
  std::string name() const override { return "kitti2012"; }
  ScanResult scan(const std::filesystem::path& root) const override;
  Calibration read_calibration(const std::filesystem::path& root,
                               const StereoSample& sample) const override;
};

}  // namespace rose::data::adapters
