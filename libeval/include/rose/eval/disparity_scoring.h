#pragma once

// Scoring one predicted disparity map against its ground truth, as the KITTI devkit does.
//
// The result is raw counts per region (how many GT pixels, the sum of |error|, how many exceed
// each threshold, the D1 count), never ratios, so that any aggregation over a split (mean of
// per-image values or pixel-weighted) can be made later from what the catalog stores.
//
// Definitions (REFERENCE.md §2), e = |d_pred - d_gt| over pixels with valid GT:
//   bad-t: e > t (strict) for t in kErrorThresholds;
//   D1:    e > 3 and e > 0.05 |d_gt| (both strict).
// Missing predictions (NaN) are first filled by the devkit's background interpolation; a pixel
// that interpolation cannot fill (every pixel of an all-invalid prediction, or rows with no valid
// pixel between valid rows) is scored as the devkit scores it: as disparity -1.
// Scope "est" repeats the counts over the pixels the prediction itself covered.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace rose::eval {

inline constexpr std::array<double, 6> kErrorThresholds = {0.5, 1.0, 2.0, 3.0, 4.0, 5.0};
inline constexpr double kD1AbsoluteThreshold = 3.0;
inline constexpr double kD1RelativeThreshold = 0.05;
// What the devkit's interpolation leaves in a pixel it cannot fill.
inline constexpr float kUnfilledDisparity = -1.0f;

struct ErrorCounts {
  std::int64_t valid = 0;          // GT pixels scored
  double abs_error_sum = 0.0;      // sum of |error| in pixels
  std::array<std::int64_t, kErrorThresholds.size()> over{};  // e > kErrorThresholds[i]
  std::int64_t d1 = 0;

  ErrorCounts& operator+=(const ErrorCounts& other);
};

// Regions a sample can be scored on. "all" is every pixel with GT (KITTI's "occ" ground truth);
// "noc" the non-occluded ones (a separate noc map as in KITTI, or a noc mask as in Middlebury);
// "occ" the occluded ones (all minus noc); "fg"/"bg" split by KITTI 2015's object map (> 0 is a
// foreground object), over all pixels and over noc pixels.
enum class Region { kAll, kNoc, kOcc, kForeground, kBackground, kNocForeground, kNocBackground };
inline constexpr int kRegionCount = 7;
const char* region_name(Region region);  // "all", "noc", "occ", "fg", "bg", "noc-fg", "noc-bg"
std::optional<Region> region_from_name(const std::string& name);

enum class Scope { kFilled, kEst };      // after hole filling / only predicted pixels
const char* scope_name(Scope scope);      // "filled", "est"

struct GroundTruth {
  cv::Mat1f disparity;      // every pixel with GT, NaN = none (required)
  cv::Mat1f disparity_noc;  // optional: non-occluded GT
  cv::Mat1b noc_mask;       // optional: 255 = not occluded (used when disparity_noc is empty)
  cv::Mat1b object_map;     // optional: > 0 = foreground
};

struct ScoringOptions {
  std::optional<double> max_disparity;  // GT >= this is not scored
  bool interpolate = true;              // false: only predicted pixels count (scope est only)
};

struct SampleScore {
  // Indexed [scope][region]; a region the ground truth cannot define stays absent, and so does
  // the whole "filled" scope when scoring without interpolation.
  std::array<std::array<std::optional<ErrorCounts>, kRegionCount>, 2> counts;
  std::int64_t ground_truth_pixels = 0;  // region "all"
  std::int64_t predicted_pixels = 0;     // of those, the ones the prediction covered

  const std::optional<ErrorCounts>& at(Scope scope, Region region) const {
    return counts[static_cast<int>(scope)][static_cast<int>(region)];
  }
  std::optional<ErrorCounts>& at(Scope scope, Region region) {
    return counts[static_cast<int>(scope)][static_cast<int>(region)];
  }
};

// Throws std::invalid_argument when a map's size differs from the GT's (the caller names files).
SampleScore score_disparity(const GroundTruth& truth, const cv::Mat1f& prediction,
                            const ScoringOptions& options = {});

}  // namespace rose::eval
