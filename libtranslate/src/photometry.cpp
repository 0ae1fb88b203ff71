#include "rose/translate/photometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace rose::translate {

namespace {

const std::array<float, 256>& decoding_table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) {
      const double c = i / 255.0;
      t[i] = static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    return t;
  }();
  return table;
}

// Encoding through a fine table over [0, 1] (4096 steps, exact to the 8-bit result in practice).
const std::array<std::uint8_t, 4097>& encoding_table() {
  static const std::array<std::uint8_t, 4097> table = [] {
    std::array<std::uint8_t, 4097> t{};
    for (int i = 0; i <= 4096; ++i) {
      const double c = i / 4096.0;
      const double e = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
      t[i] = static_cast<std::uint8_t>(std::lround(std::clamp(e, 0.0, 1.0) * 255.0));
    }
    return t;
  }();
  return table;
}

}  // namespace

cv::Mat3f srgb_to_linear(const cv::Mat& srgb8) {
  CV_Assert(srgb8.type() == CV_8UC3);
  const auto& table = decoding_table();
  cv::Mat3f linear(srgb8.size());
  for (int y = 0; y < srgb8.rows; ++y) {
    const auto* in = srgb8.ptr<cv::Vec3b>(y);
    auto* out = linear[y];
    for (int x = 0; x < srgb8.cols; ++x)
      out[x] = {table[in[x][0]], table[in[x][1]], table[in[x][2]]};
  }
  return linear;
}

cv::Mat linear_to_srgb(const cv::Mat3f& linear) {
  const auto& table = encoding_table();
  cv::Mat srgb(linear.size(), CV_8UC3);
  for (int y = 0; y < linear.rows; ++y) {
    const auto* in = linear[y];
    auto* out = srgb.ptr<cv::Vec3b>(y);
    for (int x = 0; x < linear.cols; ++x)
      for (int c = 0; c < 3; ++c) {
        const float value = std::clamp(in[x][c], 0.0f, 1.0f);
        out[x][c] = table[static_cast<int>(value * 4096.0f + 0.5f)];
      }
  }
  return srgb;
}

cv::Mat1f ray_distance(const cv::Mat1f& disparity, const CameraView& view,
                       const data::Calibration& calibration) {
  cv::Mat1f distance(disparity.size());
  const float inf = std::numeric_limits<float>::infinity();
  for (int v = 0; v < disparity.rows; ++v) {
    const double dv = (v - view.cy) * view.fx / view.fy;
    for (int u = 0; u < disparity.cols; ++u) {
      const double depth = depth_of(disparity(v, u), calibration);
      if (!std::isfinite(depth)) {
        distance(v, u) = inf;
        continue;
      }
      const double du = u - view.cx;
      distance(v, u) =
          static_cast<float>(depth * std::sqrt(view.fx * view.fx + du * du + dv * dv) / view.fx);
    }
  }
  return distance;
}

cv::Vec3f estimate_atmospheric_light(const cv::Mat& srgb8) {
  CV_Assert(srgb8.type() == CV_8UC3);
  std::vector<cv::Mat> channels;
  cv::split(srgb8, channels);
  cv::Mat dark;
  cv::min(channels[0], channels[1], dark);
  cv::min(dark, channels[2], dark);
  cv::erode(dark, dark, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(15, 15)));
  // The dark-channel level above which the brightest 0.1% lie.
  std::array<std::size_t, 256> histogram{};
  for (int y = 0; y < dark.rows; ++y)
    for (int x = 0; x < dark.cols; ++x) ++histogram[dark.at<std::uint8_t>(y, x)];
  const std::size_t keep = std::max<std::size_t>(1, dark.total() / 1000);
  int threshold = 255;
  for (std::size_t count = histogram[255]; threshold > 0 && count < keep;)
    count += histogram[--threshold];
  std::vector<std::pair<int, cv::Point>> brightest;
  for (int y = 0; y < dark.rows; ++y)
    for (int x = 0; x < dark.cols; ++x)
      if (dark.at<std::uint8_t>(y, x) >= threshold) {
        const cv::Vec3b c = srgb8.at<cv::Vec3b>(y, x);
        brightest.push_back({c[0] + c[1] + c[2], {x, y}});
      }
  std::nth_element(brightest.begin(), brightest.begin() + static_cast<long>(brightest.size() / 2),
                   brightest.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const cv::Vec3b colour = srgb8.at<cv::Vec3b>(brightest[brightest.size() / 2].second);
  const auto& table = decoding_table();
  return {table[colour[0]], table[colour[1]], table[colour[2]]};
}

