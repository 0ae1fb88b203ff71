#include "rose/translate/stereo_consistency.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "rose/translate/photometry.h"

namespace rose::translate {

namespace {

constexpr int kBlock = 8;

// Fewer judged blocks than this are too little of the surface to say anything about the pair (a
// thumbnail in heavy rain, whose streaks and reflections cover nearly every pixel).
constexpr int kFewestBlocks = 16;

// Structure below this fraction of a block's mean light is below a camera's quantisation step
// (camera_model.h: 10 bits) and its noise: when neither view has more, as deep in a thick fog,
// there is nothing a matcher could use, consistent or not.
constexpr double kInvisibleContrast = 1e-3;

struct BlockSums {
  double n = 0.0, left = 0.0, right = 0.0, left2 = 0.0, right2 = 0.0, cross = 0.0;
};

// `mask` without the left pixels that are off the surface in the left view or whose match in the
// right view (either pixel the warp reads) is off the surface there.
cv::Mat1b on_surface(const cv::Mat1b& mask, const cv::Mat1f& ground_truth,
                     const cv::Mat1b& left_off, const cv::Mat1b& right_off) {
  for (const cv::Mat1b* off : {&left_off, &right_off})
    if (!off->empty() && off->size() != mask.size())
      throw std::invalid_argument("score_consistency: an off-surface mask differs in size from "
                                  "the views");
  cv::Mat1b kept = mask.clone();
  for (int v = 0; v < mask.rows; ++v)
    for (int u = 0; u < mask.cols; ++u) {
      if (!kept(v, u)) continue;
      if (!left_off.empty() && left_off(v, u)) {
        kept(v, u) = 0;
        continue;
      }
      if (right_off.empty()) continue;
      const int x0 = static_cast<int>(std::floor(u - static_cast<double>(ground_truth(v, u))));
      const int x1 = std::min(x0 + 1, mask.cols - 1);
      if (right_off(v, x0) || right_off(v, x1)) kept(v, u) = 0;
    }
  return kept;
}

}  // namespace

cv::Mat1b consistency_mask(const cv::Mat1f& ground_truth, const cv::Mat1f& right_dense) {
  cv::Mat1b mask(ground_truth.size(), 0);
  for (int v = 0; v < ground_truth.rows; ++v)
    for (int u = 0; u < ground_truth.cols; ++u) {
      const float d = ground_truth(v, u);
      if (!std::isfinite(d) || d <= 0.0f) continue;
      const double x = u - static_cast<double>(d);
      if (x < 0.0 || x > ground_truth.cols - 1) continue;
      const int xr = static_cast<int>(std::lround(x));
      if (right_dense.empty() || std::abs(right_dense(v, xr) - d) <= 1.0f) mask(v, u) = 255;
    }
  return mask;
}

cv::Mat1f linear_luminance(const cv::Mat& view) {
  cv::Mat3f linear;
  if (view.type() == CV_8UC3)
    linear = srgb_to_linear(view);
  else if (view.type() == CV_32FC3)
    linear = view;
  else
    throw std::invalid_argument("linear_luminance: a view must be 8-bit sRGB or float linear RGB");
  cv::Mat1f luminance;
  cv::transform(linear, luminance, cv::Matx13f(0.2126f, 0.7152f, 0.0722f));  // Rec. 709, RGB
  return luminance;
}

BlockCorrelation correlate_blocks(const cv::Mat1f& left, const cv::Mat1f& right,
                                  const cv::Mat1f& ground_truth, const cv::Mat1b& mask) {
  // The warp reads the right view at x - d for every masked left pixel: all four must agree.
  if (left.size() != right.size() || left.size() != ground_truth.size() ||
      left.size() != mask.size())
    throw std::invalid_argument("correlate_blocks: the views, the ground truth and the mask differ "
                                "in size");
  const int block_rows = (left.rows + kBlock - 1) / kBlock;
  const int block_cols = (left.cols + kBlock - 1) / kBlock;
  std::vector<BlockSums> sums(static_cast<std::size_t>(block_rows) * block_cols);
  for (int v = 0; v < left.rows; ++v) {
    const float* l = left[v];
    const float* r = right[v];
    const float* d = ground_truth[v];
    const std::uint8_t* m = mask[v];
    BlockSums* row = &sums[static_cast<std::size_t>(v / kBlock) * block_cols];
    for (int u = 0; u < left.cols; ++u) {
      if (!m[u]) continue;
      const double x = u - static_cast<double>(d[u]);
      const int x0 = static_cast<int>(std::floor(x));
      const int x1 = std::min(x0 + 1, left.cols - 1);
      const double w = x - x0;
      const double a = l[u];
      const double b = (1.0 - w) * r[x0] + w * r[x1];
      BlockSums& s = row[u / kBlock];
      s.n += 1.0;
      s.left += a;
      s.right += b;
      s.left2 += a * a;
      s.right2 += b * b;
      s.cross += a * b;
    }
  }
  BlockCorrelation blocks{cv::Mat1d(block_rows, block_cols, 0.0),
                          cv::Mat1d(block_rows, block_cols, 0.0),
                          cv::Mat1b(block_rows, block_cols, std::uint8_t{0})};
  for (int i = 0; i < block_rows; ++i)
    for (int j = 0; j < block_cols; ++j) {
      const BlockSums& s = sums[static_cast<std::size_t>(i) * block_cols + j];
      const int height = std::min(kBlock, left.rows - i * kBlock);
      const int width = std::min(kBlock, left.cols - j * kBlock);
      if (2.0 * s.n < height * width) continue;
      const double mean_l = s.left / s.n, mean_r = s.right / s.n;
      const double var_l = std::max(0.0, s.left2 / s.n - mean_l * mean_l);
      const double var_r = std::max(0.0, s.right2 / s.n - mean_r * mean_r);
      const double covariance = s.cross / s.n - mean_l * mean_r;
      if (std::sqrt(var_l) <= kInvisibleContrast * std::abs(mean_l) &&
          std::sqrt(var_r) <= kInvisibleContrast * std::abs(mean_r))
        continue;
      blocks.judged(i, j) = 255;
      blocks.contrast(i, j) = std::sqrt(std::sqrt(var_l * var_r));
      // A view without any variation has lost the structure the other still shows.
      const double deviations = std::sqrt(var_l * var_r);
      blocks.correlation(i, j) = deviations > 0.0 ? covariance / deviations : 0.0;
    }
  return blocks;
}

double weighted_mismatch(const BlockCorrelation& blocks, const cv::Mat1d& weights) {
  if (weights.size() != blocks.correlation.size())
    throw std::invalid_argument("weighted_mismatch: the weights differ in size from the blocks");
  double sum = 0.0, total = 0.0;
  int judged = 0;
  for (int i = 0; i < weights.rows; ++i)
    for (int j = 0; j < weights.cols; ++j) {
      if (!blocks.judged(i, j) || weights(i, j) <= 0.0) continue;
      sum += weights(i, j) * (1.0 - blocks.correlation(i, j));
      total += weights(i, j);
      ++judged;
    }
  return judged >= kFewestBlocks ? sum / total : std::numeric_limits<double>::quiet_NaN();
}

ConsistencyReference make_consistency_reference(const StereoScene& clear,
                                                const cv::Mat1f& ground_truth) {
  ConsistencyReference reference;
  reference.ground_truth = ground_truth;
  if (ground_truth.empty()) return reference;
  reference.mask = consistency_mask(ground_truth, clear.right_disparity);
  reference.pixels = static_cast<std::size_t>(cv::countNonZero(reference.mask));
  reference.clear_left = linear_luminance(clear.left);
  reference.clear_right = linear_luminance(clear.right);
  reference.clear =
      correlate_blocks(reference.clear_left, reference.clear_right, ground_truth, reference.mask);
  return reference;
}

ConsistencyScore score_consistency(const ConsistencyReference& reference, const StereoScene& clear,
                                   const TranslatedPair& adverse) {
  ConsistencyScore score;
  cv::Mat difference;
  cv::absdiff(adverse.left, clear.left, difference);
  const cv::Scalar mean = cv::mean(difference);
  score.left_change = (mean[0] + mean[1] + mean[2]) / 3.0;
  if (reference.mask.empty()) {
    score.score = score.pair_score = std::numeric_limits<double>::quiet_NaN();
    return score;
  }
  score.pixels = reference.pixels;
  cv::Mat1b mask = reference.mask;
  BlockCorrelation clear_blocks = reference.clear;
  if (!adverse.left_off_surface.empty() || !adverse.right_off_surface.empty()) {
    mask = on_surface(reference.mask, reference.ground_truth, adverse.left_off_surface,
                      adverse.right_off_surface);
    score.pixels = static_cast<std::size_t>(cv::countNonZero(mask));
    clear_blocks = correlate_blocks(reference.clear_left, reference.clear_right,
                                    reference.ground_truth, mask);
  }
  const cv::Mat1d& weights = clear_blocks.contrast;
  score.clear_mismatch = weighted_mismatch(clear_blocks, weights);
  const double floor = std::max(score.clear_mismatch, kMismatchFloor);
  const auto mismatch = [&](const cv::Mat& left, const cv::Mat& right) {
    return weighted_mismatch(correlate_blocks(linear_luminance(left), linear_luminance(right),
                                              reference.ground_truth, mask),
                             weights);
  };
  const double pair_mismatch = mismatch(adverse.left, adverse.right);
  score.pair_score = pair_mismatch / floor;
  score.adverse_mismatch = adverse.scene_left.empty()
                               ? pair_mismatch
                               : mismatch(adverse.scene_left, adverse.scene_right);
  score.score = score.adverse_mismatch / floor;
  return score;
}

ConsistencyScore score_consistency(const StereoScene& clear, const cv::Mat1f& ground_truth,
                                   const TranslatedPair& adverse) {
  return score_consistency(make_consistency_reference(clear, ground_truth), clear, adverse);
}

}  // namespace rose::translate
