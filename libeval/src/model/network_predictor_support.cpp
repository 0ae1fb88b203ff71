#include "model/network_predictor_support.h"

#include <cmath>
#include <limits>

#include "rose/core/error.h"
#include "rose/torchscript/torchscript_file.h"

namespace rose::eval {

namespace F = torch::nn::functional;

OfficialPadding::OfficialPadding(int height, int width, int multiple)
    : height_(height), width_(width) {
  const int pad_height = (multiple - height % multiple) % multiple;
  const int pad_width = (multiple - width % multiple) % multiple;
  padding_ = {pad_width / 2, pad_width - pad_width / 2, pad_height / 2,
              pad_height - pad_height / 2};
}

torch::Tensor OfficialPadding::pad(const cv::Mat& rgb) const {
  return F::pad(torchscript::images_to_tensor({rgb}),
                F::PadFuncOptions(padding_).mode(torch::kReplicate));
}

cv::Mat1f OfficialPadding::crop(const torch::Tensor& padded_disparity) const {
  const torch::Tensor disparity = padded_disparity.slice(0, padding_[2], padding_[2] + height_)
                                      .slice(1, padding_[0], padding_[0] + width_)
                                      .to(torch::kFloat)
                                      .contiguous();
  cv::Mat1f result(height_, width_);
  const float* values = disparity.data_ptr<float>();
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x, ++values)
      result(y, x) = std::isfinite(*values) ? *values : std::numeric_limits<float>::quiet_NaN();
  return result;
}

Prediction NetworkPredictor::predict(const PredictionInput& input) {
  const OfficialPadding padding(input.left.rows, input.left.cols, padding_);
  torch::NoGradGuard no_grad;
  Prediction prediction;
  prediction.disparity = padding.crop(
      forward_(padding.pad(input.left).to(device_), padding.pad(input.right).to(device_))
          .to(torch::kCPU));
  // A network predicts every pixel: a value that is not a number is a fault (weights that are not
  // finite), never a hole to score around.
  const int total = static_cast<int>(prediction.disparity.total());
  const int unfinite = total - cv::countNonZero(prediction.disparity == prediction.disparity);
  if (unfinite > 0)
    throw std::runtime_error(id_ + " (" + version_ + ") predicted " + std::to_string(unfinite) +
                             " of " + std::to_string(total) +
                             " disparities that are not numbers (are its weights finite?)");
  return prediction;
}

std::string network_version(const std::filesystem::path& path, const std::string& weights_hash,
                            int iterations, const nlohmann::json& config, int padding) {
  return path.filename().string() + " weights:" + weights_hash +
         " iters:" + std::to_string(iterations) +
         (padding == 32 ? std::string() : " pad:" + std::to_string(padding)) + " " + config.dump();
}

model::WeightsFile read_weights_for(const std::filesystem::path& path, const std::string& network) {
  model::WeightsFile weights = model::read_weights_file(path);
  if (weights.network && *weights.network != network)
    throw core::UsageError(path.string() + " holds a " + *weights.network +
                           " network; use the predictor " + *weights.network + ":" + path.string());
  weights.weights = model::strip_common_prefix(weights.weights, "module.");
  return weights;
}

}  // namespace rose::eval
