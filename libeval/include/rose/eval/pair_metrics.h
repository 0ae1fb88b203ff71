#pragma once

// The metrics of one scored pair as JSON, as `rose-bench metrics --json` prints them: each error
// metric of error_metric_names() (null where it is undefined: no valid pixel), the valid pixels
// and the density, over the scored pixels (holes filled where the scoring interpolated), and
// under "est" the same over the predicted pixels only.

#include <nlohmann/json.hpp>

#include "rose/eval/disparity_scoring.h"

namespace rose::eval {

nlohmann::json pair_metrics_json(const SampleScore& score, const ScoringOptions& scoring);

// The metrics of one scope and region of `score` in the same form (null when the score has none
// there: a region the ground truth cannot define).
nlohmann::json region_metrics_json(const SampleScore& score, Scope scope, Region region);

}  // namespace rose::eval
