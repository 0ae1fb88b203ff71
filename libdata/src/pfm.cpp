#include "rose/data/pfm.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "rose/data/atomic_file.h"
#include "rose/data/error.h"

namespace rose::data {
namespace fs = std::filesystem;

namespace {

struct PfmHeader {
  int channels = 0;
  int width = 0;
  int height = 0;
  ByteOrder order = ByteOrder::kLittleEndian;
};

// Reads one whitespace-delimited token; the header is ASCII and ends with a single whitespace
// byte after the scale.
std::string next_token(std::istream& in) {
  std::string token;
  int c = in.get();
  while (c != EOF && std::isspace(c)) c = in.get();
  while (c != EOF && !std::isspace(c)) {
    token.push_back(static_cast<char>(c));
    c = in.get();
  }
  return token;
}

PfmHeader read_header(const fs::path& path, std::istream& in) {
  PfmHeader header;
  const std::string magic = next_token(in);
  if (magic == "Pf") header.channels = 1;
  else if (magic == "PF") header.channels = 3;
  else throw FileError(path, "not a PFM file (magic is not Pf or PF)");
  try {
    header.width = std::stoi(next_token(in));
    header.height = std::stoi(next_token(in));
    const double scale = std::stod(next_token(in));
    if (scale == 0.0) throw std::invalid_argument("scale 0");
    header.order = scale < 0 ? ByteOrder::kLittleEndian : ByteOrder::kBigEndian;
  } catch (const std::exception&) {
    throw FileError(path, "malformed PFM header (expected width, height and a non-zero scale)");
  }
  if (header.width <= 0 || header.height <= 0) throw FileError(path, "PFM header has size 0");
  return header;
}

constexpr ByteOrder native_order() {
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  return ByteOrder::kLittleEndian;
#else
  return ByteOrder::kBigEndian;
#endif
}

void swap_float_bytes(float* values, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    std::uint32_t bits;
    std::memcpy(&bits, &values[i], 4);
    bits = __builtin_bswap32(bits);
    std::memcpy(&values[i], &bits, 4);
  }
}

}  // namespace

cv::Size read_pfm_size(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot open");
  const PfmHeader header = read_header(path, in);
  return {header.width, header.height};
}

cv::Mat read_pfm(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot open");
  const PfmHeader header = read_header(path, in);
  cv::Mat image(header.height, header.width, CV_32FC(header.channels));
  const std::size_t row_values = static_cast<std::size_t>(header.width) * header.channels;
  const std::streamsize row_bytes = static_cast<std::streamsize>(row_values * sizeof(float));
  for (int stored_row = 0; stored_row < header.height; ++stored_row) {
    float* row = image.ptr<float>(header.height - 1 - stored_row);  // bottom row first on disk
    in.read(reinterpret_cast<char*>(row), row_bytes);
    if (in.gcount() != row_bytes)
      throw FileError(path, "truncated PFM data (expected " + std::to_string(header.height) +
                                " rows of " + std::to_string(header.width) + " pixels)");
    if (header.order != native_order()) swap_float_bytes(row, row_values);
  }
  return image;
}

void write_pfm(const fs::path& path, const cv::Mat& image, ByteOrder order) {
  if (image.depth() != CV_32F || (image.channels() != 1 && image.channels() != 3))
    throw FileError(path, "PFM takes float32 images with 1 or 3 channels");
  write_atomically(path, [&](const fs::path& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << (image.channels() == 1 ? "Pf" : "PF") << '\n'
        << image.cols << ' ' << image.rows << '\n'
        << (order == ByteOrder::kLittleEndian ? "-1.0" : "1.0") << '\n';
    const std::size_t row_values = static_cast<std::size_t>(image.cols) * image.channels();
    std::vector<float> row(row_values);
    for (int y = image.rows - 1; y >= 0; --y) {
      std::memcpy(row.data(), image.ptr<float>(y), row_values * sizeof(float));
      if (order != native_order()) swap_float_bytes(row.data(), row_values);
      out.write(reinterpret_cast<const char*>(row.data()),
                static_cast<std::streamsize>(row_values * sizeof(float)));
    }
    out.close();
    if (!out) throw FileError(path, "write failed");
  });
}

}  // namespace rose::data
