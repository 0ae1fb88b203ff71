#include "adapters/kitti2015_adapter.h"

#include "adapters/kitti_layout.h"
#include "rose/data/calibration_io.h"

namespace rose::data::adapters {

ScanResult Kitti2015Adapter::scan(const std::filesystem::path& root) const {
  return scan_kitti_layout(root, {name(), "image_2", "image_3", "disp_occ_0", "disp_noc_0",
                                  "obj_map", "calib_cam_to_cam"});
}

Calibration Kitti2015Adapter::read_calibration(const std::filesystem::path& root,
                                               const StereoSample& sample) const {
  return read_kitti2015_calibration(root / sample.files.calibration.value());
}

}  // namespace rose::data::adapters
