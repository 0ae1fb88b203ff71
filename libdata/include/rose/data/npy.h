#pragma once

// NumPy .npy files (format versions 1-3) with numeric element types.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace rose::data {

struct NpyHeader {
  std::string descr;             // e.g. "<f4", "<f8", "|O"
  bool fortran_order = false;
  std::vector<std::int64_t> shape;
  std::size_t data_offset = 0;   // byte offset of the first element in the file
};

// Parses the magic, version and header dictionary. Throws FileError when malformed.
NpyHeader parse_npy_header(const std::filesystem::path& path, const std::string& bytes);
NpyHeader read_npy_header(const std::filesystem::path& path);

// Reads a 2-D (H x W) or 3-D (H x W x 1) numeric array as CV_32F; any float or integer type is
// converted. Fortran order and big-endian data are handled.
cv::Mat1f read_npy_matrix(const std::filesystem::path& path);
// Writes a CV_32FC1 matrix as "<f4", C order, atomically.
void write_npy_matrix(const std::filesystem::path& path, const cv::Mat1f& matrix);

}  // namespace rose::data
