#include "numpy_arrays.h"

#include <vector>

#include "rose/core/error.h"

namespace rose::python {

namespace py = pybind11;

namespace {

py::dtype dtype_of(int depth) {
  switch (depth) {
    case CV_8U:
      return py::dtype::of<std::uint8_t>();
    case CV_16U:
      return py::dtype::of<std::uint16_t>();
    case CV_32F:
      return py::dtype::of<float>();
    case CV_64F:
      return py::dtype::of<double>();
    default:
      throw std::logic_error("array_of: no numpy type for OpenCV depth " + std::to_string(depth));
  }
}

}  // namespace

py::object array_of(const cv::Mat& matrix) {
  if (matrix.empty()) return py::none();
  // A second header on the same buffer: the capsule's reference keeps the pixels alive.
  auto* held = new cv::Mat(matrix);
  py::capsule owner(held, [](void* pointer) { delete static_cast<cv::Mat*>(pointer); });
  const auto element = static_cast<py::ssize_t>(held->elemSize1());
  std::vector<py::ssize_t> shape = {held->rows, held->cols};
  std::vector<py::ssize_t> strides = {static_cast<py::ssize_t>(held->step[0]),
                                      static_cast<py::ssize_t>(held->elemSize())};
  if (held->channels() > 1) {
    shape.push_back(held->channels());
    strides.push_back(element);
  }
  return py::array(dtype_of(held->depth()), shape, strides, held->data, owner);
}

DisparityView disparity_view(const py::handle& given, const std::string& what) {
  DisparityView view;
  view.array = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(given);
  if (!view.array)
    throw core::UsageError(what + ": not an array of numbers (give a numpy array H x W)");
  const py::buffer_info info = view.array.request();
  const bool single_channel = info.ndim == 3 && info.shape[2] == 1;
  if (info.ndim != 2 && !single_channel)
    throw core::UsageError(what + ": an array of " + std::to_string(info.ndim) +
                           " dimensions; a disparity map is H x W");
  if (info.shape[0] == 0 || info.shape[1] == 0) throw core::UsageError(what + ": an empty array");
  view.map = cv::Mat1f(static_cast<int>(info.shape[0]), static_cast<int>(info.shape[1]),
                       static_cast<float*>(info.ptr));
  return view;
}

}  // namespace rose::python
