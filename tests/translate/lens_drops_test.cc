#include "rose/translate/lens_drops.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace rose::translate {
namespace {

cv::Mat3f gradient_scene() {
  cv::Mat3f light(375, 1242);
  for (int v = 0; v < light.rows; ++v)
    for (int u = 0; u < light.cols; ++u)
      light(v, u) =
          cv::Vec3f(static_cast<float>(u) / 1242.0f, static_cast<float>(v) / 375.0f, 0.2f);
  return light;
}

TEST(LensDrops, EachDropShowsTheSceneFlippedAndEachViewHasItsOwnDrops) {
  LensDrops drops;
  drops.count = 1.0;
  drops.radius_fraction = 0.1;
  drops.radius_spread = 0.0;
  drops.blur_px = 1.0;
  const cv::Mat3f scene = gradient_scene();
  cv::Mat3f left = scene.clone(), right = scene.clone();
  add_lens_drops(left, drops, 1);
  add_lens_drops(right, drops, 2);
  cv::Mat1b left_changed, right_changed;
  cv::Mat difference;
  cv::absdiff(left, scene, difference);
  cv::cvtColor(difference, difference, cv::COLOR_RGB2GRAY);
  left_changed = difference > 1e-4;
  cv::absdiff(right, scene, difference);
  cv::cvtColor(difference, difference, cv::COLOR_RGB2GRAY);
  right_changed = difference > 1e-4;
  ASSERT_GT(cv::countNonZero(left_changed), 1000);  // a disc of radius 37 px
  cv::Mat1b both;
  cv::bitwise_and(left_changed, right_changed, both);
  EXPECT_LT(cv::countNonZero(both), cv::countNonZero(left_changed) / 2);
  // Inside the drop the horizontal gradient runs the other way.
  cv::Moments m = cv::moments(left_changed, true);
  const int cx = static_cast<int>(m.m10 / m.m00), cy = static_cast<int>(m.m01 / m.m00);
  EXPECT_GT(left(cy, cx - 10)[0], left(cy, cx + 10)[0]);
  // Same seed, same drops.
  cv::Mat3f again = scene.clone();
  add_lens_drops(again, drops, 1);
  EXPECT_EQ(cv::norm(again, left, cv::NORM_INF), 0.0);
}

TEST(LensDrops, NoDropsLeaveTheLightAsItIs) {
  const cv::Mat3f scene = gradient_scene();
  cv::Mat3f light = scene.clone();
  add_lens_drops(light, LensDrops{}, 1);
  EXPECT_EQ(cv::norm(light, scene, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace rose::translate
