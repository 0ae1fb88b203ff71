// Photometry: the bloom, which blurs only the part of a frame near over-exposed light, against
// the blur of the whole frame.

#include "rose/translate/photometry.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

namespace rose::translate {
namespace {

cv::Mat3f whole_frame_bloom(cv::Mat3f light, double sigma, double strength) {
  cv::Mat3f excess;
  cv::max(light - cv::Scalar::all(1.0), 0.0, excess);
  cv::GaussianBlur(excess, excess, cv::Size(), sigma);
  light += excess * strength;
  return light;
}

TEST(Photometry, BloomEqualsTheBlurOfTheWholeFrame) {
  std::mt19937 random(3);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  // Over-exposed spots inside, at each border and in a corner, and none at all.
  const std::vector<std::vector<cv::Point>> spots = {
      {{150, 60}}, {{2, 40}, {140, 90}}, {{297, 5}}, {{0, 0}}, {{160, 119}, {10, 118}}, {}};
  for (const double sigma : {1.5, 6.0, 20.0})
    for (std::size_t trial = 0; trial < spots.size(); ++trial) {
      cv::Mat3f light(120, 300);
      for (auto& pixel : light) pixel = {uniform(random), uniform(random), uniform(random)};
      for (const cv::Point& spot : spots[trial])
        cv::circle(light, spot, 3, cv::Scalar(4.0, 2.5, 1.5), cv::FILLED);
      cv::Mat3f bloomed = light.clone();
      add_bloom(bloomed, sigma, 0.3);
      const cv::Mat3f expected = whole_frame_bloom(light, sigma, 0.3);
      cv::Mat different;
      cv::compare(bloomed.reshape(1), expected.reshape(1), different, cv::CMP_NE);
      EXPECT_EQ(cv::countNonZero(different), 0) << "sigma " << sigma << ", case " << trial;
    }
}

}  // namespace
}  // namespace rose::translate
