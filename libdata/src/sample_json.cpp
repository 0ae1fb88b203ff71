#include "rose/data/sample_json.h"

namespace rose::data {

nlohmann::json to_json(const CatalogSample& row) {
  const StereoSample& s = row.sample;
  const Calibration& c = s.calibration;
  return {
      {"id", s.id},
      {"dataset", s.dataset},
      {"split", s.split},
      {"sequence", s.sequence},
      {"frame", s.frame},
      {"weather", s.weather},
      {"left", s.files.left},
      {"right", s.files.right},
      {"disparity", s.files.disparity ? nlohmann::json(*s.files.disparity) : nlohmann::json()},
      {"width", s.width},
      {"height", s.height},
      {"calib",
       {{"fx", c.fx}, {"fy", c.fy}, {"cx", c.cx}, {"cy", c.cy}, {"baseline_m", c.baseline_m},
        {"doffs", c.doffs}}},
      {"root", row.root.generic_string()},
  };
}

}  // namespace rose::data
