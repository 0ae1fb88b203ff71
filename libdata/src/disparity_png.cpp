#include "rose/data/disparity_png.h"

#include <cmath>

#include "rose/data/error.h"
#include "rose/data/image_io.h"

namespace rose::data {

cv::Mat1w encode_disparity_png_values(const cv::Mat1f& disparity, double scale) {
  cv::Mat1w values(disparity.size());
  for (int y = 0; y < disparity.rows; ++y) {
    const float* in = disparity[y];
    std::uint16_t* out = values[y];
    for (int x = 0; x < disparity.cols; ++x) {
      const float d = in[x];
      if (!std::isfinite(d) || d < 0.0f) {
        out[x] = 0;
        continue;
      }
      const double scaled = std::round(static_cast<double>(d) * scale);
      out[x] = static_cast<std::uint16_t>(std::clamp(scaled, 1.0, 65535.0));
    }
  }
  return values;
}

cv::Mat1f decode_disparity_png_values(const cv::Mat1w& values, double scale) {
  cv::Mat1f disparity(values.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const double inverse = 1.0 / scale;
  for (int y = 0; y < values.rows; ++y) {
    const std::uint16_t* in = values[y];
    float* out = disparity[y];
    for (int x = 0; x < values.cols; ++x)
      out[x] = in[x] == 0 ? nan : static_cast<float>(in[x] * inverse);
  }
  return disparity;
}

cv::Mat1f read_disparity_png(const std::filesystem::path& path, double scale) {
  const cv::Mat image = read_image(path);
  if (image.type() != CV_16UC1)
    throw FileError(path, "a PNG disparity map must be 16-bit single channel");
  return decode_disparity_png_values(image, scale);
}

void write_disparity_png(const std::filesystem::path& path, const cv::Mat1f& disparity,
                         double scale) {
  write_image(path, encode_disparity_png_values(disparity, scale));
}

}  // namespace rose::data
