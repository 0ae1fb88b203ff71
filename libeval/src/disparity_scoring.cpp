#include "rose/eval/disparity_scoring.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "rose/data/disparity_interpolation.h"

namespace rose::eval {

namespace {

// One pixel's error, classified once: how many thresholds it exceeds (they are ascending, so
// that number says which ones) and whether it is a D1 outlier.
struct PixelError {
  double error = 0.0;
  int thresholds_exceeded = 0;
  bool d1 = false;
};

// Unrolled by the index sequence: as a loop over the thresholds' array (which GCC keeps at -O2)
// this was a third of the scoring loop.
template <std::size_t... kIndex>
int thresholds_exceeded(double error, std::index_sequence<kIndex...>) {
  return (0 + ... + static_cast<int>(error > kErrorThresholds[kIndex]));
}

PixelError classify(float value, float truth) {
  PixelError pixel;
  const double error = std::abs(static_cast<double>(value) - truth);
  pixel.error = error;
  pixel.thresholds_exceeded =
      thresholds_exceeded(error, std::make_index_sequence<kErrorThresholds.size()>{});
  pixel.d1 = error > kD1AbsoluteThreshold && error > kD1RelativeThreshold * std::abs(truth);
  return pixel;
}

// Counts of one cell of pixels while scanning, as a histogram over (thresholds exceeded, D1
// outlier): the hot loop of every benchmark, so adding a pixel is two additions.
struct Accumulator {
  double abs_error_sum = 0.0;
  std::array<std::int64_t, 2 * (kErrorThresholds.size() + 1)> histogram{};

  void add(const PixelError& pixel) {
    abs_error_sum += pixel.error;
    ++histogram[2 * static_cast<std::size_t>(pixel.thresholds_exceeded) + pixel.d1];
  }

  void merge(const Accumulator& other) {
    abs_error_sum += other.abs_error_sum;
    for (std::size_t bin = 0; bin < histogram.size(); ++bin) histogram[bin] += other.histogram[bin];
  }

