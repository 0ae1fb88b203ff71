#pragma once

// What a benchmark stores of each scored pair (the benchmark_counts table, docs/catalog.md): raw
// error counts per region and scope, never ratios, so that any aggregation over a split can be
// made later. libeval's scoring (eval/disparity_scoring.h) fills them; every metric is computed
// from them (eval/metrics.h).

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace rose::catalog {

inline constexpr std::array<double, 6> kErrorThresholds = {0.5, 1.0, 2.0, 3.0, 4.0, 5.0};

struct ErrorCounts {
  std::int64_t valid = 0;                                    // GT pixels scored
  double abs_error_sum = 0.0;                                // sum of |error| in pixels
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

enum class Scope { kFilled, kEst };   // after hole filling / only predicted pixels
const char* scope_name(Scope scope);  // "filled", "est"

// How a benchmark scores its pairs: recorded with it, so a resumed run scores the rest alike.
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

}  // namespace rose::catalog
