// Snow: flakes are discs with their true disparity, heavier snow hides more of the scene, and the
// result is reproducible from the seed.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "preset_weather.h"
#include "rose/translate/photometry.h"
#include "rose/translate/rain_streaks.h"
#include "rose/translate/translator.h"
#include "rose/translate/weather_spec.h"

namespace rose::translate {
namespace {

StereoScene textured_wall() {
  StereoScene scene;
  scene.calibration.fx = scene.calibration.fy = 400.0;
  scene.calibration.cx = 99.5;
  scene.calibration.cy = 74.5;
  scene.calibration.baseline_m = 0.5;
  scene.left = cv::Mat(150, 200, CV_8UC3);
  cv::randu(scene.left, cv::Scalar::all(30), cv::Scalar::all(220));
  scene.right = scene.left.clone();
  scene.left_disparity = cv::Mat1f(150, 200, 20.0f);  // a wall 10 m away
  scene.right_disparity = scene.left_disparity.clone();
  return scene;
}

WeatherSpec snow(int severity) { return testing::preset_weather("snow", severity); }

TEST(SnowTranslator, FlakesAreDiscsWithTheirTrueDisparity) {
  data::Calibration rig;
  rig.fx = rig.fy = 400.0;
  rig.cx = 99.5;
  rig.cy = 74.5;
  rig.baseline_m = 0.5;
  const cv::Mat1f sky(150, 200, 0.0f);
  const RainDrop flake{0.25, 0.0, 2.0, 0.0, 0.004, 0.02};  // a 2 cm clump at 2 m: 4 px wide
  const cv::Mat1f left = render_rain_streaks({flake}, sky, CameraView::left(rig), rig, 0.8, true);
  const cv::Mat1f right = render_rain_streaks({flake}, sky, CameraView::right(rig), rig, 0.8, true);
  cv::Point left_peak, right_peak;
  cv::minMaxLoc(left, nullptr, nullptr, nullptr, &left_peak);
  cv::minMaxLoc(right, nullptr, nullptr, nullptr, &right_peak);
  EXPECT_NEAR(left_peak.x - right_peak.x, 400.0 * 0.5 / 2.0, 1.0);  // fx B / Z
  EXPECT_EQ(left_peak.y, right_peak.y);
  // A disc: rows above and below its centre are covered too, unlike a 1-px rain streak.
  const cv::Rect box = cv::boundingRect(left > 0.0f);
  EXPECT_GE(box.height, 3);
}

TEST(SnowTranslator, HeavierSnowHidesMoreOfTheScene) {
  const StereoScene scene = textured_wall();
  const auto translator = make_physics_translator("snow");
  const auto contrast = [](const cv::Mat& image) {
    cv::Scalar mean, deviation;
    cv::meanStdDev(image, mean, deviation);
    return deviation[0];
  };
  const TranslatedPair light = translator->translate(scene, snow(1), 4);
  const TranslatedPair heavy = translator->translate(scene, snow(5), 4);
  EXPECT_LT(contrast(heavy.left), contrast(light.left));
  EXPECT_LT(contrast(light.left), contrast(scene.left));
  // Whiter, before exposure.
  EXPECT_GT(cv::mean(linear_to_srgb(heavy.scene_left))[0], cv::mean(scene.left)[0]);
  const TranslatedPair again = translator->translate(scene, snow(5), 4);
  EXPECT_EQ(cv::norm(again.right, heavy.right, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(translator->translate(scene, snow(5), 5).left, heavy.left, cv::NORM_INF), 0.0);
}

TEST(SnowTranslator, EverySeverityResolves) {
  for (int severity = 1; severity <= 5; ++severity) {
    const WeatherSpec spec = snow(severity);
    EXPECT_GT(spec.get("snowfall_mm_h"), 0.0);
    EXPECT_GT(spec.get("visibility_m"), 0.0);
  }
  const auto weathers = physics_weathers();
  EXPECT_NE(std::find(weathers.begin(), weathers.end(), "snow"), weathers.end());
}

}  // namespace
}  // namespace rose::translate
