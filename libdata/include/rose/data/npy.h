#pragma once

// NumPy .npy files (format versions 1-3) with numeric element types.

#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace rose::data {

struct NpyHeader {
  std::string descr;  // e.g. "<f4", "<f8", "|O"
  bool fortran_order = false;
  std::vector<std::int64_t> shape;
  std::size_t data_offset = 0;  // byte offset of the first element in the file
};

// Parses the magic, version and header dictionary. Throws FileError when malformed, including a
// shape extent that is not a non-negative integer or a shape whose element count overflows.
NpyHeader parse_npy_header(const std::filesystem::path& path, const std::string& bytes);
NpyHeader read_npy_header(const std::filesystem::path& path);

// Reads a 2-D (H x W) or 3-D (H x W x 1) numeric array as CV_32F; float32/64 and 8/16/32/64-bit
// integers are converted, any other dtype is "unsupported dtype '...'". Fortran order and
// big-endian data are handled. A shape that needs more data than the file holds is rejected before
// any allocation.
cv::Mat1f read_npy_matrix(const std::filesystem::path& path);
// The same for the bytes of a .npy file; `path` names the source in errors.
cv::Mat1f decode_npy_matrix(const std::filesystem::path& path, const std::string& bytes);
// Writes a CV_32FC1 matrix as "<f4", C order, atomically.
void write_npy_matrix(const std::filesystem::path& path, const cv::Mat1f& matrix);

}  // namespace rose::data
