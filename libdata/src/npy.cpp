#include "rose/data/npy.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "rose/core/atomic_file.h"
#include "rose/core/error.h"
#include "rose/core/regular_file.h"

namespace rose::data {
namespace fs = std::filesystem;

namespace {

constexpr char kNpyMagic[] = "\x93NUMPY";

std::string read_prefix(const fs::path& path, std::size_t max_bytes) {
  core::regular_file_size(path, "a NumPy array");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::FileError(path, "cannot open");
  std::string bytes(max_bytes, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(max_bytes));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

std::string read_all(const fs::path& path) {
  core::regular_file_size(path, "a NumPy array");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::FileError(path, "cannot open");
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

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::size_t skip_spaces(const std::string& text, std::size_t at) {
  while (at < text.size() && is_space(text[at])) ++at;
  return at;
}

// Where the value of `'key':` starts in the header dictionary, or npos when the key is absent.
std::size_t find_value(const std::string& dict, const std::string& key) {
  const std::string quoted = "'" + key + "'";
  for (std::size_t at = dict.find(quoted); at != std::string::npos;
       at = dict.find(quoted, at + 1)) {
    const std::size_t colon = skip_spaces(dict, at + quoted.size());
    if (colon < dict.size() && dict[colon] == ':') return skip_spaces(dict, colon + 1);
  }
  return std::string::npos;
}

// One shape extent: decimal digits only, at most INT64_MAX.
bool parse_extent(const std::string& text, std::int64_t& value) {
  if (text.empty()) return false;
  std::uint64_t parsed = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return false;
    if (__builtin_mul_overflow(parsed, std::uint64_t{10}, &parsed) ||
        __builtin_add_overflow(parsed, static_cast<std::uint64_t>(c - '0'), &parsed))
      return false;
  }
  if (parsed > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) return false;
  value = static_cast<std::int64_t>(parsed);
  return true;
}

std::string trim(const std::string& text) {
  const std::size_t begin = skip_spaces(text, 0);
  std::size_t end = text.size();
  while (end > begin && is_space(text[end - 1])) --end;
  return text.substr(begin, end - begin);
}

// The element types read_npy_matrix converts.
enum class ElementType { kF4, kF8, kI1, kI2, kI4, kI8, kU1, kU2, kU4, kU8 };

struct Dtype {
  ElementType type = ElementType::kF4;
  std::size_t size = 0;
  bool swap = false;
};

// "<f4", ">i2", "|u1", "=f8", ...; throws "unsupported dtype" for anything else.
Dtype parse_dtype(const fs::path& path, const std::string& descr) {
  const auto unsupported = [&]() {
    return core::FileError(path, "unsupported dtype '" + descr +
                                     "' (expected float32/64 or an 8/16/32/64-bit integer)");
  };
  if (descr.size() != 3) throw unsupported();
  const char order = descr[0];
  const char kind = descr[1];
  const char size = descr[2];
  if (order != '<' && order != '>' && order != '|' && order != '=') throw unsupported();
  Dtype dtype;
  if (kind == 'f' && size == '4')
    dtype.type = ElementType::kF4;
  else if (kind == 'f' && size == '8')
    dtype.type = ElementType::kF8;
  else if (kind == 'i' && size == '1')
    dtype.type = ElementType::kI1;
  else if (kind == 'i' && size == '2')
    dtype.type = ElementType::kI2;
  else if (kind == 'i' && size == '4')
    dtype.type = ElementType::kI4;
  else if (kind == 'i' && size == '8')
    dtype.type = ElementType::kI8;
  else if (kind == 'u' && size == '1')
    dtype.type = ElementType::kU1;
  else if (kind == 'u' && size == '2')
    dtype.type = ElementType::kU2;
  else if (kind == 'u' && size == '4')
    dtype.type = ElementType::kU4;
  else if (kind == 'u' && size == '8')
    dtype.type = ElementType::kU8;
  else
    throw unsupported();
  dtype.size = static_cast<std::size_t>(size - '0');
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  dtype.swap = order == '>';
#else
  dtype.swap = order == '<';
#endif
  return dtype;
}

float element_value(const Dtype& dtype, const char* p) {
  switch (dtype.type) {
    case ElementType::kF4:
      return load_scalar<float>(p, dtype.swap);
    case ElementType::kF8:
      return static_cast<float>(load_scalar<double>(p, dtype.swap));
    case ElementType::kI1:
      return static_cast<signed char>(*p);
    case ElementType::kI2:
      return load_scalar<std::int16_t>(p, dtype.swap);
    case ElementType::kI4:
      return static_cast<float>(load_scalar<std::int32_t>(p, dtype.swap));
    case ElementType::kI8:
      return static_cast<float>(load_scalar<std::int64_t>(p, dtype.swap));
    case ElementType::kU1:
      return static_cast<unsigned char>(*p);
    case ElementType::kU2:
      return load_scalar<std::uint16_t>(p, dtype.swap);
    case ElementType::kU4:
      return static_cast<float>(load_scalar<std::uint32_t>(p, dtype.swap));
    case ElementType::kU8:
      return static_cast<float>(load_scalar<std::uint64_t>(p, dtype.swap));
  }
  return 0.0f;
}

}  // namespace

NpyHeader parse_npy_header(const fs::path& path, const std::string& bytes) {
  if (bytes.size() < 10 || bytes.compare(0, 6, kNpyMagic, 6) != 0)
    throw core::FileError(path, "not a .npy file (bad magic)");
  const int major = static_cast<unsigned char>(bytes[6]);
  std::size_t header_length = 0;
  std::size_t header_start = 0;
  if (major == 1) {
    header_length = static_cast<unsigned char>(bytes[8]) |
                    (static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8);
    header_start = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw core::FileError(path, "truncated .npy header");
    for (int i = 3; i >= 0; --i)
      header_length = (header_length << 8) | static_cast<unsigned char>(bytes[8 + i]);
    header_start = 12;
  } else {
    throw core::FileError(path, "unsupported .npy format version " + std::to_string(major));
  }
  if (bytes.size() - header_start < header_length)
    throw core::FileError(path, "truncated .npy header");
  const std::string dict = bytes.substr(header_start, header_length);

  NpyHeader header;
  header.data_offset = header_start + header_length;

  const std::size_t descr = find_value(dict, "descr");
  const std::size_t descr_end =
      descr != std::string::npos && descr < dict.size() && dict[descr] == '\''
          ? dict.find('\'', descr + 1)
          : std::string::npos;
  if (descr_end == std::string::npos)
    throw core::FileError(path, "malformed .npy header (no 'descr' string)");
  header.descr = dict.substr(descr + 1, descr_end - descr - 1);

  const std::size_t fortran = find_value(dict, "fortran_order");
  if (fortran != std::string::npos) {
    if (dict.compare(fortran, 4, "True") == 0)
      header.fortran_order = true;
    else if (dict.compare(fortran, 5, "False") == 0)
      header.fortran_order = false;
    else
      throw core::FileError(path, "malformed .npy header ('fortran_order' is not True or False)");
  }

  const std::size_t shape = find_value(dict, "shape");
  const std::size_t shape_end =
      shape != std::string::npos && shape < dict.size() && dict[shape] == '('
          ? dict.find(')', shape + 1)
          : std::string::npos;
  if (shape_end == std::string::npos)
    throw core::FileError(path, "malformed .npy header (no 'shape')");
  const std::string extents = dict.substr(shape + 1, shape_end - shape - 1);
  std::uint64_t elements = 1;
  std::size_t begin = 0;
  while (begin <= extents.size()) {
    std::size_t comma = extents.find(',', begin);
    if (comma == std::string::npos) comma = extents.size();
    const std::string text = trim(extents.substr(begin, comma - begin));
    begin = comma + 1;
    if (text.empty() && begin > extents.size()) break;  // "(2, 3)" or the trailing comma of "(2,)"
    std::int64_t extent = 0;
    if (!parse_extent(text, extent))
      throw core::FileError(path, "malformed .npy header (shape extent '" + text +
                                      "' is not a non-negative integer)");
    if (__builtin_mul_overflow(elements, static_cast<std::uint64_t>(extent), &elements))
      throw core::FileError(path,
                            "malformed .npy header (the shape has more elements than fit 64 bits)");
    header.shape.push_back(extent);
  }
  return header;
}

NpyHeader read_npy_header(const fs::path& path) {
  // Version 1 headers are at most 64 KiB plus the 10-byte preamble; read a little more.
  return parse_npy_header(path, read_prefix(path, 65536 + 16));
}

cv::Mat1f decode_npy_matrix(const fs::path& path, const std::string& bytes) {
  const NpyHeader header = parse_npy_header(path, bytes);
  std::vector<std::int64_t> shape = header.shape;
  if (shape.size() == 3 && shape[2] == 1) shape.pop_back();
  if (shape.size() != 2)
    throw core::FileError(
        path, "expected a 2-D array (H x W), got " + std::to_string(shape.size()) + " dimensions");
  const Dtype dtype = parse_dtype(path, header.descr);
  if (shape[0] == 0 || shape[1] == 0) throw core::FileError(path, "the array is empty (size 0)");
  if (shape[0] > std::numeric_limits<int>::max() || shape[1] > std::numeric_limits<int>::max())
    throw core::FileError(path, "array too large (" + std::to_string(shape[0]) + " x " +
                                    std::to_string(shape[1]) + ")");
  const auto rows = static_cast<int>(shape[0]);
  const auto cols = static_cast<int>(shape[1]);
  // The data the shape promises must be in the file before anything is allocated for it.
  std::uint64_t needed = 0;
  const bool overflow =
      __builtin_mul_overflow(static_cast<std::uint64_t>(rows), static_cast<std::uint64_t>(cols),
                             &needed) ||
      __builtin_mul_overflow(needed, static_cast<std::uint64_t>(dtype.size), &needed);
  const std::uint64_t available = bytes.size() - header.data_offset;
  if (overflow || needed > available)
    throw core::FileError(path,
                          "truncated .npy data (the shape " + std::to_string(rows) + " x " +
                              std::to_string(cols) + " of '" + header.descr + "' needs " +
                              (overflow ? std::string("more than 2^64") : std::to_string(needed)) +
                              " bytes, the file has " + std::to_string(available) + ")");
  const char* data = bytes.data() + header.data_offset;
  cv::Mat1f matrix(rows, cols);
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      const std::size_t index = header.fortran_order ? static_cast<std::size_t>(x) * rows + y
                                                     : static_cast<std::size_t>(y) * cols + x;
      matrix(y, x) = element_value(dtype, data + index * dtype.size);
    }
  return matrix;
}

cv::Mat1f read_npy_matrix(const fs::path& path) { return decode_npy_matrix(path, read_all(path)); }

void write_npy_matrix(const fs::path& path, const cv::Mat1f& matrix) {
  std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (" +
                     std::to_string(matrix.rows) + ", " + std::to_string(matrix.cols) + "), }";
  // Pad with spaces so that the data starts on a 64-byte boundary, newline-terminated.
  const std::size_t preamble = 10;
  const std::size_t total = ((preamble + dict.size() + 1 + 63) / 64) * 64;
  dict.append(total - preamble - dict.size() - 1, ' ');
  dict.push_back('\n');
  std::string bytes(kNpyMagic, 6);
  bytes.push_back('\x01');
  bytes.push_back('\x00');
  bytes.push_back(static_cast<char>(dict.size() & 0xFF));
  bytes.push_back(static_cast<char>((dict.size() >> 8) & 0xFF));
  bytes += dict;
  const cv::Mat1f contiguous = matrix.isContinuous() ? matrix : matrix.clone();
#if __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "write_npy_matrix assumes a little-endian host"
#endif
  bytes.append(reinterpret_cast<const char*>(contiguous.data), contiguous.total() * sizeof(float));
  core::write_file_atomically(path, bytes);
}

}  // namespace rose::data
