#include "reference_fixture.h"

#include <fstream>
#include <stdexcept>

#include "rose/data/image_io.h"
#include "rose/data/npy.h"

namespace rose::testing {

torch::Tensor image_tensor(const std::filesystem::path& path) {
  const cv::Mat rgb = data::read_image(path);
  cv::Mat floats;
  rgb.convertTo(floats, CV_32FC3);
  return torch::from_blob(floats.data, {1, rgb.rows, rgb.cols, 3}, torch::kFloat)
      .permute({0, 3, 1, 2})
      .clone();
}

torch::Tensor npy_tensor(const std::filesystem::path& path) {
  const data::NpyHeader header = data::read_npy_header(path);
  if (header.descr != "<f4" || header.fortran_order)
    throw std::runtime_error(path.string() + ": the fixtures are float32 in C order");
  torch::Tensor tensor = torch::empty(header.shape, torch::kFloat);
  std::ifstream file(path, std::ios::binary);
  file.seekg(static_cast<std::streamoff>(header.data_offset));
  file.read(static_cast<char*>(tensor.data_ptr()),
            static_cast<std::streamsize>(tensor.numel() * 4));
  if (!file) throw std::runtime_error(path.string() + ": shorter than its header says");
  return tensor;
}

}  // namespace rose::testing
