#include "rose/translate/stereo_consistency.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace rose::translate {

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

double warp_error(const cv::Mat& left, const cv::Mat& right, const cv::Mat1f& ground_truth,
                  const cv::Mat1b& mask) {
  // The warp reads the right view at x - d for every masked left pixel: all four must agree.
  if (left.size() != right.size() || left.size() != ground_truth.size() ||
      left.size() != mask.size() || left.type() != CV_8UC3 || right.type() != CV_8UC3)
    throw std::invalid_argument("warp_error: the views, the ground truth and the mask differ in "
                                "size or type");
  double sum = 0.0;
  std::size_t count = 0;
  for (int v = 0; v < left.rows; ++v) {
    const auto* l = left.ptr<cv::Vec3b>(v);
    const auto* r = right.ptr<cv::Vec3b>(v);
    for (int u = 0; u < left.cols; ++u) {
      if (!mask(v, u)) continue;
      const double x = u - static_cast<double>(ground_truth(v, u));
      const int x0 = static_cast<int>(std::floor(x));
      const int x1 = std::min(x0 + 1, left.cols - 1);
      const double w = x - x0;
      for (int c = 0; c < 3; ++c) {
        const double sampled = (1.0 - w) * r[x0][c] + w * r[x1][c];
        sum += std::abs(l[u][c] - sampled);
      }
      ++count;
    }
  }
  return count ? sum / (3.0 * static_cast<double>(count)) : std::numeric_limits<double>::quiet_NaN();
}

namespace {

// Pixel-independent sensor noise is part of a weather (night), not a geometric inconsistency:
// a light blur averages it out while a content shift between the views survives.
cv::Mat smoothed(const cv::Mat& image) {
  cv::Mat out;
  cv::GaussianBlur(image, out, cv::Size(7, 7), 1.5);
  return out;
}

}  // namespace

ConsistencyReference make_consistency_reference(const StereoScene& clear,
                                                const cv::Mat1f& ground_truth) {
  ConsistencyReference reference;
  reference.ground_truth = ground_truth;
  if (ground_truth.empty()) return reference;
  reference.mask = consistency_mask(ground_truth, clear.right_disparity);
  reference.pixels = static_cast<std::size_t>(cv::countNonZero(reference.mask));
  reference.clear_error =
      warp_error(smoothed(clear.left), smoothed(clear.right), ground_truth, reference.mask);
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
  score.clear_error = reference.clear_error;
  cv::Mat1b mask = reference.mask;
  if (!adverse.off_surface.empty()) {
    if (adverse.off_surface.size() != mask.size())
      throw std::invalid_argument("score_consistency: the off-surface mask differs in size");
    mask = reference.mask & (adverse.off_surface == 0);
    score.pixels = static_cast<std::size_t>(cv::countNonZero(mask));
    score.clear_error =
        warp_error(smoothed(clear.left), smoothed(clear.right), reference.ground_truth, mask);
  }
  const double floor = std::max(score.clear_error, 1.0);
  const double pair_error = warp_error(smoothed(adverse.left), smoothed(adverse.right),
                                       reference.ground_truth, mask);
  score.pair_score = pair_error / floor;
  score.adverse_error = adverse.scene_left.empty()
                            ? pair_error
                            : warp_error(smoothed(adverse.scene_left), smoothed(adverse.scene_right),
                                         reference.ground_truth, mask);
  score.score = score.adverse_error / floor;
  return score;
}

ConsistencyScore score_consistency(const StereoScene& clear, const cv::Mat1f& ground_truth,
                                   const TranslatedPair& adverse) {
  return score_consistency(make_consistency_reference(clear, ground_truth), clear, adverse);
}

}  // namespace rose::translate
