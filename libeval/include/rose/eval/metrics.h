#pragma once

// Metric values from raw error counts, for one image or aggregated over a split.
//
// Names (as `rose-bench metrics`, results.csv and results.json spell them): epe (pixels), bad0.5,
// bad1, bad2, bad3, bad4, bad5 and d1 (percent of scored pixels), density (percent of GT pixels
// the prediction covered) and valid (GT pixels scored).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rose/eval/disparity_scoring.h"

namespace rose::eval {

// The error metrics, in table order; "density" and "valid" are reported beside them.
const std::vector<std::string>& error_metric_names();  // epe, bad0.5, ..., bad5, d1

struct Metrics {
  double epe = 0.0;
  std::array<double, kErrorThresholds.size()> bad{};  // percent
  double d1 = 0.0;                                    // percent
  std::int64_t valid = 0;

  // By name: one of error_metric_names(); throws std::out_of_range otherwise.
  double value(const std::string& name) const;
};

// NaN-valued metrics when counts.valid == 0.
Metrics metrics_of(const ErrorCounts& counts);

enum class Aggregation {
  kImageMean,      // mean over images of each image's value (RoSe, OpenStereo, KITTI 2012)
  kPixelWeighted,  // counts summed over images, then divided (the KITTI 2015 devkit)
};
const char* aggregation_name(Aggregation aggregation);  // "image-mean", "pixel-weighted"
std::optional<Aggregation> aggregation_from_name(const std::string& name);

// Images with no scored pixel are left out of an image mean (they have no value to average).
Metrics aggregate(const std::vector<ErrorCounts>& images, Aggregation aggregation);

// Density in percent, aggregated the same way: ground_truth / predicted pixels per image.
struct Coverage {
  std::int64_t ground_truth_pixels = 0;
  std::int64_t predicted_pixels = 0;
};
double aggregate_density(const std::vector<Coverage>& images, Aggregation aggregation);

}  // namespace rose::eval
