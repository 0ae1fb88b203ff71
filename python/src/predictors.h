#pragma once

// A predictor of predictor_registry.h as Python holds it (rose_stereo.Predictor), with its spec,
// so that a benchmark run from Python records it as rose-bench run records the same spec.

#include <memory>
#include <mutex>
#include <string>

#include "rose/eval/predictor.h"

namespace rose::python {

struct SpecPredictor {
  std::string spec;
  std::unique_ptr<eval::Predictor> predictor;
  // Keeps a predictor that is not thread-safe to one call at a time while Python threads call it
  // without the GIL.
  std::mutex busy;

  // predict() without the GIL.
  eval::Prediction predict(const eval::PredictionInput& input);
};

}  // namespace rose::python
