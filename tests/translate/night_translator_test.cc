#include <gtest/gtest.h>

#include <cmath>

#include "preset_weather.h"
#include "rose/translate/photometry.h"
#include "rose/translate/translator.h"

namespace rose::translate {
namespace {

StereoScene flat_scene() {
  StereoScene scene;
  scene.calibration.fx = scene.calibration.fy = 400.0;
  scene.calibration.cx = 99.5;
  scene.calibration.cy = 74.5;
  scene.calibration.baseline_m = 0.5;
  scene.left = cv::Mat(150, 200, CV_8UC3, cv::Scalar(180, 180, 180));
  scene.right = scene.left.clone();
  // A wall 10 m away filling both views.
  scene.left_disparity = cv::Mat1f(150, 200, 20.0f);
  scene.right_disparity = scene.left_disparity.clone();
  return scene;
}

WeatherSpec night() {
  // No lights and no vignetting on a flat field: any structure left is noise.
  return testing::preset_weather("night", 0,
                                 {{"darkness", 0.2},
                                  {"lamp_intensity", 0.0},
                                  {"headlight_intensity", 0.0},
                                  {"glow_intensity", 0.0},
                                  {"sodium_fraction", 0.0},
                                  {"camera_vignetting", 0.0}});
}

TEST(NightTranslator, IsDarkerThanDayUntilTheCameraGainsIt) {
  const StereoScene scene = flat_scene();
  const TranslatedPair pair = make_physics_translator("night")->translate(scene, night(), 5);
  const double before_camera = cv::mean(linear_to_srgb(pair.scene_left))[0];
  EXPECT_LT(before_camera, 0.6 * cv::mean(scene.left)[0]);
  // Auto-exposure brings the view back towards its target, with the noise of the gain.
  EXPECT_GT(cv::mean(pair.left)[0], before_camera);
}

TEST(NightTranslator, CameraNoiseIsIndependentBetweenTheViews) {
  const StereoScene scene = flat_scene();  // identical views: any difference is noise
  const TranslatedPair pair = make_physics_translator("night")->translate(scene, night(), 5);
  cv::Mat left, right;
  pair.left.convertTo(left, CV_64F);
  pair.right.convertTo(right, CV_64F);
  const cv::Scalar left_mean = cv::mean(left), right_mean = cv::mean(right);
  double covariance = 0, left_variance = 0, right_variance = 0;
  for (int v = 0; v < left.rows; ++v)
    for (int u = 0; u < left.cols; ++u) {
      const double a = left.at<cv::Vec3d>(v, u)[1] - left_mean[1];
      const double b = right.at<cv::Vec3d>(v, u)[1] - right_mean[1];
      covariance += a * b;
      left_variance += a * a;
      right_variance += b * b;
    }
  ASSERT_GT(left_variance, 0.0);
  const double correlation = covariance / std::sqrt(left_variance * right_variance);
  EXPECT_LT(std::abs(correlation), 0.05);
  EXPECT_GT(std::sqrt(left_variance / static_cast<double>(left.total())),
            1.0);  // there is noise to speak of
  // The same seed gives the same noise.
  const TranslatedPair again = make_physics_translator("night")->translate(scene, night(), 5);
  EXPECT_EQ(cv::norm(again.left, pair.left, cv::NORM_INF), 0.0);
}

TEST(NightTranslator, LampsLightBothViewsAlike) {
  StereoScene scene = flat_scene();
  WeatherSpec spec = night();
  spec.parameters["lamp_intensity"] = 20.0;
  spec.parameters["lamp_spacing_m"] = 8.0;
  const TranslatedPair pair = make_physics_translator("night")->translate(scene, spec, 9);
  // The wall is at d = 20 px: the right view at x - 20 sees the same lit point as the left at x.
  const cv::Mat left = linear_to_srgb(pair.scene_left), right = linear_to_srgb(pair.scene_right);
  double difference = 0;
  int count = 0;
  for (int v = 0; v < 150; v += 5)
    for (int u = 40; u < 200; u += 5) {
      difference += std::abs(left.at<cv::Vec3b>(v, u)[0] - right.at<cv::Vec3b>(v, u - 20)[0]);
      ++count;
    }
  EXPECT_LT(difference / count, 1.5);
  EXPECT_GT(cv::mean(pair.scene_left)[0],
            cv::mean(make_physics_translator("night")->translate(scene, night(), 9).scene_left)[0]);
}

}  // namespace
}  // namespace rose::translate
