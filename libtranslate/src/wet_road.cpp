#include "rose/translate/wet_road.h"

#include <cmath>
#include <limits>
#include <vector>

#include "rose/core/procedural_noise.h"

namespace rose::translate {

namespace {

// Height above which a point counts as part of the road itself, which is not mirrored in itself.
constexpr double kRoadThickness = 0.15;

// The scene mirrored about the road plane, in this view's pixels (see wet_road.h).
// `shown_depth` receives the depth of the point each mirror pixel shows (+inf: the sky).
cv::Mat3f mirrored_scene(const cv::Mat3f& light, const cv::Mat1f& disparity, const CameraView& view,
                         const data::Calibration& rig, double height, cv::Mat1f* shown_depth) {
  const float inf = std::numeric_limits<float>::infinity();
  cv::Mat3f mirror(light.size(), cv::Vec3f(0, 0, 0));
  cv::Mat1f nearest(light.size(), inf);
  cv::Mat1b filled(light.size(), 0);
  for (int w = 0; w < light.rows; ++w)
    for (int u = 0; u < light.cols; ++u) {
      const double z = depth_of(disparity(w, u), rig);
      double row;
      if (std::isfinite(z)) {
        const double y = (w - view.cy) * z / view.fy;
        if (y > height - kRoadThickness) continue;
        row = view.cy + view.fy * (2.0 * height - y) / z;
      } else {
        row = 2.0 * view.cy - w;  // the sky mirrors about the horizon
      }
      const int r = static_cast<int>(std::lround(row));
      if (r < 0 || r >= light.rows) continue;
      const float depth = std::isfinite(z) ? static_cast<float>(z) : inf;
      if (filled(r, u) && depth >= nearest(r, u)) continue;
      mirror(r, u) = light(w, u);
      nearest(r, u) = depth;
      filled(r, u) = 255;
    }
  // A mirror image stretched over more rows than its source leaves gaps: each takes the filled
  // pixel above it in its column (or below, at the top). Row by row, with each column's last and
  // first filled row at hand, rather than a walk down each column of a colour image.
  std::vector<int> last(static_cast<std::size_t>(light.cols), -1);
  std::vector<int> first(static_cast<std::size_t>(light.cols), light.rows);
  for (int r = 0; r < light.rows; ++r)
    for (int u = 0; u < light.cols; ++u) {
      int& last_filled = last[static_cast<std::size_t>(u)];
      if (filled(r, u)) {
        if (last_filled < 0) first[static_cast<std::size_t>(u)] = r;
        last_filled = r;
      } else if (last_filled >= 0) {
        mirror(r, u) = mirror(last_filled, u);
        nearest(r, u) = nearest(last_filled, u);
      }
    }
  for (int r = 0; r < light.rows; ++r)
    for (int u = 0; u < light.cols; ++u) {
      const int first_filled = first[static_cast<std::size_t>(u)];
      if (r >= first_filled || first_filled >= light.rows) continue;
      mirror(r, u) = mirror(first_filled, u);
      nearest(r, u) = nearest(first_filled, u);
    }
  *shown_depth = nearest;
  return mirror;
}

}  // namespace

void reflect_wet_road(cv::Mat3f& light, const cv::Mat1f& disparity, const CameraView& view,
                      const data::Calibration& rig, const WetRoad& road, std::uint64_t seed,
                      cv::Mat1f* amount_map, cv::Mat1f* reflected_disparity) {
  if (amount_map) *amount_map = cv::Mat1f(light.size(), 0.0f);
  if (reflected_disparity)
    *reflected_disparity = cv::Mat1f(light.size(), std::numeric_limits<float>::quiet_NaN());
  if (road.reflectance <= 0.0) return;
  const double height = road.camera_height_m;
  cv::Mat1f mirrored_depth;
  const cv::Mat3f mirror = mirrored_scene(light, disparity, view, rig, height, &mirrored_depth);
  for (int v = 0; v < light.rows; ++v)
    for (int u = 0; u < light.cols; ++u) {
      const double on_road = road_plane_weight(disparity(v, u), v, view, rig, height);
      if (on_road < 0.01) continue;
      const double z = depth_of(disparity(v, u), rig);
      const double x = (u - view.cx) * z / view.fx + view.camera_x;
      // Ripples tilt the water: the mirrored point moves up or down by a few centimetres.
      const double ripple =
          road.ripple_m *
          (2.0 * core::value_noise(x / road.ripple_scale_m, 0.0, z / road.ripple_scale_m, seed) -
           1.0);
      const double row = std::clamp(v + view.fy * ripple / z, 0.0, light.rows - 1.0);
      const int r0 = static_cast<int>(row), r1 = std::min(r0 + 1, light.rows - 1);
      const auto t = static_cast<float>(row - r0);
      const cv::Vec3f reflected = mirror(r0, u) * (1.0f - t) + mirror(r1, u) * t;
      // Schlick's Fresnel term for water at the angle between the ray and the road's normal.
      const double dy = (v - view.cy) * z / view.fy, dx = x - view.camera_x;
      const double cosine = std::abs(dy) / std::sqrt(dx * dx + dy * dy + z * z);
      const double fresnel = 0.02 + 0.98 * std::pow(1.0 - cosine, 5.0);
      const auto amount =
          static_cast<float>(std::clamp(on_road * road.reflectance * fresnel, 0.0, 1.0));
      light(v, u) = light(v, u) * (1.0f - amount) + reflected * amount;
      if (amount_map) (*amount_map)(v, u) = amount;
      if (reflected_disparity) {
        // The mirrored point keeps its depth: the reflection has its disparity (0 for the sky's).
        const double z_mirrored = mirrored_depth(t < 0.5f ? r0 : r1, u);
        (*reflected_disparity)(v, u) =
            std::isfinite(z_mirrored)
                ? static_cast<float>(rig.focal_baseline() / z_mirrored - rig.doffs)
                : 0.0f;
      }
    }
}

}  // namespace rose::translate
