#pragma once

// A prediction's score as Python holds it: the counts per scope and region that rose-bench
// computes and a benchmark stores per pair, with the scoring they were made under.

#include "rose/eval/disparity_scoring.h"

namespace rose::python {

struct Score {
  eval::SampleScore score;
  eval::ScoringOptions scoring;
};

}  // namespace rose::python
