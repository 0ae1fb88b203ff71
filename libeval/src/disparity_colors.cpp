#include "rose/eval/disparity_colors.h"

#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "rose/eval/disparity_scoring.h"

namespace rose::eval {

namespace {

struct ErrorBand {
  float upper;  // normalised error below which a pixel is in this band
  std::array<std::uint8_t, 3> rgb;
};

// The devkit's log-colour table: band edges double from 1/16 to 16 around the outlier threshold.
constexpr std::array<ErrorBand, 10> kErrorBands = {{{0.0625f, {49, 54, 149}},
                                                    {0.125f, {69, 117, 180}},
                                                    {0.25f, {116, 173, 209}},
                                                    {0.5f, {171, 217, 233}},
                                                    {1.0f, {224, 243, 248}},
                                                    {2.0f, {254, 224, 144}},
                                                    {4.0f, {253, 174, 97}},
                                                    {8.0f, {244, 109, 67}},
                                                    {16.0f, {215, 48, 39}},
                                                    {INFINITY, {165, 0, 38}}}};

}  // namespace

cv::Mat colorize_disparity(const cv::Mat1f& disparity, float max_disparity) {
  cv::Mat1b scaled(disparity.size(), std::uint8_t{0});
  const float scale = max_disparity > 0 ? 255.0f / max_disparity : 0.0f;
  for (int y = 0; y < disparity.rows; ++y)
    for (int x = 0; x < disparity.cols; ++x) {
      const float d = disparity(y, x);
      if (std::isfinite(d)) scaled(y, x) = cv::saturate_cast<std::uint8_t>(d * scale);
    }
  cv::Mat bgr;
  cv::applyColorMap(scaled, bgr, cv::COLORMAP_TURBO);
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  for (int y = 0; y < disparity.rows; ++y)
    for (int x = 0; x < disparity.cols; ++x)
      if (!std::isfinite(disparity(y, x))) rgb.at<cv::Vec3b>(y, x) = cv::Vec3b(0, 0, 0);
  return rgb;
}

cv::Mat colorize_error(const cv::Mat1f& truth, const cv::Mat1f& prediction) {
  cv::Mat rgb(truth.size(), CV_8UC3, cv::Scalar::all(0));
  for (int y = 0; y < truth.rows; ++y)
    for (int x = 0; x < truth.cols; ++x) {
      const float gt = truth(y, x);
      if (!std::isfinite(gt)) continue;
      const float predicted =
          std::isfinite(prediction(y, x)) ? prediction(y, x) : kUnfilledDisparity;
      const float error = std::abs(predicted - gt);
      const float normalised =
          std::min(error / static_cast<float>(kD1AbsoluteThreshold),
                   error / (static_cast<float>(kD1RelativeThreshold) * std::abs(gt)));
      for (const ErrorBand& band : kErrorBands)
        if (normalised < band.upper) {
          rgb.at<cv::Vec3b>(y, x) = cv::Vec3b(band.rgb[0], band.rgb[1], band.rgb[2]);
          break;
        }
    }
  return rgb;
}

cv::Mat disparity_colour_bar(int width, int height) {
  cv::Mat1f ramp(height, width);
  for (int x = 0; x < width; ++x)
    ramp.col(x).setTo(static_cast<float>(x) / static_cast<float>(std::max(1, width - 1)));
  return colorize_disparity(ramp, 1.0f);
}

cv::Mat error_colour_bar(int width, int height) {
  // Ground truth of 20 px puts the relative threshold (1 px) below the absolute one (3 px), so
  // the normalised error is error / 3 px.
  const float truth_value = 20.0f;
  cv::Mat1f truth(height, width, truth_value), prediction(height, width);
  for (int x = 0; x < width; ++x) {
    const double exponent = -5.0 + 10.0 * x / std::max(1, width - 1);
    prediction.col(x).setTo(truth_value +
                            static_cast<float>(kD1AbsoluteThreshold * std::pow(2.0, exponent)));
  }
  return colorize_error(truth, prediction);
}

}  // namespace rose::eval
