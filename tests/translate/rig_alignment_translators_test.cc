// The drifted-rig corruptions move the right view by exactly what their units say, grow with
// severity, and leave the left view as it was (the labels are the sample's: no translator has
// them to change).

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "preset_weather.h"
#include "rose/data/street_scene.h"
#include "rose/translate/photometry.h"
#include "rose/translate/scene_geometry.h"
#include "rose/translate/translator.h"

namespace rose::translate {
namespace {

StereoScene street_pair() {
  data::StreetSceneOptions options;
  options.width = 320;
  options.height = 96;
  return make_stereo_scene(data::to_stereo_frame(data::render_street_scene(options, 0)));
}

// A dark pair whose right view holds one bright 3x3 spot centred on `spot`.
StereoScene spot_pair(cv::Point spot) {
  StereoScene scene;
  scene.left = cv::Mat(200, 400, CV_8UC3, cv::Scalar::all(0));
  scene.right = scene.left.clone();
  scene.right(cv::Rect(spot.x - 1, spot.y - 1, 3, 3)).setTo(cv::Scalar::all(255));
  scene.calibration.fx = scene.calibration.fy = 300.0;
  scene.calibration.cx = 180.0;
  scene.calibration.cy = 90.0;
  scene.calibration.doffs = 20.0;  // the right principal point is at (200, 90)
  scene.calibration.baseline_m = 0.5;
  return scene;
}

// The centre of a view's linear light.
cv::Point2d light_centroid(const cv::Mat& view) {
  cv::Mat1f grey;
  cv::extractChannel(srgb_to_linear(view), grey, 1);
  const cv::Moments m = cv::moments(grey);
  return {m.m10 / m.m00, m.m01 / m.m00};
}

void expect_left_view_kept(const std::string& weather) {
  const StereoScene scene = street_pair();
  const TranslatedPair pair =
      make_physics_translator(weather)->translate(scene, testing::preset_weather(weather), 3);
  EXPECT_EQ(cv::norm(pair.left, scene.left, cv::NORM_INF), 0.0) << weather;
  EXPECT_GT(cv::norm(pair.right, scene.right, cv::NORM_L1), 0.0) << weather;
  EXPECT_FALSE(make_physics_translator(weather)->keeps_stereo_geometry()) << weather;
  // No draw: every seed gives the same bytes.
  const TranslatedPair again =
      make_physics_translator(weather)->translate(scene, testing::preset_weather(weather), 99);
  EXPECT_EQ(cv::norm(pair.right, again.right, cv::NORM_INF), 0.0) << weather;
}

TEST(RigAlignmentTranslators, AVerticalShiftOfTwoPixelsMovesTheRightViewTwoRowsDown) {
  const StereoScene scene = street_pair();
  const WeatherSpec spec = testing::preset_weather("rig-vshift", 0, {{"vertical_shift_px", 2.0}});
  const TranslatedPair pair = make_physics_translator("rig-vshift")->translate(scene, spec, 0);
  // Row v of the clear right view is row v + 2 of the shifted one, to the byte (after the same
  // trip through linear light).
  const cv::Mat clear = linear_to_srgb(srgb_to_linear(scene.right));
  const cv::Rect source(0, 0, clear.cols, clear.rows - 2);
  EXPECT_EQ(cv::norm(pair.right(source + cv::Point(0, 2)), clear(source), cv::NORM_INF), 0.0);
  // The rows shifted in are the top row repeated, not black.
  EXPECT_EQ(cv::norm(pair.right.row(0), clear.row(0), cv::NORM_INF), 0.0);
  // Negative: up.
  const TranslatedPair up =
      make_physics_translator("rig-vshift")
          ->translate(scene,
                      testing::preset_weather("rig-vshift", 0, {{"vertical_shift_px", -3.0}}), 0);
  const cv::Rect below(0, 3, clear.cols, clear.rows - 3);
  EXPECT_EQ(cv::norm(up.right(below - cv::Point(0, 3)), clear(below), cv::NORM_INF), 0.0);
}

TEST(RigAlignmentTranslators, ASubpixelShiftMovesASpotByItsFraction) {
  const StereoScene scene = spot_pair({100, 100});
  const WeatherSpec spec = testing::preset_weather("rig-vshift", 1);  // 0.5 px
  const cv::Point2d moved =
      light_centroid(make_physics_translator("rig-vshift")->translate(scene, spec, 0).right);
  EXPECT_NEAR(moved.x, 100.0, 1e-3);
  EXPECT_NEAR(moved.y, 100.5, 0.03);
}

TEST(RigAlignmentTranslators, ARotationTurnsAPointAboutTheRightPrincipalPoint) {
  // A spot 150 px right of the right camera's principal point (200, 90): a roll of theta moves it
  // by 2 r sin(theta / 2) along the circle, counter-clockwise as displayed (up, for this spot).
  const double radius = 150.0;
  const StereoScene scene = spot_pair({200 + 150, 90});
  for (const int severity : {3, 5}) {
    const WeatherSpec spec = testing::preset_weather("rig-rotation", severity);
    const double theta = spec.get("rotation_deg") * CV_PI / 180.0;
    const cv::Point2d moved =
        light_centroid(make_physics_translator("rig-rotation")->translate(scene, spec, 0).right);
    EXPECT_NEAR(moved.x, 200.0 + radius * std::cos(theta), 0.05) << severity;
    EXPECT_NEAR(moved.y, 90.0 - radius * std::sin(theta), 0.05) << severity;
    EXPECT_NEAR(std::hypot(moved.x - 350.0, moved.y - 90.0), 2 * radius * std::sin(theta / 2), 0.05)
        << severity;
  }
  // The principal point itself stays put.
  const StereoScene centre = spot_pair({200, 90});
  const cv::Point2d still =
      light_centroid(make_physics_translator("rig-rotation")
                         ->translate(centre, testing::preset_weather("rig-rotation", 5), 0)
                         .right);
  EXPECT_NEAR(still.x, 200.0, 0.02);
  EXPECT_NEAR(still.y, 90.0, 0.02);
}

TEST(RigAlignmentTranslators, SeveritiesGrowAndTheLeftViewStays) {
  for (const auto& [weather, key] :
       {std::pair<std::string, std::string>{"rig-vshift", "vertical_shift_px"},
        {"rig-rotation", "rotation_deg"}}) {
    double previous = 0.0;
    for (int severity = 1; severity <= 5; ++severity) {
      const double value = testing::preset_weather(weather, severity).get(key);
      EXPECT_GT(value, previous) << weather << " " << severity;
      previous = value;
    }
    expect_left_view_kept(weather);
  }
}

}  // namespace
}  // namespace rose::translate
