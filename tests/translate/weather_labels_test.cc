// Labels that stay true: every physics weather at its preset, camera model included (exposure,
// noise, motion blur, bloom), keeps each view where the ground truth says it is, so a predictor
// that matches the adverse pair exactly is not penalised against the clear pair's labels.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "preset_weather.h"
#include "rose/data/street_scene.h"
#include "rose/translate/scene_geometry.h"
#include "rose/translate/translator.h"
#include "rose/translate/weather_spec.h"

namespace rose::translate {
namespace {

// The shift of `moved` against `reference`: the median over 32x32 tiles of their edges' phase
// correlation, so that what a weather adds (lamps, headlights, streaks, flakes) moves no estimate
// while each view's brightness, noise and blur change none.
cv::Point2d shift_between(const cv::Mat& reference, const cv::Mat& moved) {
  const auto edges = [](const cv::Mat& rgb) {
    cv::Mat grey, dx, dy, magnitude;
    cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
    grey.convertTo(grey, CV_32F);
    cv::Sobel(grey, dx, CV_32F, 1, 0);
    cv::Sobel(grey, dy, CV_32F, 0, 1);
    cv::magnitude(dx, dy, magnitude);
    return magnitude;
  };
  const cv::Mat a = edges(reference), b = edges(moved);
  constexpr int kTile = 32;  // even: an odd size biases phase correlation by half a pixel
  cv::Mat window;
  cv::createHanningWindow(window, cv::Size(kTile, kTile), CV_32F);
  std::vector<double> xs, ys;
  for (int y = 0; y + kTile <= a.rows; y += kTile / 2)
    for (int x = 0; x + kTile <= a.cols; x += kTile / 2) {
      const cv::Rect tile(x, y, kTile, kTile);
      cv::Scalar mean, deviation;
      cv::meanStdDev(a(tile), mean, deviation);
      if (deviation[0] < 20.0) continue;  // too little structure to locate
      double response = 0.0;
      const cv::Point2d shift = cv::phaseCorrelate(a(tile), b(tile), window, &response);
      if (response < 0.2 || std::abs(shift.x) > 4 || std::abs(shift.y) > 4) continue;
      xs.push_back(shift.x);
      ys.push_back(shift.y);
    }
  EXPECT_GT(xs.size(), 20u) << "too few tiles to measure a shift";
  if (xs.empty()) return {};
  const auto median = [](std::vector<double> values) {
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
  };
  return {median(xs), median(ys)};
}

// The bias is the mean over renderings (two frames, four seeds): one image's estimate varies by
// a few hundredths of a pixel with the noise the weather draws.
TEST(WeatherLabels, EveryPhysicsWeatherKeepsBothViewsOnTheirLabels) {
  data::StreetSceneOptions options;
  options.width = 620;  // KITTI's field of view at half size
  options.height = 188;
  options.frames = 2;
  std::vector<StereoScene> scenes;
  for (int frame = 0; frame < options.frames; ++frame)
    scenes.push_back(
        make_stereo_scene(data::to_stereo_frame(data::render_street_scene(options, frame))));
  // The measurement itself: no shift between a view and itself.
  EXPECT_EQ(shift_between(scenes[0].left, scenes[0].left), cv::Point2d(0, 0));
  for (const std::string weather : {"night", "fog", "rain", "snow"}) {
    const WeatherSpec spec = testing::preset_weather(weather);
    cv::Point2d left, right, disparity;
    int renderings = 0;
    for (const StereoScene& scene : scenes)
      for (const std::uint64_t seed : {3u, 5u, 7u, 11u}) {
        const TranslatedPair pair = make_physics_translator(weather)->translate(scene, spec, seed);
        const cv::Point2d l = shift_between(scene.left, pair.left);
        const cv::Point2d r = shift_between(scene.right, pair.right);
        left += l;
        right += r;
        disparity.x += l.x - r.x;
        ++renderings;
      }
    left /= renderings;
    right /= renderings;
    disparity /= renderings;
    EXPECT_LT(std::abs(left.x), 0.05) << weather << " left " << left;
    EXPECT_LT(std::abs(left.y), 0.05) << weather << " left " << left;
    EXPECT_LT(std::abs(right.x), 0.05) << weather << " right " << right;
    EXPECT_LT(std::abs(right.y), 0.05) << weather << " right " << right;
    // The disparity the pairs show against the one labelled.
    EXPECT_LT(std::abs(disparity.x), 0.05) << weather << " disparity bias " << disparity.x;
    std::cout << weather << " mean shift left " << left << " right " << right << ", disparity bias "
              << disparity.x << " px\n";
  }
}

}  // namespace
}  // namespace rose::translate
