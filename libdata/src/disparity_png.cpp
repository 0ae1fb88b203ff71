#include "rose/data/disparity_png.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <system_error>

#include "rose/core/error.h"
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

namespace {

// Deflate cannot compress better than about 1032:1, so a PNG whose header promises more pixel bytes
// than that allows (plus slack for the chunks) is corrupt; rejecting it before decoding keeps a
// forged header from making the decoder allocate gigabytes.
constexpr std::uint64_t kMaxDeflateRatio = 1100;
constexpr std::uint64_t kSlackBytes = 1 << 16;

void check_header(const std::filesystem::path& path) {
  const ImageInfo info = read_image_info(path);
  if (info.bits_per_channel != 16 || (info.channels != 1 && info.channels != 2))
    throw core::FileError(path, "a PNG disparity map must be 16-bit single channel (this one has " +
                                    std::to_string(info.channels) + " channels of " +
                                    std::to_string(info.bits_per_channel) + " bits)");
  std::error_code ec;
  const std::uintmax_t file_size = std::filesystem::file_size(path, ec);
  if (ec) throw core::FileError(path, "cannot read the file size: " + ec.message());
  // Filter byte + 2 bytes per channel per pixel, each row (the row fits: width < 2^31).
  const std::uint64_t row = 1 + static_cast<std::uint64_t>(info.width) * info.channels * 2;
  std::uint64_t raw = 0;
  const bool overflow = __builtin_mul_overflow(row, static_cast<std::uint64_t>(info.height), &raw);
  if (overflow || raw / kMaxDeflateRatio > static_cast<std::uint64_t>(file_size) + kSlackBytes)
    throw core::FileError(path, "corrupt PNG (the header declares " + std::to_string(info.width) +
                                    " x " + std::to_string(info.height) + " pixels, more than " +
                                    std::to_string(file_size) + " bytes can hold)");
}

}  // namespace

cv::Mat1f read_disparity_png(const std::filesystem::path& path, double scale) {
  check_header(path);
  const cv::Mat image = read_image(path);
  if (image.type() != CV_16UC1)
    throw core::FileError(path, "a PNG disparity map must be 16-bit single channel");
  return decode_disparity_png_values(image, scale);
}

void write_disparity_png(const std::filesystem::path& path, const cv::Mat1f& disparity,
                         double scale) {
  write_image(path, encode_disparity_png_values(disparity, scale));
}

}  // namespace rose::data
