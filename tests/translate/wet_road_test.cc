#include "rose/translate/wet_road.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rose::translate {
namespace {

constexpr double kHeight = 1.65;
constexpr double kWallDepth = 10.0;

// A striped wall 10 m ahead standing on a grey road, seen by a rectified pair.
struct WallScene {
  data::Calibration rig;
  cv::Mat3f light[2];
  cv::Mat1f disparity[2];
  double wall_disparity = 0.0;
  int base_row = 0;  // where the wall meets the road

  WallScene() {
    rig.fx = rig.fy = 300.0;
    rig.cx = 159.5;
    rig.cy = 59.5;
    rig.baseline_m = 0.5;
    wall_disparity = rig.fx * rig.baseline_m / kWallDepth;  // 15 px
    base_row = static_cast<int>(std::lround(rig.cy + rig.fy * kHeight / kWallDepth));
    for (int view = 0; view < 2; ++view) {
      const CameraView camera = view == 0 ? CameraView::left(rig) : CameraView::right(rig);
      light[view] = cv::Mat3f(240, 320);
      disparity[view] = cv::Mat1f(240, 320);
      for (int v = 0; v < 240; ++v)
        for (int u = 0; u < 320; ++u) {
          const double ray_depth = v > rig.cy ? rig.fy * kHeight / (v - rig.cy) : 1e9;
          if (ray_depth < kWallDepth) {  // the road
            disparity[view](v, u) = static_cast<float>(rig.fx * rig.baseline_m / ray_depth);
            light[view](v, u) = cv::Vec3f::all(0.1f);
          } else {  // the wall: 15-px stripes fixed to the wall, brighter with height
            disparity[view](v, u) = static_cast<float>(wall_disparity);
            const double x = (u - camera.cx) * kWallDepth / camera.fx + camera.camera_x;
            const double y = (v - camera.cy) * kWallDepth / camera.fy;
            const float stripe = std::fmod(x + 100.0, 0.5) < 0.25 ? 0.8f : 0.3f;
            light[view](v, u) = cv::Vec3f(stripe, static_cast<float>(0.5 - 0.1 * y), 0.2f);
          }
        }
    }
  }
};

TEST(WetRoad, TheRoadMirrorsTheWallWithTheWallsDisparityInBothViews) {
  WallScene scene;
  WetRoad road;
  road.reflectance = 1.0;
  road.ripple_m = 0.0;
  cv::Mat3f wet[2];
  cv::Mat1f reflected_disparity[2];
  for (int view = 0; view < 2; ++view) {
    wet[view] = scene.light[view].clone();
    const CameraView camera =
        view == 0 ? CameraView::left(scene.rig) : CameraView::right(scene.rig);
    reflect_wet_road(wet[view], scene.disparity[view], camera, scene.rig, road, 7, nullptr,
                     &reflected_disparity[view]);
  }
  // Forty rows below the base, the road shows the wall forty rows above it: every channel mixes the
  // road with that wall pixel by the same Fresnel weight.
  const int row = scene.base_row + 40, mirrored_row = scene.base_row - 40;
  double changed = 0.0;
  int checked = 0;
  for (int u = 40; u < 300; ++u) {
    const cv::Vec3f dry = scene.light[0](row, u), wall = scene.light[0](mirrored_row, u);
    changed += std::abs(wet[0](row, u)[0] - dry[0]);
    if (std::abs(wall[0] - dry[0]) < 0.1f) continue;
    const double weight = (wet[0](row, u)[0] - dry[0]) / (wall[0] - dry[0]);
    EXPECT_NEAR(wet[0](row, u)[1], dry[1] + weight * (wall[1] - dry[1]), 0.01) << u;
    ++checked;
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(changed / 260.0, 0.05);
  // The reflection matches between the views at the wall's disparity, not at the road's.
  double at_wall = 0.0, at_road = 0.0;
  const int road_shift = static_cast<int>(std::lround(scene.disparity[0](row, 0)));
  const int wall_shift = static_cast<int>(std::lround(scene.wall_disparity));
  for (int u = 60; u < 300; ++u) {
    at_wall += std::abs(wet[0](row, u)[0] - wet[1](row, u - wall_shift)[0]);
    at_road += std::abs(wet[0](row, u)[0] - wet[1](row, u - road_shift)[0]);
  }
  EXPECT_LT(at_wall, 0.5 * at_road);
  // And each view says so: what its road shows there has the wall's disparity; the wall itself
  // shows no reflection.
  for (int view = 0; view < 2; ++view) {
    for (int u = 60; u < 300; ++u)
      EXPECT_NEAR(reflected_disparity[view](row, u), scene.wall_disparity, 0.01) << u;
    EXPECT_TRUE(std::isnan(reflected_disparity[view](mirrored_row, 160)));
  }
}

TEST(WetRoad, ADryRoadIsLeftAlone) {
  WallScene scene;
  cv::Mat3f light = scene.light[0].clone();
  WetRoad road;
  road.reflectance = 0.0;
  reflect_wet_road(light, scene.disparity[0], CameraView::left(scene.rig), scene.rig, road, 7);
  EXPECT_EQ(cv::norm(light, scene.light[0], cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace rose::translate
