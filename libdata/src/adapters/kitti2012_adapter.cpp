#include "adapters/kitti2012_adapter.h"

#include "adapters/kitti_layout.h"
#include "rose/data/calibration_io.h"

namespace rose::data::adapters {

ScanResult Kitti2012Adapter::scan(const std::filesystem::path& root) const {
  return scan_kitti_layout(root,
                           {name(), "colored_0", "colored_1", "disp_occ", "disp_noc", "", "calib"});
}

Calibration Kitti2012Adapter::read_calibration(const std::filesystem::path& root,
                                               const StereoSample& sample) const {
  return read_kitti2012_calibration(root / sample.files.calibration.value());
}

}  // namespace rose::data::adapters
