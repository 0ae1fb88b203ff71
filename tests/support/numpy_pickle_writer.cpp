#include "numpy_pickle_writer.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace rose::testing {

namespace {

class PickleWriter {
 public:
  explicit PickleWriter(int protocol) : protocol_(protocol) {}

  std::string finish() {
    out_ += '.';
    std::string stream = "\x80" + std::string(1, static_cast<char>(protocol_));
    if (protocol_ >= 4) {
      // One frame holding everything (NumPy's pickles of small objects are framed like this).
      std::string length(8, '\0');
      std::uint64_t n = out_.size();
      for (int i = 0; i < 8; ++i) length[i] = static_cast<char>((n >> (8 * i)) & 0xFF);
      stream += "\x95" + length;
    }
    return stream + out_;
  }

  void global(const std::string& module, const std::string& name) {
    const std::string key = module + "." + name;
    const auto known = memo_.find(key);
    if (known != memo_.end()) {
      out_ += 'h';
      out_ += static_cast<char>(known->second);
      return;
    }
    if (protocol_ >= 4) {
      string(module);
      string(name);
      out_ += '\x93';
    } else {
      out_ += "c" + module + "\n" + name + "\n";
    }
    memoize(key);
  }

  void string(const std::string& text) {
    if (protocol_ >= 4 && text.size() < 256) {
      out_ += '\x8c';
      out_ += static_cast<char>(text.size());
    } else {
      out_ += 'X';
      out_ += u32(static_cast<std::uint32_t>(text.size()));
    }
    out_ += text;
  }

  void bytes(const std::string& data) {
    if (protocol_ == 2) {
      // Protocol 2 has no bytes type: _codecs.encode(<latin-1 text>, 'latin1').
      global("_codecs", "encode");
      std::string utf8;
      for (unsigned char c : data) {
        if (c < 0x80) {
          utf8 += static_cast<char>(c);
        } else {
          utf8 += static_cast<char>(0xC0 | (c >> 6));
          utf8 += static_cast<char>(0x80 | (c & 0x3F));
        }
      }
      string(utf8);
      string("latin1");
      out_ += '\x86';
      out_ += 'R';
      return;
    }
    if (data.size() < 256) {
      out_ += 'C';
      out_ += static_cast<char>(data.size());
    } else {
      out_ += 'B';
      out_ += u32(static_cast<std::uint32_t>(data.size()));
    }
    out_ += data;
  }

  void small_int(int value) {
    if (value >= 0 && value < 256) {
      out_ += 'K';
      out_ += static_cast<char>(value);
    } else {
      out_ += 'J';
      out_ += u32(static_cast<std::uint32_t>(value));
    }
  }

  void raw(const std::string& opcodes) { out_ += opcodes; }

  // Starts _reconstruct(ndarray, (0,), b'b') and leaves the array on the stack.
  void empty_array() {
    global("numpy.core.multiarray", "_reconstruct");
    global("numpy", "ndarray");
    small_int(0);
    raw("\x85");
    bytes("b");
    raw("\x87R");
  }

  void dtype(const std::string& descr, char byte_order) {
    global("numpy", "dtype");
    string(descr);
    raw("\x89\x88\x87R(");
    small_int(3);
    string(std::string(1, byte_order));
    raw("NNN");
    small_int(-1);
    small_int(-1);
    small_int(descr == "O8" ? 63 : 0);
    raw("tb");
  }

 private:
  static std::string u32(std::uint32_t value) {
    std::string text(4, '\0');
    for (int i = 0; i < 4; ++i) text[i] = static_cast<char>((value >> (8 * i)) & 0xFF);
    return text;
  }

  void memoize(const std::string& key) {
    const int index = static_cast<int>(memo_.size());
    memo_[key] = index;
    if (protocol_ >= 4) {
      out_ += '\x94';
    } else {
      out_ += 'q';
      out_ += static_cast<char>(index);
    }
  }

  int protocol_;
  std::string out_;
  std::map<std::string, int> memo_;
};

std::string array_bytes(const TestArray& array) {
  std::vector<double> ordered = array.values;
  if (array.fortran_order && array.shape.size() == 2) {
    const long rows = array.shape[0], cols = array.shape[1];
    for (long y = 0; y < rows; ++y)
      for (long x = 0; x < cols; ++x) ordered[x * rows + y] = array.values[y * cols + x];
  }
  std::string data(ordered.size() * 8, '\0');
  for (std::size_t i = 0; i < ordered.size(); ++i) {
    char element[8];
    std::memcpy(element, &ordered[i], 8);
    if (array.big_endian) std::reverse(element, element + 8);
    std::memcpy(&data[i * 8], element, 8);
  }
  return data;
}

}  // namespace

std::string numpy_saved_dict(const std::map<std::string, TestArray>& arrays, int protocol) {
  PickleWriter pickle(protocol);
  pickle.empty_array();
  pickle.raw("(");
  pickle.small_int(1);
  pickle.raw(")");
  pickle.dtype("O8", '|');
  pickle.raw("\x89]}(");
  for (const auto& [key, array] : arrays) {
    pickle.string(key);
    pickle.empty_array();
    pickle.raw("(");
    pickle.small_int(1);
    pickle.raw("(");
    for (long extent : array.shape) pickle.small_int(static_cast<int>(extent));
    pickle.raw("t");
    pickle.dtype("f8", array.big_endian ? '>' : '<');
    pickle.raw(array.fortran_order ? "\x88" : "\x89");
    pickle.bytes(array_bytes(array));
    pickle.raw("tb");
  }
  pickle.raw("uatb");
  const std::string stream = pickle.finish();

  std::string header = "{'descr': '|O', 'fortran_order': False, 'shape': (), }";
  const std::size_t total = ((10 + header.size() + 1 + 63) / 64) * 64;
  header.append(total - 10 - header.size() - 1, ' ');
  header += '\n';
  std::string npy = "\x93NUMPY";
  npy += '\x01';
  npy += '\x00';
  npy += static_cast<char>(header.size() & 0xFF);
  npy += static_cast<char>(header.size() >> 8);
  return npy + header + stream;
}

}  // namespace rose::testing
