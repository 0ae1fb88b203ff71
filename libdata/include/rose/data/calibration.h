#pragma once

// Rectified stereo calibration and the depth <-> disparity relation.

#include <opencv2/core.hpp>

namespace rose::data {

struct Calibration {
  double fx = 0.0;  // focal length in pixels, horizontal
  double fy = 0.0;  // focal length in pixels, vertical
  double cx = 0.0;  // principal point of the left camera, pixels
  double cy = 0.0;
  double baseline_m = 0.0;  // distance between the camera centres, metres
  double doffs = 0.0;       // cx_right - cx_left in pixels (Middlebury); 0 for most datasets

  bool is_valid() const { return fx > 0.0 && fy > 0.0 && baseline_m > 0.0; }
  // f * B in pixel-metres: depth (m) = focal_baseline() / (d + doffs).
  double focal_baseline() const { return fx * baseline_m; }

  bool operator==(const Calibration& other) const;
};

// depth = fx * B / (d + doffs); NaN where d is NaN or d + doffs <= 0.
cv::Mat1f depth_from_disparity(const cv::Mat1f& disparity, const Calibration& calibration);
// d = fx * B / depth - doffs; NaN where depth is NaN or <= 0.
cv::Mat1f disparity_from_depth(const cv::Mat1f& depth_m, const Calibration& calibration);

}  // namespace rose::data
