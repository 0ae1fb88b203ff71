#include "rose/train/augmentation.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

namespace rose::train {
namespace {

cv::Mat gradient_image() {
  cv::Mat image(12, 16, CV_32FC3);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      image.at<cv::Vec3f>(y, x) = {static_cast<float>(x) / 16, static_cast<float>(y) / 12, 0.5f};
  return image;
}

double difference(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_L1); }

TEST(Augmentation, ColourJitterIsSeededAndDrawnPerCall) {
  cv::Mat a = gradient_image(), b = gradient_image(), c = gradient_image();
  std::mt19937_64 first(5), second(5);
  jitter_colors(a, ColorJitter{}, first);
  jitter_colors(b, ColorJitter{}, second);
  EXPECT_EQ(difference(a, b), 0.0);
  // The next draw of the same generator is another jitter: per view, as asymmetric
  // augmentation wants.
  jitter_colors(c, ColorJitter{}, first);
  EXPECT_GT(difference(a, c), 0.0);
  double low = 1, high = 0;
  cv::minMaxLoc(a.reshape(1), &low, &high);
  EXPECT_GE(low, 0.0);
  EXPECT_LE(high, 1.0);
}

TEST(Augmentation, EachOperationAppliesWithItsProbability) {
  ColorJitter never;
  never.operation_probability = 0.0;
  cv::Mat image = gradient_image();
  std::mt19937_64 generator(1);
  jitter_colors(image, never, generator);
  EXPECT_EQ(difference(image, gradient_image()), 0.0);

  // Probability 1 draws nothing more than before, so such recipes keep their bytes.
  ColorJitter always;
  cv::Mat with_probability = gradient_image(), without = gradient_image();
  std::mt19937_64 g1(9), g2(9);
  always.operation_probability = 1.0;
  jitter_colors(with_probability, always, g1);
  jitter_colors(without, ColorJitter{}, g2);
  EXPECT_EQ(difference(with_probability, without), 0.0);
  EXPECT_EQ(g1(), g2());

  // At 0.5, some of 64 draws leave the image as it was and some change it.
  ColorJitter half;
  half.operation_probability = 0.5;
  half.brightness = {2.0, 2.0};  // only brightness would change this image much
  half.contrast = half.saturation = half.gamma = Range{1.0, 1.0};
  half.hue = Range{0.0, 0.0};
  int unchanged = 0;
  std::mt19937_64 generator_half(3);
  for (int i = 0; i < 64; ++i) {
    cv::Mat copy = gradient_image();
    jitter_colors(copy, half, generator_half);
    unchanged += difference(copy, gradient_image()) < 1e-3 ? 1 : 0;
  }
  EXPECT_GT(unchanged, 10);
  EXPECT_LT(unchanged, 54);
}

TEST(Augmentation, GridMaskAndOcclusionChangeOnlyWhatTheySay) {
  cv::Mat image = gradient_image() + cv::Scalar::all(0.1);
  std::mt19937_64 generator(2);
  mask_grid_cells(image, 4, 1.0, generator);
  EXPECT_EQ(cv::countNonZero(image.reshape(1)), 0);
  cv::Mat boxed = gradient_image();
  occlude_box(boxed, 4, 5, generator);
  const cv::Mat difference_image = cv::abs(boxed - gradient_image());
  const cv::Mat changed = difference_image.reshape(1) > 1e-6f;
  EXPECT_GT(cv::countNonZero(changed), 0);
  EXPECT_LE(cv::countNonZero(changed), 4 * 4 * 3);
}

}  // namespace
}  // namespace rose::train
