#include "rose/train/losses.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rose::train {
namespace {

torch::Tensor ramp_image(int64_t height, int64_t width) {
  // Smooth, textured content so that a shift is visible and SSIM is well defined.
  const torch::Tensor x = torch::arange(width, torch::kFloat).view({1, 1, 1, width});
  const torch::Tensor y = torch::arange(height, torch::kFloat).view({1, 1, height, 1});
  const torch::Tensor grey = 0.5 + 0.4 * torch::sin(x * 0.7 + y * 0.3);
  return torch::cat({grey, grey.pow(2), 1 - grey}, 1);
}

TEST(Losses, MaskedMeanAveragesOnlyKeptPixels) {
  const torch::Tensor values = torch::tensor({1.0f, 2.0f, 3.0f, 4.0f}).view({1, 1, 2, 2});
  const torch::Tensor mask = torch::tensor({1.0f, 0.0f, 0.0f, 1.0f}).view({1, 1, 2, 2});
  EXPECT_FLOAT_EQ(masked_mean(values, mask).item<float>(), 2.5f);
  EXPECT_FLOAT_EQ(masked_mean(values, torch::zeros_like(mask)).item<float>(), 0.0f);
  EXPECT_FLOAT_EQ(masked_mean(values, torch::Tensor()).item<float>(), 2.5f);
  // The paper's 1/N (and the released smooth_l1 of masked maps): the kept values over every pixel.
  EXPECT_FLOAT_EQ(masked_mean(values, mask, MaskedMean::kOverAllPixels).item<float>(), 1.25f);
  EXPECT_FLOAT_EQ(
      masked_mean(values, torch::zeros_like(mask), MaskedMean::kOverAllPixels).item<float>(), 0.0f);
}

TEST(Losses, ReconstructionSamplesTheRightViewAtXMinusD) {
  const torch::Tensor right = ramp_image(6, 20);
  const torch::Tensor disparity = torch::full({1, 1, 6, 20}, 3.0f);
  const Reconstruction rebuilt = reconstruct_left(right, disparity);
  using torch::indexing::Slice;
  // I_L'(x) = I_R(x - 3): columns 3.. are the right image's columns 0..16.
  EXPECT_TRUE(torch::allclose(rebuilt.image.index({Slice(), Slice(), Slice(), Slice(3, 20)}),
                              right.index({Slice(), Slice(), Slice(), Slice(0, 17)}), 1e-5, 1e-5));
  EXPECT_EQ(rebuilt.in_view.index({0, 0, 0, 2}).item<float>(), 0.0f);
  EXPECT_EQ(rebuilt.in_view.index({0, 0, 0, 3}).item<float>(), 1.0f);
}

TEST(Losses, PhotometricLossIsZeroForTheTrueDisparityAndL1WithoutSsim) {
  const torch::Tensor right = ramp_image(8, 24);
  const torch::Tensor disparity = torch::full({1, 1, 8, 24}, 2.0f);
  const torch::Tensor left = reconstruct_left(right, disparity).image;
  EXPECT_LT(photometric_loss(left, right, disparity).item<float>(), 1e-6f);
  // alpha 0: the mean |I_L - I_L'| over in-view pixels; a constant offset of 0.1 gives 0.1.
  PhotometricOptions l1_only;
  l1_only.alpha = 0.0;
  EXPECT_NEAR(photometric_loss(left + 0.1, right, disparity, l1_only).item<float>(), 0.1f, 1e-5f);
  l1_only.penalty = Penalty::kSquareRoot;
  EXPECT_NEAR(photometric_loss(left + 0.09, right, disparity, l1_only).item<float>(), 0.3f, 1e-4f);
}

TEST(Losses, SsimIsOneForIdenticalImagesAndFollowsItsFormula) {
  const torch::Tensor image = ramp_image(9, 9);
  for (const SsimWindow window : {SsimWindow::kBox3, SsimWindow::kGaussian11})
    EXPECT_NEAR(ssim(image, image, window).min().item<float>(), 1.0f, 1e-4f);
  // Two constant images a and b: SSIM = (2ab + C1) / (a^2 + b^2 + C1).
  const torch::Tensor a = torch::full({1, 1, 5, 5}, 0.2f), b = torch::full({1, 1, 5, 5}, 0.6f);
  const double c1 = 1e-4;
  EXPECT_NEAR(ssim(a, b, SsimWindow::kBox3).mean().item<double>(),
              (2 * 0.2 * 0.6 + c1) / (0.04 + 0.36 + c1), 1e-4);  // float32 variances
}

TEST(Losses, SmoothnessWeighsDisparityGradientsByImageEdges) {
  // D = [[0, 1], [0, 1]] over a flat image: |dD/dx| = 1 twice, weight exp(0) = 1, dD/dy = 0.
  const torch::Tensor disparity = torch::tensor({0.0f, 1.0f, 0.0f, 1.0f}).view({1, 1, 2, 2});
  const torch::Tensor flat = torch::zeros({1, 3, 2, 2});
  EXPECT_NEAR(smoothness_loss(disparity, flat).item<float>(), 1.0f, 1e-6f);
  EXPECT_NEAR(smoothness_loss(disparity, flat, 1.0 / 20).item<float>(), 0.05f, 1e-6f);
  // An image edge of 1 where the disparity steps: weight exp(-1).
  const torch::Tensor edge =
      torch::tensor({0.0f, 1.0f, 0.0f, 1.0f}).view({1, 1, 2, 2}).expand({1, 3, 2, 2});
  EXPECT_NEAR(smoothness_loss(disparity, edge).item<float>(), std::exp(-1.0f), 1e-6f);
}

TEST(Losses, FeatureConsistencyIsOneMinusCosine) {
  const torch::Tensor a = torch::randn({2, 8, 3, 3});
  EXPECT_NEAR(feature_consistency_loss(a, a).item<float>(), 0.0f, 1e-5f);
  EXPECT_NEAR(feature_consistency_loss(a, -a).item<float>(), 2.0f, 1e-5f);
  EXPECT_NEAR(feature_consistency_loss(a, 3 * a).item<float>(), 0.0f, 1e-5f);
  EXPECT_NEAR(feature_consistency_loss(a, a + 1, FeatureDistance::kSmoothL1).item<float>(), 0.5f,
              1e-6f);
}

TEST(Losses, SequenceLossWeighsLaterPredictionsMore) {
  const torch::Tensor target = torch::zeros({1, 1, 2, 2});
  const std::vector<torch::Tensor> predictions{torch::full({1, 1, 2, 2}, 3.0f),
                                               torch::full({1, 1, 2, 2}, 2.0f),
                                               torch::full({1, 1, 2, 2}, 1.0f)};
  // 0.81 * 3 + 0.9 * 2 + 1 * 1.
  EXPECT_NEAR(sequence_loss(predictions, target, torch::ones_like(target), 0.9).item<float>(),
              0.81f * 3 + 0.9f * 2 + 1.0f, 1e-5f);
  // Smooth L1: 0.5 e^2 below 1, |e| - 0.5 above.
  EXPECT_NEAR(sequence_loss({torch::full({1, 1, 2, 2}, 0.5f)}, target, torch::Tensor(), 0.9,
                            Penalty::kSmoothL1)
                  .item<float>(),
              0.125f, 1e-6f);
  // Masked-out pixels do not count, even where the target is far off.
  torch::Tensor mask = torch::zeros_like(target);
  mask.index_put_({0, 0, 0, 0}, 1.0f);
  torch::Tensor off = torch::full({1, 1, 2, 2}, 100.0f);
  off.index_put_({0, 0, 0, 0}, 1.0f);
  EXPECT_NEAR(sequence_loss({off}, target, mask, 0.9).item<float>(), 1.0f, 1e-6f);
  EXPECT_NEAR(
      sequence_loss({off}, target, mask, 0.9, Penalty::kAbsolute, MaskedMean::kOverAllPixels)
          .item<float>(),
      0.25f, 1e-6f);
}

TEST(Losses, LeftRightConsistencyKeepsPixelsWhoseMatchAgrees) {
  const torch::Tensor left = torch::full({1, 1, 4, 16}, 2.0f);
  // The right view's disparity of a fronto-parallel plane is the same constant.
  const torch::Tensor agree = left_right_consistency(left, torch::full({1, 1, 4, 16}, 2.5f), 1.0);
  EXPECT_EQ(agree.index({0, 0, 0, 1}).item<float>(), 0.0f);  // x - d out of view
  EXPECT_EQ(agree.index({0, 0, 0, 5}).item<float>(), 1.0f);
  const torch::Tensor disagree =
      left_right_consistency(left, torch::full({1, 1, 4, 16}, 4.0f), 1.0);
  EXPECT_EQ(disagree.sum().item<float>(), 0.0f);
  EXPECT_TRUE(torch::equal(flip_horizontally(flip_horizontally(left)), left));
}

TEST(Losses, GradientsFlowThroughThePhotometricLoss) {
  const torch::Tensor right = ramp_image(8, 24);
  const torch::Tensor left = reconstruct_left(right, torch::full({1, 1, 8, 24}, 2.0f)).image;
  torch::Tensor disparity = torch::full({1, 1, 8, 24}, 1.0f, torch::requires_grad());
  photometric_loss(left, right, disparity).backward();
  ASSERT_TRUE(disparity.grad().defined());
  EXPECT_TRUE(torch::isfinite(disparity.grad()).all().item<bool>());
  EXPECT_GT(disparity.grad().abs().sum().item<float>(), 0.0f);
}

}  // namespace
}  // namespace rose::train
