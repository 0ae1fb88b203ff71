// The self-supervised losses against an independent computation: plain loops over pixels that
// follow the paper's formulas (no LibTorch operator in the reference), on tiny random pairs; and
// on a rendered street scene, the ground truth scores well below every constant disparity map,
// so a network that minimises the loss has a reason to find the ground truth.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "rose/data/street_scene.h"
#include "rose/train/losses.h"

namespace rose::train {
namespace {

// A [B, C, H, W] float tensor read element by element.
struct Grid {
  explicit Grid(const torch::Tensor& tensor) : t(tensor.contiguous()), a(t.accessor<float, 4>()) {}
  float operator()(int64_t b, int64_t c, int64_t y, int64_t x) const { return a[b][c][y][x]; }
  int64_t batch() const { return t.size(0); }
  int64_t channels() const { return t.size(1); }
  int64_t height() const { return t.size(2); }
  int64_t width() const { return t.size(3); }
  torch::Tensor t;
  torch::TensorAccessor<float, 4> a;
};

// The right view sampled at (x - d, y) by linear interpolation, and whether x - d is in view.
float sample_right(const Grid& right, int64_t b, int64_t c, int64_t y, double x) {
  const int64_t x0 = static_cast<int64_t>(std::floor(x));
  const double w1 = x - std::floor(x);
  const auto at = [&](int64_t xi) {
    return xi < 0 || xi >= right.width() ? 0.0f : right(b, c, y, xi);
  };
  return static_cast<float>((1 - w1) * at(x0) + w1 * at(x0 + 1));
}

// Reflect-padded index, as the box window's padding.
int64_t reflect(int64_t i, int64_t size) { return i < 0 ? -i : (i >= size ? 2 * size - 2 - i : i); }

// alpha (1 - SSIM_3x3) / 2 + (1 - alpha) |I_L - I_L'| over in-view pixels, per example, then
// averaged over the batch.
double reference_photometric(const torch::Tensor& left_t, const torch::Tensor& right_t,
                             const torch::Tensor& disparity_t, double alpha) {
  const Grid left(left_t), right(right_t), disparity(disparity_t);
  const int64_t height = left.height(), width = left.width(), channels = left.channels();
  double total = 0;
  for (int64_t b = 0; b < left.batch(); ++b) {
    // The rebuilt left view first: SSIM needs its neighbourhoods.
    std::vector<float> rebuilt(static_cast<std::size_t>(channels * height * width));
    const auto rebuilt_at = [&](int64_t c, int64_t y, int64_t x) -> float& {
      return rebuilt[static_cast<std::size_t>((c * height + y) * width + x)];
    };
    for (int64_t c = 0; c < channels; ++c)
      for (int64_t y = 0; y < height; ++y)
        for (int64_t x = 0; x < width; ++x)
          rebuilt_at(c, y, x) =
              sample_right(right, b, c, y, static_cast<double>(x) - disparity(b, 0, y, x));
    double sum = 0;
    int64_t kept = 0;
    for (int64_t y = 0; y < height; ++y)
      for (int64_t x = 0; x < width; ++x) {
        const double source = static_cast<double>(x) - disparity(b, 0, y, x);
        if (source < 0 || source > static_cast<double>(width - 1)) continue;
        double structure = 0, intensity = 0;
        for (int64_t c = 0; c < channels; ++c) {
          double ma = 0, mb = 0, saa = 0, sbb = 0, sab = 0;
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int64_t yy = reflect(y + dy, height), xx = reflect(x + dx, width);
              const double va = left(b, c, yy, xx), vb = rebuilt_at(c, yy, xx);
              ma += va / 9;
              mb += vb / 9;
              saa += va * va / 9;
              sbb += vb * vb / 9;
              sab += va * vb / 9;
            }
          const double c1 = 1e-4, c2 = 9e-4;
          const double ssim = ((2 * ma * mb + c1) * (2 * (sab - ma * mb) + c2)) /
                              ((ma * ma + mb * mb + c1) * (saa - ma * ma + sbb - mb * mb + c2));
          structure += ssim / static_cast<double>(channels);
          intensity +=
              std::abs(left(b, c, y, x) - rebuilt_at(c, y, x)) / static_cast<double>(channels);
        }
        sum += alpha * std::clamp((1 - structure) / 2, 0.0, 1.0) + (1 - alpha) * intensity;
        ++kept;
      }
    total += kept > 0 ? sum / static_cast<double>(kept) : 0.0;
  }
  return total / static_cast<double>(left.batch());
}

// mean |dD/dx| exp(-mean_c |dI/dx|) + the same along y, D scaled first; or (by_weight_sum) the
// sum of both weighted terms over the sum of the weights + 1e-3, as the released code.
double reference_smoothness(const torch::Tensor& disparity_t, const torch::Tensor& image_t,
                            double scale, bool by_weight_sum = false) {
  const Grid disparity(disparity_t), image(image_t);
  const int64_t height = image.height(), width = image.width(), channels = image.channels();
  double along_x = 0, along_y = 0, weights = 0;
  for (int64_t b = 0; b < image.batch(); ++b)
    for (int64_t y = 0; y < height; ++y)
      for (int64_t x = 0; x < width; ++x) {
        const auto edge = [&](int64_t y2, int64_t x2) {
          double step = 0;
          for (int64_t c = 0; c < channels; ++c)
            step +=
                std::abs(image(b, c, y2, x2) - image(b, c, y, x)) / static_cast<double>(channels);
          return std::exp(-step);
        };
        if (x + 1 < width) {
          along_x +=
              scale * std::abs(disparity(b, 0, y, x + 1) - disparity(b, 0, y, x)) * edge(y, x + 1);
          weights += edge(y, x + 1);
        }
        if (y + 1 < height) {
          along_y +=
              scale * std::abs(disparity(b, 0, y + 1, x) - disparity(b, 0, y, x)) * edge(y + 1, x);
          weights += edge(y + 1, x);
        }
      }
  if (by_weight_sum) return (along_x + along_y) / (weights + 1e-3);
  const double batch = static_cast<double>(image.batch());
  const double rows = static_cast<double>(height), columns = static_cast<double>(width);
  return along_x / (batch * rows * (columns - 1)) + along_y / (batch * (rows - 1) * columns);
}

TEST(LossKnownAnswers, PhotometricLossEqualsPixelLoopsOnRandomPairs) {
  torch::manual_seed(3);
  const torch::Tensor left = torch::rand({2, 3, 7, 12}), right = torch::rand({2, 3, 7, 12});
  const torch::Tensor disparity = torch::rand({2, 1, 7, 12}) * 4.0;
  for (const double alpha : {0.0, 0.85, 1.0}) {
    PhotometricOptions options;
    options.alpha = alpha;
    EXPECT_NEAR(photometric_loss(left, right, disparity, options).item<double>(),
                reference_photometric(left, right, disparity, alpha), 2e-5)
        << "alpha " << alpha;
  }
}

TEST(LossKnownAnswers, SmoothnessEqualsPixelLoopsOnRandomMaps) {
  torch::manual_seed(4);
  const torch::Tensor image = torch::rand({2, 3, 6, 9}), disparity = torch::rand({2, 1, 6, 9}) * 30;
  for (const double scale : {1.0, 0.05})
    for (const bool by_weight_sum : {false, true})
      EXPECT_NEAR(smoothness_loss(disparity, image, scale, by_weight_sum).item<double>(),
                  reference_smoothness(disparity, image, scale, by_weight_sum), 1e-5 * scale * 30)
          << "scale " << scale << (by_weight_sum ? ", by the weight sum" : "");
}

TEST(LossKnownAnswers, SequenceAndConsistencyLossesEqualTheirSums) {
  torch::manual_seed(5);
  const torch::Tensor target = torch::rand({2, 1, 4, 5}) * 10;
  const torch::Tensor mask = (torch::rand({2, 1, 4, 5}) > 0.3).to(torch::kFloat);
  std::vector<torch::Tensor> predictions;
  for (int i = 0; i < 4; ++i) predictions.push_back(torch::rand({2, 1, 4, 5}) * 10);
  double expected = 0;
  for (int i = 0; i < 4; ++i) {
    const Grid p(predictions[static_cast<std::size_t>(i)]), t(target), m(mask);
    double per_batch = 0;
    for (int64_t b = 0; b < 2; ++b) {
      double sum = 0, count = 0;
      for (int64_t y = 0; y < 4; ++y)
        for (int64_t x = 0; x < 5; ++x) {
          sum += m(b, 0, y, x) * std::abs(p(b, 0, y, x) - t(b, 0, y, x));
          count += m(b, 0, y, x);
        }
      per_batch += (count > 0 ? sum / count : 0) / 2;
    }
    expected += std::pow(0.9, 3 - i) * per_batch;
  }
  EXPECT_NEAR(sequence_loss(predictions, target, mask, 0.9).item<double>(), expected, 1e-4);

  // 1 - cosine along channels, averaged over positions.
  const torch::Tensor a = torch::randn({1, 4, 2, 3}), b = torch::randn({1, 4, 2, 3});
  const Grid ga(a), gb(b);
  double cosine_sum = 0;
  for (int64_t y = 0; y < 2; ++y)
    for (int64_t x = 0; x < 3; ++x) {
      double dot = 0, na = 0, nb = 0;
      for (int64_t c = 0; c < 4; ++c) {
        dot += ga(0, c, y, x) * gb(0, c, y, x);
        na += ga(0, c, y, x) * ga(0, c, y, x);
        nb += gb(0, c, y, x) * gb(0, c, y, x);
      }
      cosine_sum += 1 - dot / std::sqrt(na * nb);
    }
  EXPECT_NEAR(feature_consistency_loss(a, b).item<double>(), cosine_sum / 6, 1e-5);
}

// L_photo + lambda_2 L_s of the rendered left view for a disparity map, with the recipes' default
// scale of D (1 / the width) or another.
double self_supervised_loss(const torch::Tensor& left, const torch::Tensor& right,
                            const torch::Tensor& disparity, double scale = 0.0) {
  if (scale == 0.0) scale = 1.0 / static_cast<double>(left.size(3));
  return photometric_loss(left, right, disparity).item<double>() +
         10.0 * smoothness_loss(disparity, left, scale).item<double>();
}

torch::Tensor unit_image(const cv::Mat& rgb8) {
  cv::Mat unit;
  rgb8.convertTo(unit, CV_32FC3, 1.0 / 255.0);
  return torch::from_blob(unit.ptr<float>(), {1, unit.rows, unit.cols, 3})
      .permute({0, 3, 1, 2})
      .clone();
}

TEST(LossKnownAnswers, TheGroundTruthScoresFarBelowEveryConstantMapOnAStreetScene) {
  data::StreetSceneOptions options;
  options.width = 640;
  options.height = 192;
  for (int frame_index : {0, 1, 2}) {
    const data::StreetSceneFrame frame = data::render_street_scene(options, frame_index);
    const torch::Tensor left = unit_image(frame.left), right = unit_image(frame.right);
    cv::Mat1f truth = frame.disparity.clone();
    cv::patchNaNs(truth, 0.0);  // the sky: at infinity
    const torch::Tensor disparity =
        torch::from_blob(truth.ptr<float>(), {1, 1, truth.rows, truth.cols}).clone();
    const double at_truth = self_supervised_loss(left, right, disparity);
    double best_constant = 1e9;
    for (const double value : {0.0, 1.0, 2.0, 4.0, 8.0, 12.0, 16.0, 24.0, 32.0, 48.0})
      best_constant = std::min(
          best_constant, self_supervised_loss(left, right, torch::full_like(disparity, value)));
    EXPECT_LT(at_truth, 0.6 * best_constant) << "frame " << frame_index << ": ground truth "
                                             << at_truth << ", best constant " << best_constant;
    // With D / 20 (the released code's scale) the slope of the road alone costs as much as the
    // photometric term gains: the margin all but goes, and fine-tunes flatten their maps.
    double best_constant_d20 = 1e9;
    for (const double value : {0.0, 2.0, 8.0, 16.0})
      best_constant_d20 =
          std::min(best_constant_d20,
                   self_supervised_loss(left, right, torch::full_like(disparity, value), 0.05));
    EXPECT_GT(self_supervised_loss(left, right, disparity, 0.05), 0.6 * best_constant_d20);
  }
}

}  // namespace
}  // namespace rose::train
