#include "rose/data/calibration.h"

#include <cmath>
#include <limits>

namespace rose::data {

bool Calibration::operator==(const Calibration& other) const {
  return fx == other.fx && fy == other.fy && cx == other.cx && cy == other.cy &&
         baseline_m == other.baseline_m && doffs == other.doffs;
}

namespace {

// Both directions are the same reciprocal relation: out = fB / (in + offset_in) - offset_out.
cv::Mat1f reciprocal(const cv::Mat1f& in, double focal_baseline, double offset_in,
                     double offset_out) {
  cv::Mat1f out(in.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int y = 0; y < in.rows; ++y) {
    const float* src = in[y];
    float* dst = out[y];
    for (int x = 0; x < in.cols; ++x) {
      const double shifted = static_cast<double>(src[x]) + offset_in;
      dst[x] = std::isfinite(shifted) && shifted > 0.0
                   ? static_cast<float>(focal_baseline / shifted - offset_out)
                   : nan;
    }
  }
  return out;
}

}  // namespace

cv::Mat1f depth_from_disparity(const cv::Mat1f& disparity, const Calibration& calibration) {
  return reciprocal(disparity, calibration.focal_baseline(), calibration.doffs, 0.0);
}

cv::Mat1f disparity_from_depth(const cv::Mat1f& depth_m, const Calibration& calibration) {
  return reciprocal(depth_m, calibration.focal_baseline(), 0.0, calibration.doffs);
}

}  // namespace rose::data
