#pragma once

// A Predictor gives a disparity map for a stereo pair; predictor_registry.h makes one from a spec
// string (sgbm, dir:PATH, torchscript:FILE.pt, raft-stereo:FILE, rose:FILE).

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "rose/data/calibration.h"
#include "rose/data/training_exposure.h"

namespace rose::eval {

struct PredictionInput {
  cv::Mat left;  // RGB, 8-bit (image_io.h); empty when the predictor needs no images
  cv::Mat right;
  cv::Size size;           // the pair's size, always set
  std::string image_path;  // the left image, relative to its root ('/' separators)
  data::Calibration calibration;
};

struct Prediction {
  cv::Mat1f disparity;  // pixels, NaN = no prediction
  std::string source;   // the file it came from, when it came from a file
};

class Predictor {
 public:
  virtual ~Predictor() = default;

  // What the catalog records: an id ("sgbm") and a version that changes with anything that
  // changes the output (parameters, library version, the model file's hash).
  virtual std::string id() const = 0;
  virtual std::string version() const = 0;
  // The hash of the weights it runs (model::weights_hash), what ties a benchmark to the training
  // checkpoint it scored; empty for a predictor without weights of its own.
  virtual std::string weights_hash() const { return {}; }

  // Whether predict() reads input.left / input.right (a dir: predictor does not, so a run skips
  // decoding the images).
  virtual bool needs_images() const { return true; }
  // Whether predict() may run on several threads at once.
  virtual bool thread_safe() const { return true; }
  // Where predict() computes, as a run records it with its machine: "cpu", or a network's torch
  // device ("cuda:0").
  virtual std::string compute_device() const { return "cpu"; }

  // Throws FileError (or another exception with a clear message) when it cannot predict.
  virtual Prediction predict(const PredictionInput& input) = 0;

  // Peak device memory in bytes when the predictor can measure it (a GPU allocator); otherwise
  // the run records the process's peak resident memory.
  virtual std::optional<std::int64_t> peak_device_memory() const { return std::nullopt; }
  // What the predictor's weights were trained on, where their file records it (a rose-train
  // checkpoint); empty when nothing is known. A benchmark refuses to score those samples unless
  // asked to (benchmark_run.h).
  virtual const data::TrainingExposure& training_exposure() const;
};

struct PredictorOptions {
  std::map<std::string, std::string> parameters;  // --param key=value
  std::optional<double> max_disparity;  // the run's --max-disp, a hint for the search range
  std::string device = "auto";          // cpu, cuda, auto (neural predictors)
  double forward_limit_s = 600.0;  // torchscript: a forward that runs longer fails its pair, and
                                   // the file is not run again (it is a program; 0: no limit)
};

// One predict() call with its wall time and the peak memory measured as a run measures it (the
// predictor's device memory when it reports one, else the process's peak resident size).
struct MeasuredPrediction {
  Prediction prediction;
  double seconds = 0.0;
  std::int64_t peak_memory_bytes = 0;
};
MeasuredPrediction predict_measured(Predictor& predictor, const PredictionInput& input);

}  // namespace rose::eval
