#pragma once

#include "rose/data/dataset_adapter.h"

namespace rose::data::adapters {

// MS2 (KAIST multi-spectral stereo), RGB pair:
//   sync_data/<seq>/rgb/img_left/*.png, img_right/*.png, sync_data/<seq>/calib.npy
//   proj_depth/<seq>/rgb/disp_filtered/*.png (disparity x 256), else depth_filtered/*.png
//   (metres x 256, converted to disparity with the calibration on load)
//   <split>_list.txt at the root: one sequence per line (train, val, test_day, test_night,
//   test_rainy). A split whose name says night or rain carries that weather label.
class Ms2Adapter : public DatasetAdapter {
 public:
  std::string name() const override { return "ms2"; }
  ScanResult scan(const std::filesystem::path& root) const override;
  Calibration read_calibration(const std::filesystem::path& root,
                               const StereoSample& sample) const override;
};

}  // namespace rose::data::adapters
