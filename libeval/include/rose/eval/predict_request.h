#pragma once

// What `rose-bench predict` is asked, declared once as an option table (rose/core/option_table.h):
// the command's flags and docs/benchmark.md's table come from it.

#include <optional>
#include <string>
#include <vector>

#include "rose/core/option_table.h"
#include "rose/eval/predictor.h"

namespace rose::eval {

struct PredictRequest {
  std::string predictor;  // a spec (predictor_registry.h)
  std::string left, right;
  std::string out;    // .pfm, .npy or .png
  std::string color;  // empty: no coloured picture
  std::optional<double> max_disp;
  std::vector<std::string> params;  // key=value
  double timeout = 600.0;
  std::string device = "auto";
  bool json = false;
  bool force = false;

  // How the predictor is made: its parameters (a text that is not key=value is a UsageError),
  // the search range hint, the device and the forward's limit.
  PredictorOptions predictor_options() const;
};
const core::OptionTable<PredictRequest>& predict_request_options();

}  // namespace rose::eval
