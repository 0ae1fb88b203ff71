#pragma once

// The KITTI-style 16-bit PNG disparity codec.
//
// value = round(scale * d), clamped to [1, 65535] for a valid d (so a valid pixel never becomes
// the invalid marker 0, even for d < 0.5 / scale), and 0 for NaN. A negative or non-finite d is
// written as invalid. Reading gives value / scale, NaN where value == 0.

#include <filesystem>
#include <opencv2/core.hpp>

namespace rose::data {

cv::Mat1w encode_disparity_png_values(const cv::Mat1f& disparity, double scale);
cv::Mat1f decode_disparity_png_values(const cv::Mat1w& values, double scale);

cv::Mat1f read_disparity_png(const std::filesystem::path& path, double scale);
void write_disparity_png(const std::filesystem::path& path, const cv::Mat1f& disparity,
                         double scale);

}  // namespace rose::data
