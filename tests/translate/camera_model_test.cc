#include "rose/translate/camera_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "preset_weather.h"

namespace rose::translate {
namespace {

data::Calibration small_rig() {
  data::Calibration rig;
  rig.fx = rig.fy = 200.0;
  rig.cx = 99.5;
  rig.cy = 74.5;
  rig.baseline_m = 0.5;
  return rig;
}

CameraModel quiet_camera() {
  CameraModel camera;
  camera.gain_mismatch = 0.0;
  camera.vignetting = 0.0;
  return camera;
}

// A noiseless camera moving at 20 m/s through a 0.02 s exposure: 0.4 m of travel.
CameraModel moving_camera() {
  CameraModel camera = quiet_camera();
  camera.full_well_e = 1e7;
  camera.read_noise_e = 0.0;
  camera.speed_m_s = 20.0;
  camera.base_exposure_s = camera.max_exposure_s = 0.02;
  return camera;
}

double standard_deviation(const cv::Mat& image) {
  cv::Scalar mean, deviation;
  cv::meanStdDev(image, mean, deviation);
  return deviation[1];
}

TEST(CameraModel, ExposesLongerFirstThenGainsAndShortensForBrightScenes) {
  CameraModel camera;
  camera.exposure_target = 0.18;
  camera.base_exposure_s = 0.005;
  camera.max_exposure_s = 0.02;  // 4x base
  camera.max_gain = 8.0;
  const Exposure dim = choose_exposure(camera, 0.09);
  EXPECT_NEAR(dim.time_ratio, 2.0, 1e-12);
  EXPECT_NEAR(dim.gain, 1.0, 1e-12);
  const Exposure dark = choose_exposure(camera, 0.009);
  EXPECT_NEAR(dark.time_ratio, 4.0, 1e-12);
  EXPECT_NEAR(dark.gain, 5.0, 1e-12);
  const Exposure black = choose_exposure(camera, 1e-5);
  EXPECT_NEAR(black.gain, 8.0, 1e-12);  // the camera runs out of gain: the image stays dark
  const Exposure fog = choose_exposure(camera, 0.6);
  EXPECT_NEAR(fog.time_ratio, 0.3, 1e-12);
  EXPECT_NEAR(fog.gain, 1.0, 1e-12);
}

TEST(CameraModel, DarkerScenesGetTheNoiseOfTheirGain) {
  const data::Calibration rig = small_rig();
  const CameraModel camera = quiet_camera();
  const cv::Mat3f day(150, 200, cv::Vec3f::all(0.18f)), night(150, 200, cv::Vec3f::all(0.004f));
  const cv::Mat day_image = photograph(day.clone(), {}, CameraView::left(rig), rig, camera, 1);
  const cv::Mat night_image = photograph(night.clone(), {}, CameraView::left(rig), rig, camera, 1);
  // Auto-exposure brings the night towards the target, but only with gain, and gain is noise.
  EXPECT_GT(cv::mean(night_image)[1], 0.5 * cv::mean(day_image)[1]);
  EXPECT_GT(standard_deviation(night_image), 2.0 * standard_deviation(day_image));
  EXPECT_GT(standard_deviation(day_image), 0.3);  // shot noise even in daylight
}

TEST(CameraModel, EachViewHasItsOwnDrawAndASeedGivesTheSameBytes) {
  const data::Calibration rig = small_rig();
  const CameraModel camera = quiet_camera();
  const cv::Mat3f light(150, 200, cv::Vec3f::all(0.02f));
  const cv::Mat a = photograph(light.clone(), {}, CameraView::left(rig), rig, camera, 1);
  const cv::Mat b = photograph(light.clone(), {}, CameraView::left(rig), rig, camera, 2);
  const cv::Mat again = photograph(light.clone(), {}, CameraView::left(rig), rig, camera, 1);
  EXPECT_GT(cv::norm(a, b, cv::NORM_L1), 0.0);
  EXPECT_EQ(cv::norm(a, again, cv::NORM_INF), 0.0);
}

TEST(CameraModel, VignettingDarkensTheCorners) {
  const data::Calibration rig = small_rig();
  CameraModel camera = quiet_camera();
  camera.vignetting = 0.4;
  camera.full_well_e = 1e7;  // no visible noise
  camera.read_noise_e = 0.0;
  const cv::Mat image = photograph(cv::Mat3f(150, 200, cv::Vec3f::all(0.18f)), {},
                                   CameraView::left(rig), rig, camera, 1);
  const double centre = cv::mean(image(cv::Rect(90, 65, 20, 20)))[1];
  const double corner = cv::mean(image(cv::Rect(0, 0, 10, 10)))[1];
  EXPECT_LT(corner, 0.85 * centre);
}

TEST(CameraModel, ForwardMotionBlursNearThingsAtTheEdgesNotTheCentre) {
  const data::Calibration rig = small_rig();
  CameraModel camera = moving_camera();
  cv::Mat3f stripes(150, 200);
  for (int v = 0; v < 150; ++v)
    for (int u = 0; u < 200; ++u)
      stripes(v, u) = cv::Vec3f::all((u / 3 + v / 3) % 2 ? 0.3f : 0.05f);
  const cv::Mat1f wall(150, 200, 25.0f);  // Z = 4 m
  camera.speed_m_s = 0.0;
  const cv::Mat still = photograph(stripes.clone(), wall, CameraView::left(rig), rig, camera, 1);
  camera.speed_m_s = 20.0;
  const cv::Mat moving = photograph(stripes.clone(), wall, CameraView::left(rig), rig, camera, 1);
  const cv::Rect centre(90, 65, 20, 20), edge(0, 0, 20, 20);
  EXPECT_LT(standard_deviation(moving(edge)), 0.5 * standard_deviation(still(edge)));
  EXPECT_GT(standard_deviation(moving(centre)), 0.6 * standard_deviation(still(centre)));
}

// The exposure is centred on the labelled instant: a blurred point stays where its disparity
// says (its streak straddles it), instead of half a streak away.
TEST(CameraModel, MotionBlurKeepsAPointsCentroidOnItsLabel) {
  const data::Calibration rig = small_rig();
  CameraModel camera = moving_camera();  // 10 % of Z = 4 m during the exposure
  camera.jpeg_quality = 0;
  cv::Mat3f dot(150, 200, cv::Vec3f::all(0.0f));
  const cv::Point2d at(170.0, 20.0);  // about 89 px from the centre: a 9 px streak
  dot(cv::Rect(169, 19, 3, 3)) = cv::Vec3f::all(1.0f);
  const cv::Mat1f wall(150, 200, 25.0f);
  cv::Mat gray;
  cv::cvtColor(photograph(dot, wall, CameraView::left(rig), rig, camera, 1), gray,
               cv::COLOR_RGB2GRAY);
  gray.convertTo(gray, CV_64F, 1.0 / 255.0);
  // Back to linear light, where the blur averages.
  cv::Mat linear = gray.clone();
  linear.forEach<double>([](double& v, const int*) {
    v = v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  });
  const cv::Moments moments = cv::moments(linear);
  ASSERT_GT(moments.m00, 0.0);
  const cv::Point2d centroid(moments.m10 / moments.m00, moments.m01 / moments.m00);
  // Within 0.5 px of a 9 px streak: what is left is second order (a streak gathered from a
  // range of scales is longer outwards; 0.4 px measured). Ending the exposure at the labelled
  // instant puts the centroid 4.9 px inwards.
  EXPECT_LT(cv::norm(centroid - at), 0.5) << "centroid " << centroid;
  // And it did blur: the streak is several pixels long.
  cv::Mat lit;
  cv::threshold(gray, lit, 0.01, 1.0, cv::THRESH_BINARY);
  EXPECT_GT(cv::countNonZero(lit), 3 * 3 * 2);
}

TEST(CameraModel, PresetsWithTheCameraCarryItsParameters) {
  const CameraModel camera = CameraModel::from(
      testing::preset_weather("fog", 0, {{"camera_max_gain", 2.0}, {"camera_jpeg_quality", 80.0}}));
  EXPECT_EQ(camera.max_gain, 2.0);
  EXPECT_EQ(camera.jpeg_quality, 80);
  EXPECT_EQ(camera.full_well_e, CameraModel().full_well_e);
  for (const auto& [key, parameter] : camera_parameter_defaults()) {
    EXPECT_LE(parameter.min, parameter.value) << key;
    EXPECT_LE(parameter.value, parameter.max) << key;
  }
}

}  // namespace
}  // namespace rose::translate
