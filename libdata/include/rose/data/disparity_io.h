#pragma once

// Disparity maps on disk and in memory.
//
// In memory a disparity map is cv::Mat1f in pixels (positive: a left pixel at x matches the right
// pixel at x - d) and NaN marks an unknown value, whatever the file's own convention was:
//   - 16-bit PNG (KITTI, DrivingStereo, MS2): d = value / scale, value 0 = invalid;
//   - PFM (Middlebury, SceneFlow): float32, +inf = invalid (any non-finite value reads as NaN);
//   - NPY: float32 little-endian C order, NaN or +inf = invalid.
// The format follows the file's extension: .png, .pfm, .npy.

#include <filesystem>
#include <opencv2/core.hpp>

namespace rose::data {

enum class DisparityFormat { kPng16, kPfm, kNpy };

// Throws UsageError for an extension that is not a disparity format.
DisparityFormat disparity_format_for(const std::filesystem::path& path);

struct DisparityOptions {
  // Value of one pixel of disparity in a 16-bit PNG: 256 for KITTI, MS2 and DrivingStereo half
  // size, 128 for DrivingStereo full size. Ignored for PFM and NPY.
  double png_scale = 256.0;
};

// Reads a disparity map; throws FileError naming the file for anything malformed.
cv::Mat1f read_disparity(const std::filesystem::path& path, const DisparityOptions& options = {});

// Reads only the size (width, height) from the header.
cv::Size read_disparity_size(const std::filesystem::path& path);

// Writes a disparity map atomically in the format of the extension.
void write_disparity(const std::filesystem::path& path, const cv::Mat1f& disparity,
                     const DisparityOptions& options = {});

}  // namespace rose::data
