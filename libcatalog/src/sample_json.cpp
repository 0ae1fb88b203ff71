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

namespace {

nlohmann::json score_json(const std::optional<double>& score) {
  return score ? nlohmann::json(*score) : nlohmann::json();
}

}  // namespace

nlohmann::json to_json(const ListedRendition& listed) {
  const RenditionRecord& r = listed.rendition;
  const data::StereoSample& sample = listed.sample.sample;
  return {{"id", r.id},
          {"sample_id", r.sample_id},
          {"dataset", sample.dataset},
          {"split", sample.split},
          {"frame", sample.frame},
          {"weather", r.weather},
          {"severity", r.severity},
          {"split_label", r.split_label},
          {"status", rendition_status_name(r.status)},
          {"translator", r.translator},
          {"translator_version", r.translator_version},
          {"depth_source", r.depth_source},
          {"consistency", score_json(r.consistency)},
          {"pair_consistency", score_json(r.pair_consistency)},
          {"view_consistency", score_json(r.view_consistency)},
          {"output_root", r.output_root},
          {"left", r.left_path},
          {"right", r.right_path},
          {"problem", r.problem}};
}

}  // namespace rose::catalog
