#include "rose/data/disparity_interpolation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rose::data {
namespace {

const float kNan = std::nanf("");

TEST(InterpolateBackground, InteriorRunsTakeTheFartherNeighbour) {
  cv::Mat1f d(1, 6);
  d << 10.0f, kNan, kNan, 4.0f, kNan, 7.0f;
  interpolate_background(d);
  EXPECT_EQ(d(0, 1), 4.0f);
  EXPECT_EQ(d(0, 2), 4.0f);
  EXPECT_EQ(d(0, 4), 4.0f);
}

TEST(InterpolateBackground, RowEndsCopyTheNearestValidPixel) {
  cv::Mat1f d(1, 5);
  d << kNan, kNan, 3.0f, 8.0f, kNan;
  interpolate_background(d);
  EXPECT_EQ(d(0, 0), 3.0f);
  EXPECT_EQ(d(0, 1), 3.0f);
  EXPECT_EQ(d(0, 4), 8.0f);
}

TEST(InterpolateBackground, EmptyRowsAreFilledOnlyByTheColumnPass) {
  cv::Mat1f d(4, 2, kNan);
  d(1, 0) = 5.0f;  // row 1: one valid pixel
  d(3, 1) = 2.0f;  // row 3: one valid pixel
  interpolate_background(d);
  // Rows 1 and 3 are filled by the row pass; row 0 copies row 1 (above the first valid).
  EXPECT_EQ(d(1, 1), 5.0f);
  EXPECT_EQ(d(3, 0), 2.0f);
  EXPECT_EQ(d(0, 0), 5.0f);
  EXPECT_EQ(d(0, 1), 5.0f);
  // Row 2 lies between valid rows: the devkit leaves it invalid.
  EXPECT_TRUE(std::isnan(d(2, 0)));
  EXPECT_TRUE(std::isnan(d(2, 1)));
}

TEST(InterpolateBackground, AllInvalidStaysInvalid) {
  cv::Mat1f d(3, 3, kNan);
  interpolate_background(d);
  EXPECT_EQ(cv::countNonZero(d == d), 0);  // NaN != NaN everywhere
}

}  // namespace
}  // namespace rose::data
