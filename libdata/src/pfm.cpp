#include "rose/data/pfm.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "rose/core/atomic_file.h"
#include "rose/core/error.h"
#include "rose/core/regular_file.h"

namespace rose::data {
namespace fs = std::filesystem;

namespace {

struct PfmHeader {
  int channels = 0;
  int width = 0;
  int height = 0;
  ByteOrder order = ByteOrder::kLittleEndian;
};

// Header tokens are short ("Pf", a size, "-1.000000"); a longer run of non-space bytes is not a
// PFM header, and stopping there keeps a garbage file from being read into one string.
constexpr std::size_t kMaxTokenLength = 64;

// Reads one whitespace-delimited token; the header is ASCII and ends with a single whitespace
// byte after the scale. Returns false for a token longer than kMaxTokenLength.
bool next_token(std::istream& in, std::string& token) {
  token.clear();
  int c = in.get();
  while (c != EOF && std::isspace(c)) c = in.get();
  while (c != EOF && !std::isspace(c)) {
    if (token.size() == kMaxTokenLength) return false;
    token.push_back(static_cast<char>(c));
    c = in.get();
  }
  return true;
}

// A positive decimal integer that fits an int, nothing else (no sign, no spaces, no suffix).
bool parse_extent(const std::string& token, int& value) {
  if (token.empty() || token.size() > 10) return false;
  long long parsed = 0;
  for (const char c : token) {
    if (c < '0' || c > '9') return false;
    parsed = parsed * 10 + (c - '0');
  }
  if (parsed > std::numeric_limits<int>::max()) return false;
  value = static_cast<int>(parsed);
  return true;
}

bool parse_scale(const std::string& token, double& value) {
  if (token.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size() && errno == 0 && std::isfinite(value) && value != 0.0;
}

PfmHeader read_header(const fs::path& path, std::istream& in) {
  PfmHeader header;
  std::string token;
  if (!next_token(in, token)) throw core::FileError(path, "not a PFM file (magic is not Pf or PF)");
  if (token == "Pf")
    header.channels = 1;
  else if (token == "PF")
    header.channels = 3;
  else
    throw core::FileError(path, "not a PFM file (magic is not Pf or PF)");
  std::string width;
  std::string height;
  std::string scale_text;
  double scale = 0.0;
  if (!next_token(in, width) || !next_token(in, height) || !next_token(in, scale_text) ||
      !parse_extent(width, header.width) || !parse_extent(height, header.height) ||
      !parse_scale(scale_text, scale))
    throw core::FileError(path,
                          "malformed PFM header (expected width, height and a finite non-zero "
                          "scale)");
  header.order = scale < 0 ? ByteOrder::kLittleEndian : ByteOrder::kBigEndian;
  if (header.width <= 0 || header.height <= 0) throw core::FileError(path, "PFM header has size 0");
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

// Bytes from the current position to the end of the stream (the position is kept).
std::uint64_t bytes_left(std::istream& in) {
  in.clear();
  const std::streampos here = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streampos end = in.tellg();
  in.seekg(here);
  if (here < 0 || end < here) return 0;
  return static_cast<std::uint64_t>(end - here);
}

cv::Mat read_pfm_data(const fs::path& path, std::istream& in) {
  const PfmHeader header = read_header(path, in);
  // The size the header promises must be in the file before anything is allocated for it.
  std::uint64_t needed = 0;
  const bool overflow =
      __builtin_mul_overflow(static_cast<std::uint64_t>(header.width),
                             static_cast<std::uint64_t>(header.height), &needed) ||
      __builtin_mul_overflow(needed, static_cast<std::uint64_t>(header.channels) * sizeof(float),
                             &needed);
  const std::uint64_t available = bytes_left(in);
  if (overflow || needed > available)
    throw core::FileError(
        path, "truncated PFM data (the header declares " + std::to_string(header.width) + " x " +
                  std::to_string(header.height) + " x " + std::to_string(header.channels) +
                  " floats, the file has " + std::to_string(available) + " bytes of data)");
  cv::Mat image(header.height, header.width, CV_32FC(header.channels));
  const std::size_t row_values = static_cast<std::size_t>(header.width) * header.channels;
  const std::streamsize row_bytes = static_cast<std::streamsize>(row_values * sizeof(float));
  for (int stored_row = 0; stored_row < header.height; ++stored_row) {
    float* row = image.ptr<float>(header.height - 1 - stored_row);  // bottom row first on disk
    in.read(reinterpret_cast<char*>(row), row_bytes);
    if (in.gcount() != row_bytes)
      throw core::FileError(path, "truncated PFM data (expected " + std::to_string(header.height) +
                                      " rows of " + std::to_string(header.width) + " pixels)");
    if (header.order != native_order()) swap_float_bytes(row, row_values);
  }
  return image;
}

}  // namespace

cv::Size read_pfm_size(const fs::path& path) {
  core::regular_file_size(path, "a PFM image");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::FileError(path, "cannot open");
  const PfmHeader header = read_header(path, in);
  return {header.width, header.height};
}

cv::Mat read_pfm(const fs::path& path) {
  core::regular_file_size(path, "a PFM image");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::FileError(path, "cannot open");
  return read_pfm_data(path, in);
}

cv::Mat decode_pfm(const fs::path& path, const std::string& bytes) {
  std::istringstream in(bytes);
  return read_pfm_data(path, in);
}

void write_pfm(const fs::path& path, const cv::Mat& image, ByteOrder order) {
  if (image.depth() != CV_32F || (image.channels() != 1 && image.channels() != 3))
    throw core::FileError(path, "PFM takes float32 images with 1 or 3 channels");
  std::ostringstream out(std::ios::binary);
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
  // One writer for every format, so that a full disk reads the same everywhere.
  core::write_file_atomically(path, out.str());
}

}  // namespace rose::data