cv::Mat1f guided_filter(const cv::Mat1f& guide, const cv::Mat1f& source, int radius, double eps) {
  // The fast guided filter (He and Sun, 2015): the linear coefficients are computed on a
  // subsampled image and upsampled; only q = a I + b is evaluated at full resolution.
  const int step = std::clamp(radius / 4, 1, 8);
  cv::Mat small_guide = guide, small_source = source;
  if (step > 1) {
    const cv::Size size((guide.cols + step - 1) / step, (guide.rows + step - 1) / step);
    cv::resize(guide, small_guide, size, 0, 0, cv::INTER_AREA);
    cv::resize(source, small_source, size, 0, 0, cv::INTER_AREA);
  }
  const int r = std::max(1, radius / step);
  const cv::Size window(2 * r + 1, 2 * r + 1);
  auto mean = [&](const cv::Mat& image) {
    cv::Mat out;
    cv::boxFilter(image, out, CV_32F, window, cv::Point(-1, -1), true, cv::BORDER_REFLECT);
    return out;
  };
  const cv::Mat mean_i = mean(small_guide);
  const cv::Mat mean_p = mean(small_source);
  const cv::Mat var_i = mean(small_guide.mul(small_guide)) - mean_i.mul(mean_i);
  const cv::Mat cov_ip = mean(small_guide.mul(small_source)) - mean_i.mul(mean_p);
  const cv::Mat a = cov_ip / (var_i + eps);
  const cv::Mat b = mean_p - a.mul(mean_i);
  cv::Mat mean_a = mean(a), mean_b = mean(b);
  if (step > 1) {
    cv::resize(mean_a, mean_a, guide.size(), 0, 0, cv::INTER_LINEAR);
    cv::resize(mean_b, mean_b, guide.size(), 0, 0, cv::INTER_LINEAR);
  }
  cv::Mat q = mean_a.mul(guide) + mean_b;
  return cv::Mat1f(q);
}

void apply_scattering(cv::Mat3f& linear, const cv::Mat1f& transmission, const cv::Vec3f& light) {
  for (int y = 0; y < linear.rows; ++y) {
    auto* pixel = linear[y];
    const float* t = transmission[y];
    for (int x = 0; x < linear.cols; ++x) {
      const float tx = std::clamp(t[x], 0.0f, 1.0f);
      pixel[x] = pixel[x] * tx + light * (1.0f - tx);
    }
  }
}

void add_bloom(cv::Mat3f& light, double sigma_px, double strength) {
  cv::Mat3f excess;
  cv::max(light - cv::Scalar::all(1.0), 0.0, excess);
  // Where any channel is positive (the sum of non-negative channels is).
  cv::Mat1f total;
  cv::transform(excess, total, cv::Matx13f(1.0f, 1.0f, 1.0f));
  const cv::Rect over = cv::boundingRect(total > 0.0f);
  if (over.empty()) return;
  // The kernel cv::GaussianBlur takes for a float image given sigma alone (cv::Size()).
  const int size = cvRound(sigma_px * 4 * 2 + 1) | 1;
  const int reach = size / 2;
  const cv::Rect part =
      cv::Rect(over.x - reach, over.y - reach, over.width + 2 * reach, over.height + 2 * reach) &
      cv::Rect(0, 0, light.cols, light.rows);
  // Outside `part` every pixel within the kernel's reach is 0, so the whole frame's blur is 0
  // there; inside, OpenCV reads the neighbours beyond the part from the frame (zeros, or its
  // border as the whole frame's blur reflects it).
  cv::Mat3f blurred;
  cv::GaussianBlur(excess(part), blurred, cv::Size(size, size), sigma_px);
  cv::Mat3f target = light(part);
  target += blurred * strength;
}

}  // namespace rose::translate
