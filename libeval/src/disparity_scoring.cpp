#include "rose/eval/disparity_scoring.h"

#include <cmath>
#include <stdexcept>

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

PixelError classify(double error, double truth) {
  PixelError pixel;
  pixel.error = error;
  for (const double threshold : kErrorThresholds) pixel.thresholds_exceeded += error > threshold;
  pixel.d1 = error > kD1AbsoluteThreshold && error > kD1RelativeThreshold * std::abs(truth);
  return pixel;
}

// Counts of one (scope, region) while scanning, as a histogram over "thresholds exceeded": the
// hot loop of every benchmark, so adding a pixel is four additions.
struct Accumulator {
  std::int64_t valid = 0;
  double abs_error_sum = 0.0;
  std::array<std::int64_t, kErrorThresholds.size() + 1> histogram{};
  std::int64_t d1 = 0;

  void add(const PixelError& pixel) {
    ++valid;
    abs_error_sum += pixel.error;
    ++histogram[static_cast<std::size_t>(pixel.thresholds_exceeded)];
    d1 += pixel.d1;
  }

  ErrorCounts counts() const {
    ErrorCounts result;
    result.valid = valid;
    result.abs_error_sum = abs_error_sum;
    // e > threshold i  <=>  more than i thresholds exceeded.
    for (std::size_t i = 0; i < result.over.size(); ++i)
      for (std::size_t bin = i + 1; bin < histogram.size(); ++bin) result.over[i] += histogram[bin];
    result.d1 = d1;
    return result;
  }
};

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
  const double max_disparity = options.max_disparity.value_or(INFINITY);
  // Ground truth counts where it is a positive finite disparity below the cap: the devkit takes
  // d <= 0 as "no ground truth" (float maps can hold 0 or negative values for unknown).
  const auto scored = [max_disparity](float value) {
    return std::isfinite(value) && value > 0.0f && value < max_disparity;
  };

  // [scope][region]; interpolation never changes a predicted pixel, so a predicted pixel's error
  // is the same in both scopes and is computed once.
  std::array<std::array<Accumulator, kRegionCount>, 2> sums{};
  constexpr int kFilled = static_cast<int>(Scope::kFilled);
  constexpr int kEst = static_cast<int>(Scope::kEst);
  const bool interpolate = options.interpolate;
  const auto add_to = [&sums, interpolate](Region region, const PixelError& pixel, bool predicted) {
    const int r = static_cast<int>(region);
    if (interpolate) sums[kFilled][r].add(pixel);
    if (predicted) sums[kEst][r].add(pixel);
  };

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
      if (!predicted && !interpolate) {
        if (in_all) ++score.ground_truth_pixels;
        continue;
      }
      const float value = predicted
                              ? predicted_row[x]
                              : (std::isfinite(filled_row[x]) ? filled_row[x] : kUnfilledDisparity);
      const bool foreground = object_row && object_row[x] > 0;
      PixelError pixel;
      if (in_all) {
        ++score.ground_truth_pixels;
        score.predicted_pixels += predicted;
        pixel = classify(std::abs(static_cast<double>(value) - gt_row[x]), gt_row[x]);
        add_to(Region::kAll, pixel, predicted);
        if (has_noc && !in_noc) add_to(Region::kOcc, pixel, predicted);
        if (object_row)
          add_to(foreground ? Region::kForeground : Region::kBackground, pixel, predicted);
      }
      if (in_noc) {
        // A separate noc map is scored against its own values, as the devkit scores its file
        // (they are the same values wherever both maps have one).
        const float truth_value = noc_row ? noc_row[x] : gt_row[x];
        if (!in_all || truth_value != gt_row[x])
          pixel = classify(std::abs(static_cast<double>(value) - truth_value), truth_value);
        add_to(Region::kNoc, pixel, predicted);
        if (object_row)
          add_to(foreground ? Region::kNocForeground : Region::kNocBackground, pixel, predicted);
      }
    }
  }

  for (const Scope scope : {Scope::kFilled, Scope::kEst}) {
    if (scope == Scope::kFilled && !interpolate) continue;
    const auto& scope_sums = sums[static_cast<int>(scope)];
    const auto keep = [&](Region region) {
      score.at(scope, region) = scope_sums[static_cast<int>(region)].counts();
    };
    keep(Region::kAll);
    if (has_noc) {
      keep(Region::kNoc);
      keep(Region::kOcc);
    }
    if (has_objects) {
      keep(Region::kForeground);
      keep(Region::kBackground);
    }
    if (has_noc && has_objects) {
      keep(Region::kNocForeground);
      keep(Region::kNocBackground);
    }
  }
  return score;
}

}  // namespace rose::eval
