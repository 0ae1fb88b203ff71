#include "rose/translate/scene_geometry.h"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "rose/data/disparity_interpolation.h"

namespace rose::translate {

cv::Mat1f densify_disparity(const cv::Mat1f& disparity) {
  cv::Mat1f dense = disparity.clone();
  for (int u = 0; u < dense.cols; ++u) {
    int top = 0;
    while (top < dense.rows && std::isnan(dense(top, u))) ++top;
    if (top == dense.rows) continue;  // no return in this column: left to the row pass
    for (int v = 0; v < top; ++v) dense(v, u) = 0.0f;
  }
  data::interpolate_background(dense);
  dense.forEach([](float& d, const int*) {
    if (!std::isfinite(d) || d < 0.0f) d = 0.0f;
  });
  return dense;
}

cv::Mat1f forward_warp_to_right(const cv::Mat1f& left_dense) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cv::Mat1f right(left_dense.size(), nan);
  for (int v = 0; v < left_dense.rows; ++v) {
    const float* in = left_dense[v];
    float* out = right[v];
    for (int u = 0; u < left_dense.cols; ++u) {
      const float d = in[u];
      const double target = u - static_cast<double>(d);
      // Splat to the two nearest integer columns; the larger disparity (nearer surface) wins.
      for (const int x :
           {static_cast<int>(std::floor(target)), static_cast<int>(std::ceil(target))}) {
        if (x < 0 || x >= left_dense.cols) continue;
        if (std::isnan(out[x]) || d > out[x]) out[x] = d;
      }
    }
  }
  data::interpolate_background(right);
  right.forEach([](float& d, const int*) {
    if (!std::isfinite(d)) d = 0.0f;
  });
  return right;
}

double depth_of(double disparity, const data::Calibration& calibration) {
  const double shifted = disparity + calibration.doffs;
  return shifted > 1e-6 ? calibration.focal_baseline() / shifted
                        : std::numeric_limits<double>::infinity();
}

namespace {

// Translators work on 8-bit RGB; 16-bit and grey inputs are converted.
cv::Mat to_rgb8(const cv::Mat& image) {
  cv::Mat eight = image;
  if (image.depth() == CV_16U) image.convertTo(eight, CV_8U, 1.0 / 257.0);
  if (eight.channels() == 1) cv::cvtColor(eight, eight, cv::COLOR_GRAY2RGB);
  return eight;
}

}  // namespace

double road_plane_weight(double disparity, int v, const CameraView& view,
                         const data::Calibration& calibration, double camera_height_m) {
  const double z = depth_of(disparity, calibration);
  if (!std::isfinite(z)) return 0.0;
  const double height_above_road = camera_height_m - (v - view.cy) * z / view.fy;
  return std::exp(-(height_above_road * height_above_road) / (2 * 0.25 * 0.25));
}

StereoScene make_stereo_scene(const data::StereoFrame& frame) {
  StereoScene scene;
  scene.left = to_rgb8(frame.left);
  scene.right = to_rgb8(frame.right);
  scene.calibration = frame.calibration;
  if (frame.disparity.empty()) return scene;
  scene.left_ground_truth = frame.disparity;
  scene.left_disparity = densify_disparity(frame.disparity);
  scene.right_disparity = frame.disparity_right.empty()
                              ? forward_warp_to_right(scene.left_disparity)
                              : densify_disparity(frame.disparity_right);
  return scene;
}

}  // namespace rose::translate