  ErrorCounts counts() const {
    ErrorCounts result;
    result.abs_error_sum = abs_error_sum;
    for (std::size_t bin = 0; bin < histogram.size(); ++bin) {
      const std::size_t exceeded = bin / 2;
      result.valid += histogram[bin];
      result.d1 += bin % 2 == 1 ? histogram[bin] : 0;
      // e > threshold i  <=>  more than i thresholds exceeded.
      for (std::size_t i = 0; i < exceeded; ++i) result.over[i] += histogram[bin];
    }
    return result;
  }
};

// The float f for which v < f holds exactly where v < bound does, for every float v: a bound
// between two floats takes the upper one.
float exclusive_float_bound(double bound) {
  const auto nearest = static_cast<float>(bound);
  return static_cast<double>(nearest) < bound ? std::nextafter(nearest, INFINITY) : nearest;
}

void require_same_size(const cv::Mat& map, const cv::Mat& truth, const char* what) {
  if (map.empty() || map.size() == truth.size()) return;
  throw std::invalid_argument(std::string(what) + " is " + std::to_string(map.cols) + "x" +
                              std::to_string(map.rows) + " but the ground truth is " +
                              std::to_string(truth.cols) + "x" + std::to_string(truth.rows));
}

}  // namespace

SampleScore score_disparity(const GroundTruth& truth, const cv::Mat1f& prediction,
                            const ScoringOptions& options) {
  const cv::Mat1f& gt = truth.disparity;
  if (gt.empty()) throw std::invalid_argument("the sample has no ground-truth disparity");
  require_same_size(prediction, gt, "the prediction");
  if (prediction.empty()) throw std::invalid_argument("the prediction is empty");
  require_same_size(truth.disparity_noc, gt, "the non-occluded ground truth");
  require_same_size(truth.noc_mask, gt, "the non-occlusion mask");
  require_same_size(truth.object_map, gt, "the object map");

  // One buffer per thread, reused: a fresh map per pair would cost page faults on every pair.
  thread_local cv::Mat1f filled;
  if (options.interpolate) {
    prediction.copyTo(filled);
    data::interpolate_background(filled);
  }
  SampleScore score;

  const bool has_noc = !truth.disparity_noc.empty() || !truth.noc_mask.empty();
  const bool has_objects = !truth.object_map.empty();
  // Ground truth counts where it is a positive finite disparity below the cap: the devkit takes
  // d <= 0 as "no ground truth" (float maps can hold 0 or negative values for unknown). Two float
  // comparisons say it: NaN and infinities fail one of them.
  const float cap = exclusive_float_bound(options.max_disparity.value_or(INFINITY));
  const auto scored = [cap](float value) { return value > 0.0f && value < cap; };
  const bool interpolate = options.interpolate;

  // Each scored pixel is counted once, in the cell of what it is: whether it was predicted, and
  // which regions take it (kAllFamily: all, occ, fg, bg; kNocFamily: noc and its fg, bg). The
  // regions' counts are sums of cells, formed once per pair: adding a pixel to every region and
  // scope it belongs to, up to a dozen accumulators, made this loop the benchmark's slowest part.
  // A pixel is counted twice only where a separate noc map holds another value than the map of
  // all pixels, once against each.
  constexpr unsigned kAllFamily = 1, kNocFamily = 2, kOccluded = 4, kForeground = 8;
  std::array<std::array<Accumulator, 16>, 2> cells{};  // [predicted][family and kind bits]
  std::int64_t ground_truth_pixels = 0, predicted_pixels = 0;
  for (int y = 0; y < gt.rows; ++y) {
    const float* gt_row = gt[y];
    const float* noc_row = truth.disparity_noc.empty() ? nullptr : truth.disparity_noc[y];
    const std::uint8_t* mask_row = truth.noc_mask.empty() ? nullptr : truth.noc_mask[y];
    const std::uint8_t* object_row = has_objects ? truth.object_map[y] : nullptr;
    const float* predicted_row = prediction[y];
    const float* filled_row = interpolate ? filled[y] : nullptr;
    for (int x = 0; x < gt.cols; ++x) {
      const bool in_all = scored(gt_row[x]);
      const bool in_noc = noc_row ? scored(noc_row[x]) : (mask_row && in_all && mask_row[x] == 255);
      if (!in_all && !in_noc) continue;
      const bool predicted = std::isfinite(predicted_row[x]);
      ground_truth_pixels += in_all;
      if (!predicted && !interpolate) continue;
      predicted_pixels += in_all && predicted;
      const float value = predicted
                              ? predicted_row[x]
                              : (std::isfinite(filled_row[x]) ? filled_row[x] : kUnfilledDisparity);
      const unsigned kind = object_row && object_row[x] > 0 ? kForeground : 0;
      std::array<Accumulator, 16>& cell = cells[predicted];
      // A separate noc map is scored against its own values, as the devkit scores its file
      // (they are the same values wherever both maps have one).
      const float noc_truth = noc_row ? noc_row[x] : gt_row[x];
      if (in_all && in_noc && noc_truth == gt_row[x]) {
        cell[kAllFamily | kNocFamily | kind].add(classify(value, gt_row[x]));
        continue;
      }
      if (in_all)
        cell[kAllFamily | (has_noc && !in_noc ? kOccluded : 0) | kind].add(
            classify(value, gt_row[x]));
      if (in_noc) cell[kNocFamily | kind].add(classify(value, noc_truth));
    }
  }
  score.ground_truth_pixels = ground_truth_pixels;
  score.predicted_pixels = predicted_pixels;

  for (const Scope scope : {Scope::kFilled, Scope::kEst}) {
    if (scope == Scope::kFilled && !interpolate) continue;
    // The sum of the cells whose bits include `required` and, of `either`, exactly `value`.
    const auto region = [&](unsigned required, unsigned either = 0, unsigned value = 0) {
      Accumulator sum;
      for (int predicted = scope == Scope::kEst ? 1 : 0; predicted < 2; ++predicted)
        for (unsigned bits = 0; bits < 16; ++bits)
          if ((bits & required) == required && (bits & either) == value)
            sum.merge(cells[predicted][bits]);
      return sum.counts();
    };
    score.at(scope, Region::kAll) = region(kAllFamily);
    if (has_noc) {
      score.at(scope, Region::kNoc) = region(kNocFamily);
      score.at(scope, Region::kOcc) = region(kAllFamily | kOccluded);
    }
    if (has_objects) {
      score.at(scope, Region::kForeground) = region(kAllFamily | kForeground);
      score.at(scope, Region::kBackground) = region(kAllFamily, kForeground, 0);
    }
    if (has_noc && has_objects) {
      score.at(scope, Region::kNocForeground) = region(kNocFamily | kForeground);
      score.at(scope, Region::kNocBackground) = region(kNocFamily, kForeground, 0);
    }
  }
  return score;
}

}  // namespace rose::eval
