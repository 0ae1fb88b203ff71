// The mismatched-camera corruptions change the right view's light by what their units say (EV,
// stops of red/blue, px of circle of confusion), grow with severity, leave the left view and the
// labels alone, and keep the scene where the labels put it (the consistency score stays 1).

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "preset_weather.h"
#include "rose/data/street_scene.h"
#include "rose/translate/photometry.h"
#include "rose/translate/scene_geometry.h"
#include "rose/translate/stereo_consistency.h"
#include "rose/translate/translator.h"

namespace rose::translate {
namespace {

data::StreetSceneFrame street_frame() {
  data::StreetSceneOptions options;
  options.width = 320;
  options.height = 96;
  return data::render_street_scene(options, 0);
}

TranslatedPair corrupt(const StereoScene& scene, const std::string& weather, int severity,
                       const std::map<std::string, double>& overrides = {}) {
  return make_physics_translator(weather)->translate(
      scene, testing::preset_weather(weather, severity, overrides), 7);
}

// Mean over the pixels of one channel whose clear linear light is in [low, high] of adverse /
// clear linear light.
double mean_gain(const cv::Mat& clear, const cv::Mat& adverse, int channel, double low,
                 double high) {
  cv::Mat1f before, after;
  cv::extractChannel(srgb_to_linear(clear), before, channel);
  cv::extractChannel(srgb_to_linear(adverse), after, channel);
  double sum = 0.0;
  int count = 0;
  for (int y = 0; y < before.rows; ++y)
    for (int x = 0; x < before.cols; ++x)
      if (before(y, x) >= low && before(y, x) <= high) {
        sum += after(y, x) / before(y, x);
        ++count;
      }
  EXPECT_GT(count, 1000);
  return sum / count;
}

// A single white pixel in a black right view, defocused: the radius of its disc, from the second
// moment of its linear light (a uniform disc of radius R has mean r^2 = R^2 / 2).
double spread_radius(double diameter_px) {
  StereoScene scene;
  scene.left = cv::Mat(81, 81, CV_8UC3, cv::Scalar::all(0));
  scene.right = scene.left.clone();
  scene.right.at<cv::Vec3b>(40, 40) = {255, 255, 255};
  const TranslatedPair pair = corrupt(scene, "rig-defocus", 3, {{"coc_diameter_px", diameter_px}});
  cv::Mat1f light;
  cv::extractChannel(srgb_to_linear(pair.right), light, 0);
  double energy = 0.0, moment = 0.0;
  for (int y = 0; y < light.rows; ++y)
    for (int x = 0; x < light.cols; ++x) {
      energy += light(y, x);
      moment += light(y, x) * ((x - 40.0) * (x - 40.0) + (y - 40.0) * (y - 40.0));
    }
  // Light is spread, not lost (but for 8-bit rounding of its dim disc).
  EXPECT_NEAR(energy, 1.0, 0.06) << diameter_px;
  return std::sqrt(2.0 * moment / energy);
}

TEST(RigCameraTranslators, OneEvMoreDoublesTheRightViewsLinearLight) {
  const data::StreetSceneFrame frame = street_frame();
  const StereoScene scene = make_stereo_scene(data::to_stereo_frame(frame));
  const TranslatedPair pair = corrupt(scene, "rig-exposure", 3);  // the preset's 1 EV
  ASSERT_EQ(testing::preset_weather("rig-exposure", 3).get("exposure_ev"), 1.0);
  // Below half of white, where nothing clips: twice the light, to 8-bit rounding.
  for (int channel = 0; channel < 3; ++channel)
    EXPECT_NEAR(mean_gain(scene.right, pair.right, channel, 0.05, 0.45), 2.0, 0.01) << channel;
  EXPECT_NEAR(mean_gain(scene.left, pair.left, 1, 0.05, 0.45), 1.0, 1e-9);
  // -1 EV halves it.
  const TranslatedPair darker = corrupt(scene, "rig-exposure", 3, {{"exposure_ev", -1.0}});
  EXPECT_NEAR(mean_gain(scene.right, darker.right, 1, 0.05, 0.9), 0.5, 0.01);
}

TEST(RigCameraTranslators, AWhiteBalanceMismatchShiftsRedAgainstBlueByItsStops) {
  const StereoScene scene = make_stereo_scene(data::to_stereo_frame(street_frame()));
  const WeatherSpec spec = testing::preset_weather("rig-white-balance", 5);
  const double stops = spec.get("white_balance_stops");
  const TranslatedPair pair = corrupt(scene, "rig-white-balance", 5);
  const double red = mean_gain(scene.right, pair.right, 0, 0.05, 0.6);
  const double green = mean_gain(scene.right, pair.right, 1, 0.05, 0.6);
  const double blue = mean_gain(scene.right, pair.right, 2, 0.05, 0.6);
  EXPECT_NEAR(red, std::exp2(stops / 2), 0.015);
  EXPECT_NEAR(green, 1.0, 0.01);
  EXPECT_NEAR(blue, std::exp2(-stops / 2), 0.015);
  EXPECT_NEAR(std::log2(red / blue), stops, 0.03);
}

TEST(RigCameraTranslators, DefocusSpreadsAPointOverItsCircleOfConfusion) {
  // A disc of diameter d has radius d / 2; the pixel grid adds a little at small diameters.
  for (const double diameter : {4.0, 6.0, 9.0, 16.0})
    EXPECT_NEAR(spread_radius(diameter), diameter / 2, 0.08 * diameter) << diameter;
  EXPECT_NEAR(spread_radius(1.0), 0.0, 1e-6);  // 1 px or less: in focus
  // The preset's blur grows with severity.
  double previous = 0.0;
  for (int severity = 1; severity <= 5; ++severity) {
    const double diameter = testing::preset_weather("rig-defocus", severity).get("coc_diameter_px");
    const double radius = spread_radius(diameter);
    EXPECT_GT(radius, previous) << severity;
    previous = radius;
  }
}

TEST(RigCameraTranslators, SeveritiesGrowAndTheSceneStaysOnItsLabels) {
  const data::StreetSceneFrame frame = street_frame();
  const StereoScene scene = make_stereo_scene(data::to_stereo_frame(frame));
  for (const auto& [weather, key] :
       {std::pair<std::string, std::string>{"rig-exposure", "exposure_ev"},
        {"rig-white-balance", "white_balance_stops"},
        {"rig-defocus", "coc_diameter_px"}}) {
    double previous_value = 0.0, previous_change = 0.0;
    for (int severity = 1; severity <= 5; ++severity) {
      const double value = testing::preset_weather(weather, severity).get(key);
      EXPECT_GT(value, previous_value) << weather << " " << severity;
      previous_value = value;
      const TranslatedPair pair = corrupt(scene, weather, severity);
      // The right view departs further from the clear one with each severity...
      const double change = cv::norm(pair.right, scene.right, cv::NORM_L1);
      EXPECT_GT(change, previous_change) << weather << " " << severity;
      previous_change = change;
      // ... while the left view stays, and the scene-attached part is the clear
      // pair: the score says the scene is where the labels put it, the pair score shows the
      // mismatch.
      EXPECT_EQ(cv::norm(pair.left, scene.left, cv::NORM_INF), 0.0) << weather;
      const ConsistencyScore score = score_consistency(scene, frame.disparity, pair);
      EXPECT_NEAR(score.score, 1.0, 1e-6) << weather << " " << severity;
      if (weather == "rig-defocus" && severity == 5) {
        EXPECT_GT(score.pair_score, 1.2);
      }
    }
    EXPECT_TRUE(make_physics_translator(weather)->keeps_stereo_geometry());
  }
}

}  // namespace
}  // namespace rose::translate
