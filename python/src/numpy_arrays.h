#pragma once

// Pixels between OpenCV matrices and numpy arrays. An array made from a matrix shares its pixels
// and keeps the matrix's buffer alive for as long as Python holds the array, so a loaded frame
// reaches Python without a copy.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <opencv2/core.hpp>
#include <string>

namespace rose::python {

// H x W (one channel) or H x W x C, of the matrix's element type (uint8, uint16, float32); None
// for an empty matrix.
pybind11::object array_of(const cv::Mat& matrix);

// A disparity map given from Python: any real or whole H x W array (or H x W x 1), as float32.
// The matrix points into `array`, which holds the pixels (converted when they were not
// float32 in C order) and must outlive it. Throws core::UsageError naming `what` for another
// shape.
struct DisparityView {
  pybind11::array_t<float, pybind11::array::c_style | pybind11::array::forcecast> array;
  cv::Mat1f map;
};
DisparityView disparity_view(const pybind11::handle& given, const std::string& what);

}  // namespace rose::python
