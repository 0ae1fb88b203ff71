#include "rose/catalog/sample_json.h"

namespace rose::catalog {

nlohmann::json to_json(const CatalogSample& row) {
  const data::StereoSample& s = row.sample;
  const data::Calibration& c = s.calibration;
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
       {{"fx", c.fx},
        {"fy", c.fy},
        {"cx", c.cx},
        {"cy", c.cy},
        {"baseline_m", c.baseline_m},
        {"doffs", c.doffs}}},
      {"root", row.root.generic_string()},
  };
}

}  // namespace rose::catalog
