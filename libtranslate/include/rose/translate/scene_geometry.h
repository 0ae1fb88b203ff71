#pragma once

// Dense geometry for weather synthesis from whatever ground truth a dataset has.

#include <opencv2/core.hpp>

#include "rose/data/calibration.h"
#include "rose/data/stereo_sample.h"
#include "rose/translate/translator.h"

namespace rose::translate {

// Densifies a ground-truth disparity map (NaN = unknown) for use as depth. Sparse lidar maps
// (KITTI, DrivingStereo, MS2) have no returns from the sky and from far or high structure:
//   1. in each column that has a return, pixels above the highest one count as infinitely far
//      (d = 0);
//   2. remaining holes are filled by the KITTI devkit's background interpolation (a hole takes
//      the farther of its row neighbours, so occlusion gaps get background depth);
//   3. anything still unknown (a column with no return at all) counts as far.
// Dense maps (SceneFlow, the street scene) only pass through step 1 (their sky).
cv::Mat1f densify_disparity(const cv::Mat1f& disparity);

// The right view's disparity from the left one by forward warping (u_r = u - d) with a z-buffer
// (the nearer surface wins), holes filled by background interpolation.
cv::Mat1f forward_warp_to_right(const cv::Mat1f& left_dense);

// A rectified camera of the rig. The right camera sits `baseline` to the right of the left one;
// both look down +Z, Y points down.
struct CameraView {
  double fx, fy, cx, cy;
  double camera_x;  // 0 for the left camera, the baseline for the right one
  double doffs;

  static CameraView left(const data::Calibration& c) {
    return {c.fx, c.fy, c.cx, c.cy, 0.0, c.doffs};
  }
  static CameraView right(const data::Calibration& c) {
    return {c.fx, c.fy, c.cx + c.doffs, c.cy, c.baseline_m, c.doffs};
  }
};

// Depth (m) of a disparity value; +inf for d + doffs <= 0 (the sky).
double depth_of(double disparity, const data::Calibration& calibration);

// How much the 3-D point seen at row v with this disparity lies on the road plane, camera_height_m
// below the camera: 1 on it, falling off with a 0.25 m Gaussian (what gets wet, or snow-covered).
double road_plane_weight(double disparity, int v, const CameraView& view,
                         const data::Calibration& calibration, double camera_height_m);

// Scene and GT of a loaded frame: dense left disparity, right disparity (the right GT densified
// where the dataset has it, else forward-warped). No depth when the frame has no GT.
StereoScene make_stereo_scene(const data::StereoFrame& frame);

}  // namespace rose::translate
