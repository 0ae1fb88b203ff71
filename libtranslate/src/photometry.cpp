#include "rose/translate/photometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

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

cv::Vec3f estimate_atmospheric_light(const cv::Mat3f& linear) {
  std::vector<cv::Mat1f> channels;
  cv::split(linear, channels);
  cv::Mat dark_channel;
  cv::min(cv::Mat(channels[0]), cv::Mat(channels[1]), dark_channel);
  cv::min(dark_channel, cv::Mat(channels[2]), dark_channel);
  cv::Mat1f dark = dark_channel;
  cv::erode(dark, dark, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(15, 15)));
  const std::size_t count = dark.total();
  const std::size_t keep = std::max<std::size_t>(1, count / 1000);
  std::vector<std::pair<float, int>> ranked(count);
  for (std::size_t i = 0; i < count; ++i)
    ranked[i] = {reinterpret_cast<const float*>(dark.data)[i], static_cast<int>(i)};
  std::nth_element(ranked.begin(), ranked.begin() + static_cast<long>(keep), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::pair<float, int>> brightest;
  for (std::size_t i = 0; i < keep; ++i) {
    const cv::Vec3f colour = reinterpret_cast<const cv::Vec3f*>(linear.data)[ranked[i].second];
    brightest.push_back({colour[0] + colour[1] + colour[2], ranked[i].second});
  }
  std::nth_element(brightest.begin(), brightest.begin() + static_cast<long>(keep / 2),
                   brightest.end());
  return reinterpret_cast<const cv::Vec3f*>(linear.data)[brightest[keep / 2].second];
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

}  // namespace rose::translate
