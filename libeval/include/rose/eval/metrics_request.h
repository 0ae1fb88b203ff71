#pragma once

// What `rose-bench metrics` is asked, declared once as an option table (rose/core/option_table.h):
// the command's flags and docs/benchmark.md's table come from it, and score() does what it asks.

#include <optional>
#include <string>

#include "rose/core/option_table.h"
#include "rose/eval/disparity_scoring.h"

namespace rose::eval {

struct MetricsRequest {
  std::string ground_truth, prediction;  // disparity files: PNG x scale, PFM or NPY
  std::optional<double> max_disp;
  double ground_truth_scale = 256.0;  // of a 16-bit PNG: the value of 1 px
  double prediction_scale = 256.0;
  bool no_interpolate = false;
  bool json = false;

  ScoringOptions scoring() const;
  // The prediction scored against the ground truth. Throws core::FileError naming the file that
  // cannot be read, or the prediction where it does not fit the ground truth.
  SampleScore score() const;
};
const core::OptionTable<MetricsRequest>& metrics_request_options();

}  // namespace rose::eval
