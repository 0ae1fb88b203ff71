#include "rose/eval/disparity_scoring.h"

#include <cmath>
#include <stdexcept>

#include "rose/data/disparity_interpolation.h"

namespace rose::eval {

namespace {

constexpr const char* kRegionNames[kRegionCount] = {"all", "noc", "occ", "fg", "bg", "noc-fg",
                                                    "noc-bg"};

// One pixel's error, classified once and then added to each region it belongs to.
struct PixelError {
  double error = 0.0;
  std::array<bool, kErrorThresholds.size()> over{};
  bool d1 = false;
};

PixelError classify(float truth, float predicted) {
  PixelError pixel;
  pixel.error = std::abs(static_cast<double>(predicted) - static_cast<double>(truth));
  for (std::size_t i = 0; i < kErrorThresholds.size(); ++i)
    pixel.over[i] = pixel.error > kErrorThresholds[i];
  pixel.d1 = pixel.error > kD1AbsoluteThreshold &&
             pixel.error > kD1RelativeThreshold * std::abs(static_cast<double>(truth));
  return pixel;
}

void add(ErrorCounts& counts, const PixelError& pixel) {
  ++counts.valid;
  counts.abs_error_sum += pixel.error;
  for (std::size_t i = 0; i < pixel.over.size(); ++i) counts.over[i] += pixel.over[i];
  counts.d1 += pixel.d1;
}

void require_same_size(const cv::Mat& map, const cv::Mat& truth, const char* what) {
  if (map.empty() || map.size() == truth.size()) return;
  throw std::invalid_argument(std::string(what) + " is " + std::to_string(map.cols) + "x" +
                              std::to_string(map.rows) + " but the ground truth is " +
                              std::to_string(truth.cols) + "x" + std::to_string(truth.rows));
}

}  // namespace

ErrorCounts& ErrorCounts::operator+=(const ErrorCounts& other) {
  valid += other.valid;
  abs_error_sum += other.abs_error_sum;
  for (std::size_t i = 0; i < over.size(); ++i) over[i] += other.over[i];
  d1 += other.d1;
  return *this;
}

const char* region_name(Region region) { return kRegionNames[static_cast<int>(region)]; }

std::optional<Region> region_from_name(const std::string& name) {
  for (int i = 0; i < kRegionCount; ++i)
    if (name == kRegionNames[i]) return static_cast<Region>(i);
  return std::nullopt;
}

const char* scope_name(Scope scope) { return scope == Scope::kFilled ? "filled" : "est"; }

SampleScore score_disparity(const GroundTruth& truth, const cv::Mat1f& prediction,
                            const ScoringOptions& options) {
  const cv::Mat1f& gt = truth.disparity;
  if (gt.empty()) throw std::invalid_argument("the sample has no ground-truth disparity");
  require_same_size(prediction, gt, "the prediction");
  if (prediction.empty()) throw std::invalid_argument("the prediction is empty");
  require_same_size(truth.disparity_noc, gt, "the non-occluded ground truth");
  require_same_size(truth.noc_mask, gt, "the non-occlusion mask");
  require_same_size(truth.object_map, gt, "the object map");

  cv::Mat1f filled;
  if (options.interpolate) {
    filled = prediction.clone();
    data::interpolate_background(filled);
  }

  const bool has_noc = !truth.disparity_noc.empty() || !truth.noc_mask.empty();
  const bool has_objects = !truth.object_map.empty();
  SampleScore score;
  for (const Scope scope : {Scope::kFilled, Scope::kEst}) {
    if (scope == Scope::kFilled && !options.interpolate) continue;
    score.at(scope, Region::kAll).emplace();
    if (has_noc) {
      score.at(scope, Region::kNoc).emplace();
      score.at(scope, Region::kOcc).emplace();
    }
    if (has_objects) {
      score.at(scope, Region::kForeground).emplace();
      score.at(scope, Region::kBackground).emplace();
    }
    if (has_noc && has_objects) {
      score.at(scope, Region::kNocForeground).emplace();
      score.at(scope, Region::kNocBackground).emplace();
    }
  }

  const double max_disparity = options.max_disparity.value_or(INFINITY);
  const auto scored = [max_disparity](float value) {
    return std::isfinite(value) && value < max_disparity;
  };
  // Adds one pixel's error to a region in both scopes.
  const auto add_to = [&score](Region region, const std::optional<PixelError>& filled_error,
                               const std::optional<PixelError>& est_error) {
    if (filled_error) add(*score.at(Scope::kFilled, region), *filled_error);
    if (est_error) add(*score.at(Scope::kEst, region), *est_error);
  };

  for (int y = 0; y < gt.rows; ++y) {
    const float* gt_row = gt[y];
    const float* noc_row = truth.disparity_noc.empty() ? nullptr : truth.disparity_noc[y];
    const std::uint8_t* mask_row = truth.noc_mask.empty() ? nullptr : truth.noc_mask[y];
    const std::uint8_t* object_row = has_objects ? truth.object_map[y] : nullptr;
    const float* predicted_row = prediction[y];
    const float* filled_row = options.interpolate ? filled[y] : nullptr;
    for (int x = 0; x < gt.cols; ++x) {
      const bool in_all = scored(gt_row[x]);
      const bool in_noc = noc_row ? scored(noc_row[x]) : (mask_row && in_all && mask_row[x] == 255);
      if (!in_all && !in_noc) continue;
      const bool predicted = std::isfinite(predicted_row[x]);
      const float filled_value =
          filled_row ? (std::isfinite(filled_row[x]) ? filled_row[x] : kUnfilledDisparity) : 0.0f;
      const auto errors_against = [&](float truth_value) {
        std::pair<std::optional<PixelError>, std::optional<PixelError>> errors;
        if (filled_row) errors.first = classify(truth_value, filled_value);
        if (predicted) errors.second = classify(truth_value, predicted_row[x]);
        return errors;
      };
      const bool foreground = object_row && object_row[x] > 0;
      if (in_all) {
        ++score.ground_truth_pixels;
        score.predicted_pixels += predicted;
        const auto [filled_error, est_error] = errors_against(gt_row[x]);
        add_to(Region::kAll, filled_error, est_error);
        if (has_noc && !in_noc) add_to(Region::kOcc, filled_error, est_error);
        if (object_row)
          add_to(foreground ? Region::kForeground : Region::kBackground, filled_error, est_error);
      }
      if (in_noc) {
        // A separate noc map is scored against its own values, as the devkit scores its file.
        const auto [filled_error, est_error] = errors_against(noc_row ? noc_row[x] : gt_row[x]);
        add_to(Region::kNoc, filled_error, est_error);
        if (object_row)
          add_to(foreground ? Region::kNocForeground : Region::kNocBackground, filled_error,
                 est_error);
      }
    }
  }
  return score;
}

}  // namespace rose::eval
