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
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rose/catalog/error_counts.h"

namespace rose::eval {

inline constexpr double kD1AbsoluteThreshold = 3.0;
inline constexpr double kD1RelativeThreshold = 0.05;
// What the devkit's interpolation leaves in a pixel it cannot fill.
inline constexpr float kUnfilledDisparity = -1.0f;

// The counts scoring fills are the catalog's records (catalog/error_counts.h), named here as the
// scoring's own.
using catalog::ErrorCounts;
using catalog::kErrorThresholds;
using catalog::kRegionCount;
using catalog::Region;
using catalog::region_from_name;
using catalog::region_name;
using catalog::SampleScore;
using catalog::Scope;
using catalog::scope_name;
using catalog::ScoringOptions;

struct GroundTruth {
  cv::Mat1f disparity;      // every pixel with GT, NaN = none (required)
  cv::Mat1f disparity_noc;  // optional: non-occluded GT
  cv::Mat1b noc_mask;       // optional: 255 = not occluded (used when disparity_noc is empty)
  cv::Mat1b object_map;     // optional: > 0 = foreground
};

// Throws std::invalid_argument when a map's size differs from the GT's (the caller names files).
SampleScore score_disparity(const GroundTruth& truth, const cv::Mat1f& prediction,
                            const ScoringOptions& options = {});

}  // namespace rose::eval
