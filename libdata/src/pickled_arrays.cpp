#include "rose/data/pickled_arrays.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>

#include "rose/data/error.h"
#include "rose/data/npy.h"

namespace rose::data {
namespace fs = std::filesystem;

namespace {

// The few Python values NumPy's pickle of a dict of arrays is made of.
struct Object;
using Value = std::shared_ptr<Object>;
struct Object {
  enum class Kind { kNone, kBool, kInt, kFloat, kString, kBytes, kTuple, kList, kDict, kGlobal,
                    kArray, kDtype };
  Kind kind = Kind::kNone;
  long long integer = 0;
  double real = 0.0;
  std::string text;             // string, bytes, "module.name" of a global, dtype descr
  std::vector<Value> items;     // tuple, list; dict as key, value, key, value, ...
  char byte_order = '|';        // dtype
  Value dtype;                  // array
  std::vector<long> shape;      // array
  std::vector<double> values;   // numeric array
  std::vector<Value> objects;   // object array
};

Value make(Object::Kind kind) {
  auto value = std::make_shared<Object>();
  value->kind = kind;
  return value;
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Latin-1 bytes from the UTF-8 text of a pickled str (how protocol 2 pickles `bytes`).
std::string utf8_to_latin1(const std::string& utf8) {
  std::string bytes;
  for (std::size_t i = 0; i < utf8.size(); ++i) {
    const auto c = static_cast<unsigned char>(utf8[i]);
    if (c < 0x80) {
      bytes.push_back(static_cast<char>(c));
    } else if ((c & 0xE0) == 0xC0 && i + 1 < utf8.size()) {
      bytes.push_back(static_cast<char>(((c & 0x1F) << 6) | (utf8[++i] & 0x3F)));
    }
  }
  return bytes;
}

class Unpickler {
 public:
  Unpickler(const fs::path& path, const std::string& bytes) : path_(path), bytes_(bytes) {}

  Value run() {
    while (true) {
      const auto opcode = static_cast<unsigned char>(byte());
      switch (opcode) {
        case 0x80: byte(); break;                      // PROTO
        case 0x95: take(8); break;                     // FRAME
        case '.': return pop();                        // STOP
        case '(': marks_.push_back(stack_.size()); break;
        case 'N': push(make(Object::Kind::kNone)); break;
        case 0x88: push_bool(true); break;
        case 0x89: push_bool(false); break;
        case 'K': push_int(static_cast<unsigned char>(byte())); break;
        case 'M': push_int(little_endian(2)); break;
        case 'J': push_int(static_cast<std::int32_t>(little_endian(4))); break;
        case 0x8a: push_int(signed_little_endian(static_cast<unsigned char>(byte()))); break;
        case 'G': push_float(); break;
        case 'X': push_text(Object::Kind::kString, little_endian(4)); break;
        case 0x8c: push_text(Object::Kind::kString, static_cast<unsigned char>(byte())); break;
        case 0x8d: push_text(Object::Kind::kString, little_endian(8)); break;
        case 'U': push_text(Object::Kind::kBytes, static_cast<unsigned char>(byte())); break;
        case 'T': push_text(Object::Kind::kBytes, little_endian(4)); break;
        case 'C': push_text(Object::Kind::kBytes, static_cast<unsigned char>(byte())); break;
        case 'B': push_text(Object::Kind::kBytes, little_endian(4)); break;
        case 0x8e: push_text(Object::Kind::kBytes, little_endian(8)); break;
        case 0x96: push_text(Object::Kind::kBytes, little_endian(8)); break;  // BYTEARRAY8
        case 'c': push_global_from_lines(); break;
        case 0x93: push_stack_global(); break;
        case 'q': memo(static_cast<unsigned char>(byte())); break;
        case 'r': memo(little_endian(4)); break;
        case 0x94: memo(memo_.size()); break;
        case 'h': recall(static_cast<unsigned char>(byte())); break;
        case 'j': recall(little_endian(4)); break;
        case ')': push(make(Object::Kind::kTuple)); break;
        case 0x85: push_tuple(1); break;
        case 0x86: push_tuple(2); break;
        case 0x87: push_tuple(3); break;
        case 't': push_tuple(items_since_mark().size(), true); break;
        case ']': push(make(Object::Kind::kList)); break;
        case 'l': push_collection(Object::Kind::kList); break;
        case '}': push(make(Object::Kind::kDict)); break;
        case 'd': push_collection(Object::Kind::kDict); break;
        case 'a': append_items({pop()}); break;
        case 'e': append_items(take_since_mark()); break;
        case 's': { Value v = pop(); Value k = pop(); append_items({k, v}); break; }
        case 'u': append_items(take_since_mark()); break;
        case 'R': reduce(); break;
        case 'b': build(); break;
        default:
          fail("unsupported pickle opcode 0x" + hex(opcode) + " at byte " +
               std::to_string(position_ - 1));
      }
    }
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const { throw FileError(path_, problem); }

  static std::string hex(unsigned value) {
    std::ostringstream out;
    out << std::hex << value;
    return out.str();
  }

  char byte() {
    if (position_ >= bytes_.size()) fail("truncated pickle data");
    return bytes_[position_++];
  }
  std::string take(std::size_t count) {
    if (bytes_.size() - position_ < count) fail("truncated pickle data");
    std::string out = bytes_.substr(position_, count);
    position_ += count;
    return out;
  }
  std::size_t little_endian(int count) {
    const std::string raw = take(static_cast<std::size_t>(count));
    std::size_t value = 0;
    for (int i = count - 1; i >= 0; --i) value = (value << 8) | static_cast<unsigned char>(raw[i]);
    return value;
  }
  long long signed_little_endian(int count) {
    if (count == 0) return 0;
    if (count > 8) fail("pickled integer too large");
    const std::string raw = take(static_cast<std::size_t>(count));
    unsigned long long value = 0;
    for (int i = count - 1; i >= 0; --i) value = (value << 8) | static_cast<unsigned char>(raw[i]);
    if (count < 8 && (static_cast<unsigned char>(raw[count - 1]) & 0x80))
      value |= ~0ULL << (8 * count);
    return static_cast<long long>(value);
  }
  std::string line() {
    const std::size_t end = bytes_.find('\n', position_);
    if (end == std::string::npos) fail("truncated pickle data");
    std::string out = bytes_.substr(position_, end - position_);
    position_ = end + 1;
    return out;
  }

  void push(Value value) { stack_.push_back(std::move(value)); }
  Value pop() {
    if (stack_.empty()) fail("corrupt pickle (stack underflow)");
    Value value = stack_.back();
    stack_.pop_back();
    return value;
  }
  void push_bool(bool value) {
    Value v = make(Object::Kind::kBool);
    v->integer = value;
    push(v);
  }
  void push_int(long long value) {
    Value v = make(Object::Kind::kInt);
    v->integer = value;
    push(v);
  }
  void push_float() {
    const std::string raw = take(8);
    unsigned long long bits = 0;
    for (int i = 0; i < 8; ++i) bits = (bits << 8) | static_cast<unsigned char>(raw[i]);
    Value v = make(Object::Kind::kFloat);
    std::memcpy(&v->real, &bits, 8);
    push(v);
  }
  void push_text(Object::Kind kind, std::size_t length) {
    Value v = make(kind);
    v->text = take(length);
    push(v);
  }
  void push_global(const std::string& module, const std::string& name) {
    Value v = make(Object::Kind::kGlobal);
    v->text = module + "." + name;
    push(v);
  }
  void push_global_from_lines() {
    const std::string module = line();
    push_global(module, line());
  }
  void push_stack_global() {
    const Value name = pop();
    const Value module = pop();
    push_global(module->text, name->text);
  }
  void memo(std::size_t index) {
    if (stack_.empty()) fail("corrupt pickle (memo of an empty stack)");
    if (memo_.size() <= index) memo_.resize(index + 1);
    memo_[index] = stack_.back();
  }
  void recall(std::size_t index) {
    if (index >= memo_.size() || !memo_[index]) fail("corrupt pickle (unknown memo entry)");
    push(memo_[index]);
  }
  std::vector<Value> items_since_mark() {
    if (marks_.empty()) fail("corrupt pickle (no mark)");
    return {stack_.begin() + static_cast<long>(marks_.back()), stack_.end()};
  }
  std::vector<Value> take_since_mark() {
    std::vector<Value> items = items_since_mark();
    stack_.resize(marks_.back());
    marks_.pop_back();
    return items;
  }
  void push_tuple(std::size_t count, bool from_mark = false) {
    Value tuple = make(Object::Kind::kTuple);
    if (from_mark) {
      tuple->items = take_since_mark();
    } else {
      if (stack_.size() < count) fail("corrupt pickle (stack underflow)");
      tuple->items.assign(stack_.end() - static_cast<long>(count), stack_.end());
      stack_.resize(stack_.size() - count);
    }
    push(tuple);
  }
  void push_collection(Object::Kind kind) {
    Value collection = make(kind);
    collection->items = take_since_mark();
    push(collection);
  }
  void append_items(const std::vector<Value>& items) {
    if (stack_.empty()) fail("corrupt pickle (append to nothing)");
    Object& target = *stack_.back();
    if (target.kind != Object::Kind::kList && target.kind != Object::Kind::kDict)
      fail("corrupt pickle (append to a non-collection)");
    target.items.insert(target.items.end(), items.begin(), items.end());
  }

  void reduce() {
    const Value arguments = pop();
    const Value callable = pop();
    if (callable->kind != Object::Kind::kGlobal || arguments->kind != Object::Kind::kTuple)
      fail("corrupt pickle (REDUCE without a global and a tuple)");
    const std::string& name = callable->text;
    if (ends_with(name, "multiarray._reconstruct")) {
      push(make(Object::Kind::kArray));
    } else if (name == "numpy.dtype" && !arguments->items.empty()) {
      Value dtype = make(Object::Kind::kDtype);
      dtype->text = arguments->items[0]->text;
      if (!dtype->text.empty() && std::strchr("<>|=", dtype->text[0])) {
        dtype->byte_order = dtype->text[0];
        dtype->text.erase(0, 1);
      }
      push(dtype);
    } else if (ends_with(name, "multiarray.scalar") && arguments->items.size() == 2) {
      Value array = make(Object::Kind::kArray);
      array->dtype = arguments->items[0];
      decode_numeric(*array, arguments->items[1]->text);
      push(array);
    } else if (name == "_codecs.encode" && !arguments->items.empty()) {
      Value bytes = make(Object::Kind::kBytes);
      bytes->text = utf8_to_latin1(arguments->items[0]->text);
      push(bytes);
    } else {
      fail("unsupported pickled object '" + name + "' (only NumPy arrays in a dict are read)");
    }
  }

  void build() {
    const Value state = pop();
    if (stack_.empty()) fail("corrupt pickle (BUILD without an object)");
    Object& target = *stack_.back();
    if (state->kind != Object::Kind::kTuple) fail("corrupt pickle (BUILD state is not a tuple)");
    const auto& s = state->items;
    if (target.kind == Object::Kind::kDtype) {
      if (s.size() > 1 && s[1]->kind == Object::Kind::kString && !s[1]->text.empty())
        target.byte_order = s[1]->text[0];
      return;
    }
    if (target.kind != Object::Kind::kArray) fail("unsupported pickled object state");
    // ndarray state: ([version,] shape, dtype, is_fortran, data)
    const std::size_t offset = s.size() == 5 ? 1 : 0;
    if (s.size() < 4 + offset) fail("corrupt pickle (short ndarray state)");
    for (const Value& extent : s[offset]->items) target.shape.push_back(static_cast<long>(extent->integer));
    target.dtype = s[offset + 1];
    const bool fortran = s[offset + 2]->integer != 0;
    const Value& data = s[offset + 3];
    if (data->kind == Object::Kind::kList) {
      target.objects = data->items;
    } else {
      decode_numeric(target, data->text);
      if (fortran && target.shape.size() == 2) transpose_from_fortran(target);
    }
  }

  void decode_numeric(Object& array, const std::string& raw) const {
    if (!array.dtype || array.dtype->kind != Object::Kind::kDtype) fail("array without dtype");
    const std::string& descr = array.dtype->text;
    const char kind = descr.empty() ? '?' : descr[0];
    const int size = descr.size() > 1 ? std::atoi(descr.c_str() + 1) : 0;
    if (size <= 0 || raw.size() % static_cast<std::size_t>(size) != 0)
      fail("unsupported or inconsistent array dtype '" + descr + "'");
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    const bool swap = array.dtype->byte_order == '>';
#else
    const bool swap = array.dtype->byte_order == '<';
#endif
    const std::size_t count = raw.size() / static_cast<std::size_t>(size);
    array.values.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      char element[8];
      std::memcpy(element, raw.data() + i * size, static_cast<std::size_t>(size));
      if (swap) std::reverse(element, element + size);
      double value = 0.0;
      if (kind == 'f' && size == 8) { double v; std::memcpy(&v, element, 8); value = v; }
      else if (kind == 'f' && size == 4) { float v; std::memcpy(&v, element, 4); value = v; }
      else if (kind == 'i' && size == 8) { std::int64_t v; std::memcpy(&v, element, 8); value = static_cast<double>(v); }
      else if (kind == 'i' && size == 4) { std::int32_t v; std::memcpy(&v, element, 4); value = v; }
      else if ((kind == 'u' || kind == 'b') && size == 1) value = static_cast<unsigned char>(element[0]);
      else fail("unsupported array dtype '" + descr + "'");
      array.values[i] = value;
    }
  }

  static void transpose_from_fortran(Object& array) {
    const long rows = array.shape[0];
    const long cols = array.shape[1];
    std::vector<double> c_order(array.values.size());
    for (long y = 0; y < rows; ++y)
      for (long x = 0; x < cols; ++x) c_order[y * cols + x] = array.values[x * rows + y];
    array.values = std::move(c_order);
  }

  const fs::path& path_;
  const std::string& bytes_;
  std::size_t position_ = 0;
  std::vector<Value> stack_;
  std::vector<std::size_t> marks_;
  std::vector<Value> memo_;
};

NumericArray to_numeric(const fs::path& path, const std::string& key, const Value& value) {
  NumericArray array;
  switch (value->kind) {
    case Object::Kind::kArray:
      if (!value->objects.empty()) throw FileError(path, "entry '" + key + "' is not numeric");
      array.shape = value->shape;
      array.values = value->values;
      return array;
    case Object::Kind::kFloat: array.values = {value->real}; return array;
    case Object::Kind::kInt: array.values = {static_cast<double>(value->integer)}; return array;
    case Object::Kind::kList:
    case Object::Kind::kTuple:
      for (const Value& item : value->items) {
        NumericArray element = to_numeric(path, key, item);
        array.values.insert(array.values.end(), element.values.begin(), element.values.end());
      }
      array.shape = {static_cast<long>(array.values.size())};
      return array;
    default:
      throw FileError(path, "entry '" + key + "' is not numeric");
  }
}

}  // namespace

NumericArrayDict parse_pickled_array_dict(const fs::path& path, const std::string& pickle) {
  Unpickler unpickler(path, pickle);
  Value root = unpickler.run();
  // np.save wraps the dict in a 0-d object array.
  if (root->kind == Object::Kind::kArray && root->objects.size() == 1) root = root->objects[0];
  if (root->kind != Object::Kind::kDict) throw FileError(path, "the pickle does not hold a dict");
  NumericArrayDict result;
  for (std::size_t i = 0; i + 1 < root->items.size(); i += 2) {
    const Value& key = root->items[i];
    if (key->kind != Object::Kind::kString) continue;
    result[key->text] = to_numeric(path, key->text, root->items[i + 1]);
  }
  return result;
}

NumericArrayDict read_pickled_array_dict(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::error_code ec;
    throw FileError(path, fs::exists(path, ec) ? "cannot open" : "file does not exist");
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();
  const NpyHeader header = parse_npy_header(path, bytes);
  if (header.descr != "|O")
    throw FileError(path, "expected a pickled object array (dtype |O), got '" + header.descr + "'");
  return parse_pickled_array_dict(path, bytes.substr(header.data_offset));
}

}  // namespace rose::data
