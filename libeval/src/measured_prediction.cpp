#include <chrono>

#include "process_memory.h"
#include "rose/eval/predictor.h"

namespace rose::eval {

MeasuredPrediction predict_measured(Predictor& predictor, const PredictionInput& input) {
  reset_peak_resident_memory();
  MeasuredPrediction measured;
  const auto start = std::chrono::steady_clock::now();
  measured.prediction = predictor.predict(input);
  measured.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  measured.peak_memory_bytes =
      predictor.peak_device_memory().value_or(peak_resident_memory_bytes());
  return measured;
}

}  // namespace rose::eval
