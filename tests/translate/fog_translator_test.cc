#include <gtest/gtest.h>

#include <cmath>

#include "preset_weather.h"
#include "rose/translate/photometry.h"
#include "rose/translate/scene_geometry.h"
#include "rose/translate/translator.h"

namespace rose::translate {
namespace {

// A road-like scene: bright sky on top (no depth), below it bands whose depth falls towards the
// bottom of the image; the same dark grey everywhere below the sky.
StereoScene banded_scene() {
  StereoScene scene;
  scene.calibration.fx = scene.calibration.fy = 500.0;
  scene.calibration.cx = 63.5;
  scene.calibration.cy = 47.5;
  scene.calibration.baseline_m = 0.5;
  scene.left = cv::Mat(96, 128, CV_8UC3, cv::Scalar(60, 60, 60));
  scene.left.rowRange(0, 16).setTo(cv::Scalar(230, 235, 240));
  scene.left_disparity = cv::Mat1f(96, 128, 0.0f);
  for (int v = 16; v < 96; ++v) scene.left_disparity.row(v).setTo(1.0 + (v - 16) / 4.0);
  scene.right = scene.left.clone();
  scene.right_disparity = scene.left_disparity.clone();
  return scene;
}

// Uniform fog (no heterogeneity) with a small guided filter, for a banded 128x96 scene.
WeatherSpec fog(double visibility) {
  return testing::preset_weather(
      "fog", 0, {{"visibility_m", visibility}, {"heterogeneity", 0.0}, {"guided_radius", 4}});
}

TEST(FogTranslator, AttenuationGrowsWithDepth) {
  const StereoScene scene = banded_scene();
  const TranslatedPair pair = make_physics_translator("fog")->translate(scene, fog(150), 1);
  const cv::Mat fogged = linear_to_srgb(pair.scene_left);
  // Farther bands (higher up) are brighter: closer to the airlight.
  double previous = 1e9;
  for (int v = 24; v < 96; v += 8) {
    const double brightness = cv::mean(fogged.row(v))[0];
    EXPECT_LT(brightness, previous) << "row " << v;
    previous = brightness;
  }
  // The sky (infinitely far) is all airlight; the nearest band keeps most of the scene.
  EXPECT_GT(cv::mean(fogged.row(2))[0], 200.0);
  EXPECT_LT(cv::mean(fogged.row(90))[0], cv::mean(fogged.row(2))[0] - 60.0);
}

TEST(FogTranslator, FollowsKoschmiederExactly) {
  const StereoScene scene = banded_scene();
  const double visibility = 300;
  const TranslatedPair pair = make_physics_translator("fog")->translate(scene, fog(visibility), 1);
  const cv::Vec3f light = estimate_atmospheric_light(scene.left);
  const cv::Mat1f distance =
      ray_distance(scene.left_disparity, CameraView::left(scene.calibration), scene.calibration);
  const cv::Vec3f clear = srgb_to_linear(scene.left)(70, 64);
  // In the middle of a band the guided filter leaves the transmission as it is.
  const double t = std::exp(-2.996 / visibility * distance(70, 64));
  const cv::Vec3f expected = clear * static_cast<float>(t) + light * static_cast<float>(1 - t);
  EXPECT_NEAR(pair.scene_left.at<cv::Vec3f>(70, 64)[0], expected[0], 0.01 * expected[0]);
}

TEST(FogTranslator, ThickerFogIsBrighterEverywhere) {
  const StereoScene scene = banded_scene();
  const auto translator = make_physics_translator("fog");
  const TranslatedPair thin = translator->translate(scene, fog(1000), 1);
  const TranslatedPair thick = translator->translate(scene, fog(75), 1);
  const double thick_mean = cv::mean(linear_to_srgb(thick.scene_left))[0];
  EXPECT_GT(thick_mean, cv::mean(linear_to_srgb(thin.scene_left))[0] + 20.0);
  // The camera exposes the brighter fog shorter: fewer photons, so more noise per level of
  // contrast, and the written pair is no brighter than the target asks.
  EXPECT_LT(cv::mean(thick.left)[0], thick_mean);
}

}  // namespace
}  // namespace rose::translate
