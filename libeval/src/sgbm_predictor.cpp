#include "sgbm_predictor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <stdexcept>

#include "predictor_parameters.h"

namespace rose::eval {

namespace {

struct SgbmParameters {
  int num_disparities = 192;
  int block_size = 5;
  int p1 = 0;
  int p2 = 0;
  int disp12_max_diff = 1;
  int pre_filter_cap = 63;
  int uniqueness_ratio = 10;
  int speckle_window = 100;
  int speckle_range = 2;
  std::string mode = "3way";
};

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
    const nlohmann::json description = {{"opencv", CV_VERSION},
                                        {"num_disparities", parameters_.num_disparities},
                                        {"block_size", parameters_.block_size},
                                        {"p1", parameters_.p1},
                                        {"p2", parameters_.p2},
                                        {"disp12_max_diff", parameters_.disp12_max_diff},
                                        {"pre_filter_cap", parameters_.pre_filter_cap},
                                        {"uniqueness_ratio", parameters_.uniqueness_ratio},
                                        {"speckle_window", parameters_.speckle_window},
                                        {"speckle_range", parameters_.speckle_range},
                                        {"mode", parameters_.mode}};
    return description.dump();
  }

  Prediction predict(const PredictionInput& input) override {
    // OpenCV needs the search range inside the image; narrow images get a narrower range.
    const int fitting = 16 * ((input.left.cols - 1) / 16);
    if (fitting < 16) throw std::invalid_argument("sgbm needs images at least 17 pixels wide");
    const int num_disparities = std::min(parameters_.num_disparities, fitting);
    // A matcher per call: creating one is cheap and makes predict() safe on many threads.
    const cv::Ptr<cv::StereoSGBM> matcher = cv::StereoSGBM::create(
        0, num_disparities, parameters_.block_size, parameters_.p1, parameters_.p2,
        parameters_.disp12_max_diff, parameters_.pre_filter_cap, parameters_.uniqueness_ratio,
        parameters_.speckle_window, parameters_.speckle_range, opencv_mode(parameters_.mode));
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
  parameters.num_disparities =
      read.number_in<int>("num_disparities", parameters.num_disparities, 16, 1024);
  if (parameters.num_disparities % 16 != 0)
    throw core::UsageError("sgbm: num_disparities must be a multiple of 16");
  parameters.block_size = read.number_in<int>("block_size", parameters.block_size, 1, 31);
  if (parameters.block_size % 2 == 0) throw core::UsageError("sgbm: block_size must be odd");
  const int area = parameters.block_size * parameters.block_size;
  parameters.p1 = read.number_in<int>("p1", 8 * 3 * area, 0, 1 << 20);
  parameters.p2 = read.number_in<int>("p2", 32 * 3 * area, parameters.p1 + 1, 1 << 22);
  parameters.disp12_max_diff =
      read.number_in<int>("disp12_max_diff", parameters.disp12_max_diff, -1, 1024);
  parameters.pre_filter_cap =
      read.number_in<int>("pre_filter_cap", parameters.pre_filter_cap, 1, 1024);
  parameters.uniqueness_ratio =
      read.number_in<int>("uniqueness_ratio", parameters.uniqueness_ratio, 0, 100);
  parameters.speckle_window =
      read.number_in<int>("speckle_window", parameters.speckle_window, 0, 100000);
  parameters.speckle_range =
      read.number_in<int>("speckle_range", parameters.speckle_range, 0, 1024);
  parameters.mode = read.choice("mode", parameters.mode, {"sgbm", "hh", "hh4", "3way"});
  read.reject_unused();
  return std::make_unique<SgbmPredictor>(std::move(parameters));
}

}  // namespace rose::eval
