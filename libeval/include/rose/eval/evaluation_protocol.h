#pragma once

// How a benchmark scores, beyond the metric definitions: what published stereo rows differ in (a
// 128 or 192 px cap, 16, 24 or 32 iterations, padding to 32 or 64, half or full size), so that a
// report puts side by side only runs scored alike, and says how above its tables. Per-image or
// pooled means are the report's choice (metrics.h) and printed with it.

#include <map>
#include <optional>
#include <string>

namespace rose::eval {

struct RunResults;

struct EvaluationProtocol {
  std::optional<double> max_disparity;  // ground truth at or above is not scored; none: no cap
  std::optional<int> iterations;        // a network predictor's refinement iterations
  std::optional<int> padding;           // ... and the multiple it pads its input to
  std::string resolution;               // the images as scored; "": as indexed

  // "max disparity 128, 24 iterations, padded to a multiple of 64, half-size images"
  std::string describe() const;
};

// Whether two runs were scored alike: the same cap and resolution and, where both ran a network,
// the same iterations and padding (a predictor without them, SGBM, matches any).
bool scored_alike(const EvaluationProtocol& a, const EvaluationProtocol& b);

// Whether `predictor_spec` names one of libmodel's networks (rose:, raft-stereo:), which take the
// iters and pad parameters.
bool is_network_predictor(const std::string& predictor_spec);

// A suite's iterations and padding as a network predictor's parameters, where the command line
// did not give them.
void apply_protocol(const EvaluationProtocol& suite, const std::string& predictor_spec,
                    std::map<std::string, std::string>& parameters);

// What a recorded benchmark was scored under: its cap, its network predictor's iterations and
// padding (given, or the predictors' defaults, 32 and 32; none for other predictors) and its
// suite's resolution.
EvaluationProtocol run_protocol(const RunResults& run);

}  // namespace rose::eval
