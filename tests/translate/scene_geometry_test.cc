#include "rose/translate/scene_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rose::translate {
namespace {

const float kNan = std::nanf("");

TEST(SceneGeometry, DensifyTreatsAboveTheHighestReturnAsFar) {
  cv::Mat1f sparse(5, 3, kNan);
  sparse(2, 0) = 20.0f;
  sparse(4, 0) = 30.0f;
  sparse(3, 2) = 10.0f;
  const cv::Mat1f dense = densify_disparity(sparse);
  EXPECT_EQ(dense(0, 0), 0.0f);  // above the column's highest return: sky
  EXPECT_EQ(dense(1, 0), 0.0f);
  EXPECT_EQ(dense(2, 0), 20.0f);
  EXPECT_EQ(dense(3, 0), 10.0f);                   // row 3 before its first valid pixel copies it
  EXPECT_EQ(cv::countNonZero(dense != dense), 0);  // no NaN left
  for (int v = 0; v < 5; ++v)
    for (int u = 0; u < 3; ++u) EXPECT_GE(dense(v, u), 0.0f);
}

TEST(SceneGeometry, ForwardWarpMovesANearSquareByItsDisparity) {
  cv::Mat1f left(10, 40, 2.0f);
  for (int v = 3; v < 7; ++v)
    for (int u = 20; u < 26; ++u) left(v, u) = 8.0f;
  const cv::Mat1f right = forward_warp_to_right(left);
  // The square lands 8 px to the left; the background stays at 2.
  EXPECT_EQ(right(5, 13), 8.0f);
  EXPECT_EQ(right(5, 17), 8.0f);
  EXPECT_EQ(right(5, 30), 2.0f);
  EXPECT_EQ(right(1, 15), 2.0f);
  // The nearer surface wins where both land (the square covers the background behind it).
  EXPECT_EQ(right(4, 12), 8.0f);
}

TEST(SceneGeometry, DepthOfUsesFocalBaselineAndDoffs) {
  data::Calibration rig;
  rig.fx = rig.fy = 700.0;
  rig.baseline_m = 0.5;
  EXPECT_DOUBLE_EQ(depth_of(35.0, rig), 10.0);
  EXPECT_TRUE(std::isinf(depth_of(0.0, rig)));
  rig.doffs = 5.0;
  EXPECT_DOUBLE_EQ(depth_of(30.0, rig), 10.0);
}

}  // namespace
}  // namespace rose::translate
