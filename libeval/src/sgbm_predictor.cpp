#include "sgbm_predictor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <stdexcept>

#include "parameter_reader.h"
#include "rose/eval/predictor_parameters.h"

namespace rose::eval {

namespace {

int opencv_mode(const std::string& mode) {
  if (mode == "sgbm") return cv::StereoSGBM::MODE_SGBM;
  if (mode == "hh") return cv::StereoSGBM::MODE_HH;
  if (mode == "hh4") return cv::StereoSGBM::MODE_HH4;
  return cv::StereoSGBM::MODE_SGBM_3WAY;
}

class SgbmPredictor final : public Predictor {
 public:
  explicit SgbmPredictor(SgbmParameters parameters) : parameters_(std::move(parameters)) {}

  std::string id() const override { return "sgbm"; }

  std::string version() const override {
    // The resolved parameters as the table records them: what a resumed benchmark must match.
    nlohmann::json description = sgbm_parameter_options().record(parameters_);
    description["opencv"] = CV_VERSION;
    return description.dump();
  }

  Prediction predict(const PredictionInput& input) override {
    // OpenCV needs the search range inside the image; narrow images get a narrower range.
    const int fitting = 16 * ((input.left.cols - 1) / 16);
    if (fitting < 16) throw std::invalid_argument("sgbm needs images at least 17 pixels wide");
    const int num_disparities = std::min(parameters_.num_disparities, fitting);
    // A matcher per call: creating one is cheap and makes predict() safe on many threads.
    const cv::Ptr<cv::StereoSGBM> matcher = cv::StereoSGBM::create(
        0, num_disparities, parameters_.block_size, parameters_.smoothness_p1(),
        parameters_.smoothness_p2(), parameters_.disp12_max_diff, parameters_.pre_filter_cap,
        parameters_.uniqueness_ratio, parameters_.speckle_window, parameters_.speckle_range,
        opencv_mode(parameters_.mode));
    cv::Mat fixed_point;
    matcher->compute(input.left, input.right, fixed_point);
    Prediction prediction;
    prediction.disparity.create(fixed_point.size());
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    for (int y = 0; y < fixed_point.rows; ++y) {
      const auto* in = fixed_point.ptr<std::int16_t>(y);
      float* out = prediction.disparity[y];
      for (int x = 0; x < fixed_point.cols; ++x)
        out[x] = in[x] < 0 ? kNaN : static_cast<float>(in[x]) / 16.0f;
    }
    return prediction;
  }

 private:
  SgbmParameters parameters_;
};

}  // namespace

std::unique_ptr<Predictor> make_sgbm_predictor(const PredictorOptions& options) {
  ParameterReader read("sgbm", options.parameters);
  SgbmParameters parameters;
  if (options.max_disparity) {
    if (!(*options.max_disparity > 0 && *options.max_disparity <= 1024))
      throw core::UsageError("sgbm: --max-disp " + std::to_string(*options.max_disparity) +
                             " is outside SGBM's search ranges (0, 1024]");
    parameters.num_disparities = 16 * static_cast<int>(std::ceil(*options.max_disparity / 16.0));
  }
  parameters = read.read(sgbm_parameter_options(), parameters);
  read.reject_unused();
  parameters.validate();
  parameters.p1 = parameters.smoothness_p1();  // resolved, as the version records them
  parameters.p2 = parameters.smoothness_p2();
  return std::make_unique<SgbmPredictor>(std::move(parameters));
}

}  // namespace rose::eval
