#include "rose/data/npy.h"

#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

#include "rose/data/atomic_file.h"
#include "rose/data/error.h"

namespace rose::data {
namespace fs = std::filesystem;

namespace {

constexpr char kMagic[] = "\x93NUMPY";

std::string read_prefix(const fs::path& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot open");
  std::string bytes(max_bytes, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(max_bytes));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot open");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

template <typename T>
T load_scalar(const char* p, bool swap) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  if (swap) std::reverse(bytes, bytes + sizeof(T));
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

}  // namespace

NpyHeader parse_npy_header(const fs::path& path, const std::string& bytes) {
  if (bytes.size() < 10 || bytes.compare(0, 6, kMagic, 6) != 0)
    throw FileError(path, "not a .npy file (bad magic)");
  const int major = static_cast<unsigned char>(bytes[6]);
  std::size_t header_length = 0;
  std::size_t header_start = 0;
  if (major == 1) {
    header_length = static_cast<unsigned char>(bytes[8]) |
                    (static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8);
    header_start = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw FileError(path, "truncated .npy header");
    for (int i = 3; i >= 0; --i)
      header_length = (header_length << 8) | static_cast<unsigned char>(bytes[8 + i]);
    header_start = 12;
  } else {
    throw FileError(path, "unsupported .npy format version " + std::to_string(major));
  }
  if (bytes.size() < header_start + header_length) throw FileError(path, "truncated .npy header");
  const std::string dict = bytes.substr(header_start, header_length);

  NpyHeader header;
  header.data_offset = header_start + header_length;
  std::smatch match;
  if (!std::regex_search(dict, match, std::regex(R"('descr'\s*:\s*'([^']*)')")))
    throw FileError(path, "malformed .npy header (no 'descr')");
  header.descr = match[1];
  if (std::regex_search(dict, match, std::regex(R"('fortran_order'\s*:\s*(True|False))")))
    header.fortran_order = match[1] == "True";
  if (!std::regex_search(dict, match, std::regex(R"('shape'\s*:\s*\(([^)]*)\))")))
    throw FileError(path, "malformed .npy header (no 'shape')");
  const std::string shape = match[1];
  const std::regex number(R"(\d+)");
  for (auto it = std::sregex_iterator(shape.begin(), shape.end(), number);
       it != std::sregex_iterator(); ++it)
    header.shape.push_back(std::stoll(it->str()));
  return header;
}

NpyHeader read_npy_header(const fs::path& path) {
  // Version 1 headers are at most 64 KiB plus the 10-byte preamble; read a little more.
  return parse_npy_header(path, read_prefix(path, 65536 + 16));
}

cv::Mat1f read_npy_matrix(const fs::path& path) {
  const std::string bytes = read_all(path);
  const NpyHeader header = parse_npy_header(path, bytes);
  std::vector<std::int64_t> shape = header.shape;
  if (shape.size() == 3 && shape[2] == 1) shape.pop_back();
  if (shape.size() != 2)
    throw FileError(path, "expected a 2-D array (H x W), got " + std::to_string(shape.size()) +
                              " dimensions");
  if (header.descr.size() < 3) throw FileError(path, "unsupported dtype '" + header.descr + "'");
  const char order = header.descr[0];
  const char kind = header.descr[1];
  const int size = std::stoi(header.descr.substr(2));
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  const bool swap = order == '>';
#else
  const bool swap = order == '<';
#endif
  const auto rows = static_cast<int>(shape[0]);
  const auto cols = static_cast<int>(shape[1]);
  const std::size_t count = static_cast<std::size_t>(rows) * cols;
  if (bytes.size() < header.data_offset + count * size)
    throw FileError(path, "truncated .npy data");
  const char* data = bytes.data() + header.data_offset;

  auto value_at = [&](std::size_t i) -> float {
    const char* p = data + i * size;
    if (kind == 'f' && size == 4) return load_scalar<float>(p, swap);
    if (kind == 'f' && size == 8) return static_cast<float>(load_scalar<double>(p, swap));
    if (kind == 'i' && size == 2) return load_scalar<std::int16_t>(p, swap);
    if (kind == 'i' && size == 4) return static_cast<float>(load_scalar<std::int32_t>(p, swap));
    if (kind == 'u' && size == 1) return static_cast<unsigned char>(*p);
    if (kind == 'u' && size == 2) return load_scalar<std::uint16_t>(p, swap);
    throw FileError(path, "unsupported dtype '" + header.descr + "'");
  };
  cv::Mat1f matrix(rows, cols);
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      const std::size_t index = header.fortran_order ? static_cast<std::size_t>(x) * rows + y
                                                     : static_cast<std::size_t>(y) * cols + x;
      matrix(y, x) = value_at(index);
    }
  return matrix;
}

void write_npy_matrix(const fs::path& path, const cv::Mat1f& matrix) {
  std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (" +
                     std::to_string(matrix.rows) + ", " + std::to_string(matrix.cols) + "), }";
  // Pad with spaces so that the data starts on a 64-byte boundary, newline-terminated.
  const std::size_t preamble = 10;
  const std::size_t total = ((preamble + dict.size() + 1 + 63) / 64) * 64;
  dict.append(total - preamble - dict.size() - 1, ' ');
  dict.push_back('\n');
  std::string bytes(kMagic, 6);
  bytes.push_back('\x01');
  bytes.push_back('\x00');
  bytes.push_back(static_cast<char>(dict.size() & 0xFF));
  bytes.push_back(static_cast<char>((dict.size() >> 8) & 0xFF));
  bytes += dict;
  const cv::Mat1f contiguous = matrix.isContinuous() ? matrix : matrix.clone();
#if __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "write_npy_matrix assumes a little-endian host"
#endif
  bytes.append(reinterpret_cast<const char*>(contiguous.data),
               contiguous.total() * sizeof(float));
  write_file_atomically(path, bytes);
}

}  // namespace rose::data
