#pragma once

// Portable Float Map: header "Pf" (1 channel) or "PF" (3 channels), "W H", a scale whose sign gives
// the byte order (negative: little-endian), then float32 rows stored bottom row first.

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

namespace rose::data {

enum class ByteOrder { kLittleEndian, kBigEndian };

// Returns CV_32FC1 or CV_32FC3 with the top row first, values as stored (no NaN conversion).
// A header whose size needs more bytes than the file holds is rejected before any allocation.
cv::Mat read_pfm(const std::filesystem::path& path);
// The same for the bytes of a PFM file; `path` names the source in errors.
cv::Mat decode_pfm(const std::filesystem::path& path, const std::string& bytes);
// Parses the header only.
cv::Size read_pfm_size(const std::filesystem::path& path);
// Writes CV_32FC1 or CV_32FC3 atomically.
void write_pfm(const std::filesystem::path& path, const cv::Mat& image,
               ByteOrder order = ByteOrder::kLittleEndian);

}  // namespace rose::data
