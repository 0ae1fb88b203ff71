#pragma once

// A wet road mirrors the scene. The reflection seen on the road is the scene as seen from the
// camera mirrored about the road plane; with the road parallel to the optical axis and no roll, a
// mirrored point keeps its column and its depth, so each column's pixels are splatted to the rows
// where their mirror images project (v' = cy + fy (2h - Y) / Z), nearest first. A reflection thus
// has the disparity of the mirrored point, in both views alike. It is blended over the road by
// Schlick's Fresnel term for water (F0 = 0.02, at the ray's angle to the road), times the wet
// fraction; ripples move each road point's mirror by smooth noise defined on the road (in metres),
// so they are the same in both views.

#include <cstdint>
#include <opencv2/core.hpp>

#include "rose/data/calibration.h"
#include "rose/translate/scene_geometry.h"

namespace rose::translate {

struct WetRoad {
  double reflectance = 0.5;  // the wet fraction of the road: 0 dry, 1 a sheet of water
  double ripple_m = 0.05;    // vertical displacement of the mirrored point by ripples
  double ripple_scale_m = 0.8;
  double camera_height_m = 1.65;
};

// Adds the reflections to one view's light (linear RGB), in place. `amount`, when given, receives
// each pixel's reflection weight (CV_32FC1, 0 where the road is dry or there is no road);
// `reflected_disparity` the disparity of the mirrored point each reflection shows (0 for the
// sky's; NaN where there is no reflection).
void reflect_wet_road(cv::Mat3f& light, const cv::Mat1f& disparity, const CameraView& view,
                      const data::Calibration& rig, const WetRoad& road, std::uint64_t seed,
                      cv::Mat1f* amount = nullptr, cv::Mat1f* reflected_disparity = nullptr);

}  // namespace rose::translate
