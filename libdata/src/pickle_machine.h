#pragma once

// The pickle machine behind pickled_arrays.h and pickled_tensors.h (private to libdata): the subset
// of the pickle protocol (versions 2-5) that NumPy's np.save of a dict of arrays and PyTorch's
// torch.save of a state dict emit, rebuilt as a tree of plain values. It runs no Python code:
// globals are names, and only the reconstructors below are understood (NumPy arrays and dtypes,
// _codecs.encode, collections.OrderedDict, torch._utils._rebuild_tensor_v2 and
// _rebuild_parameter, persistent ids of torch storages); anything else is rejected by name.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "rose/core/error.h"

namespace rose::data::pickle {

namespace fs = std::filesystem;

// The few Python values NumPy's pickle of a dict of arrays and PyTorch's of a state dict are made
// of.
struct Object;
using Value = std::shared_ptr<Object>;
struct Object {
  enum class Kind {
    kNone,
    kBool,
    kInt,
    kFloat,
    kString,
    kBytes,
    kTuple,
    kList,
    kDict,
    kGlobal,
    kArray,
    kDtype,
    kStorage,
    kTensor
  };
  Kind kind = Kind::kNone;
  long long integer = 0;
  double real = 0.0;
  std::string text;            // string, bytes, "module.name" of a global, dtype descr
  std::vector<Value> items;    // tuple, list; dict as key, value, key, value, ...
  char byte_order = '|';       // dtype
  Value dtype;                 // array
  std::vector<long> shape;     // array
  std::vector<double> values;  // numeric array
  std::vector<Value> objects;  // object array
  // torch: a storage is `text` (its record key), `storage_type` and `integer` elements; a tensor
  // is `dtype` (its storage), `integer` (offset), `shape` (sizes) and `strides`.
  std::string storage_type;
  std::vector<long> strides;
};

// Numeric dtypes the reader converts: kind ('f', 'i', 'u', 'b') and size in bytes.
inline bool supported_numeric_dtype(char kind, std::size_t size) {
  return (kind == 'f' && (size == 4 || size == 8)) || (kind == 'i' && (size == 4 || size == 8)) ||
         ((kind == 'u' || kind == 'b') && size == 1);
}

inline bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Latin-1 bytes from the UTF-8 text of a pickled str (how protocol 2 pickles `bytes`).
inline std::string utf8_to_latin1(const std::string& utf8) {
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

// Values a pickle may build, stack or memoise: far above what any state dict needs (a ViT-L
// checkpoint with its optimiser state builds some 10^5), far below what exhausts memory.
inline constexpr std::size_t kMaxObjects = 1'000'000;

inline constexpr const char* kAttributeHolder = "__torch__.Module";

class Unpickler {
 public:
  Unpickler(const fs::path& path, const std::string& bytes) : path_(path), bytes_(bytes) {}
  Unpickler(const Unpickler&) = delete;
  Unpickler& operator=(const Unpickler&) = delete;
  // Objects may refer to each other in cycles (a list appended to itself through the memo) or
  // nest deeply; cutting every reference while `all_` still owns each object frees them all
  // without leaks and without recursion.
  ~Unpickler() {
    for (const Value& object : all_) {
      object->items.clear();
      object->objects.clear();
      object->dtype.reset();
    }
  }

  Value run() {
    while (true) {
      const auto opcode = static_cast<unsigned char>(byte());
      switch (opcode) {
        case 0x80:
          byte();
          break;  // PROTO
        case 0x95:
          take(8);
          break;  // FRAME
        case '.':
          return pop();  // STOP
        case '(':
          marks_.push_back(stack_.size());
          break;
        case 'N':
          push(make(Object::Kind::kNone));
          break;
        case 0x88:
          push_bool(true);
          break;
        case 0x89:
          push_bool(false);
          break;
        case 'K':
          push_int(static_cast<unsigned char>(byte()));
          break;
        case 'M':
          push_int(little_endian(2));
          break;
        case 'J':
          push_int(static_cast<std::int32_t>(little_endian(4)));
          break;
        case 0x8a:
          push_int(signed_little_endian(static_cast<unsigned char>(byte())));
          break;
        case 'G':
          push_float();
          break;
        case 'X':
          push_text(Object::Kind::kString, little_endian(4));
          break;
        case 0x8c:
          push_text(Object::Kind::kString, static_cast<unsigned char>(byte()));
          break;
        case 0x8d:
          push_text(Object::Kind::kString, little_endian(8));
          break;
        case 'U':
          push_text(Object::Kind::kBytes, static_cast<unsigned char>(byte()));
          break;
        case 'T':
          push_text(Object::Kind::kBytes, little_endian(4));
          break;
        case 'C':
          push_text(Object::Kind::kBytes, static_cast<unsigned char>(byte()));
          break;
        case 'B':
          push_text(Object::Kind::kBytes, little_endian(4));
          break;
        case 0x8e:
          push_text(Object::Kind::kBytes, little_endian(8));
          break;
        case 0x96:
          push_text(Object::Kind::kBytes, little_endian(8));
          break;  // BYTEARRAY8
        case 'c':
          push_global_from_lines();
          break;
        case 0x93:
          push_stack_global();
          break;
        case 'q':
          memo(static_cast<unsigned char>(byte()));
          break;
        case 'r':
          memo(little_endian(4));
          break;
        case 0x94:
          memo(memo_.size());
          break;
        case 'h':
          recall(static_cast<unsigned char>(byte()));
          break;
        case 'j':
          recall(little_endian(4));
          break;
        case ')':
          push(make(Object::Kind::kTuple));
          break;
        case 0x85:
          push_tuple(1);
          break;
        case 0x86:
          push_tuple(2);
          break;
        case 0x87:
          push_tuple(3);
          break;
        case 't':
          push_tuple(items_since_mark().size(), true);
          break;
        case ']':
          push(make(Object::Kind::kList));
          break;
        case 'l':
          push_collection(Object::Kind::kList);
          break;
        case '}':
          push(make(Object::Kind::kDict));
          break;
        case 'd':
          push_collection(Object::Kind::kDict);
          break;
        case 'a':
          append_items({pop()});
          break;
        case 'e':
          append_items(take_since_mark());
          break;
        case 's': {
          Value v = pop();
          Value k = pop();
          append_items({k, v});
          break;
        }
        case 'u':
          append_items(take_since_mark());
          break;
        case 'R':
          reduce();
          break;
        case 'b':
          build();
          break;
        case 0x81:
          new_object();
          break;  // NEWOBJ
        case 'Q':
          persistent_load();
          break;  // BINPERSID
        default:
          fail("unsupported pickle opcode 0x" + hex(opcode) + " at byte " +
               std::to_string(position_ - 1));
      }
    }
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw core::FileError(path_, problem);
  }

  Value make(Object::Kind kind) {
    if (all_.size() >= kMaxObjects)
      fail("the pickle builds more than " + std::to_string(kMaxObjects) + " objects (the limit)");
    auto value = std::make_shared<Object>();
    value->kind = kind;
    all_.push_back(value);
    return value;
  }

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

  void push(Value value) {
    if (stack_.size() >= kMaxObjects)
      fail("the pickle stacks more than " + std::to_string(kMaxObjects) + " values (the limit)");
    stack_.push_back(std::move(value));
  }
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
  // The memo is keyed by index, not a vector sized by it: LONG_BINPUT takes any 32-bit index.
  void memo(std::size_t index) {
    if (stack_.empty()) fail("corrupt pickle (memo of an empty stack)");
    if (memo_.size() >= kMaxObjects && !memo_.count(index))
      fail("the pickle memoises more than " + std::to_string(kMaxObjects) + " values (the limit)");
    memo_[index] = stack_.back();
  }
  void recall(std::size_t index) {
    const auto it = memo_.find(index);
    if (it == memo_.end()) fail("corrupt pickle (unknown memo entry)");
    push(it->second);
  }
  std::vector<Value> items_since_mark() {
    if (marks_.empty()) fail("corrupt pickle (no mark)");
    if (marks_.back() > stack_.size()) fail("corrupt pickle (the stack was popped below a mark)");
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
    } else if (name == "collections.OrderedDict") {
      // OrderedDict() then SETITEMS, or OrderedDict([(key, value), ...]).
      Value dict = make(Object::Kind::kDict);
      if (!arguments->items.empty() && arguments->items[0]->kind == Object::Kind::kList)
        for (const Value& pair : arguments->items[0]->items)
          if (pair->kind == Object::Kind::kTuple && pair->items.size() == 2)
            dict->items.insert(dict->items.end(), pair->items.begin(), pair->items.end());
      push(dict);
    } else if (name == "torch._utils._rebuild_tensor_v2" && arguments->items.size() >= 4) {
      push(rebuild_tensor(arguments->items));
    } else if (name == "torch._utils._rebuild_parameter" && !arguments->items.empty() &&
               arguments->items[0]->kind == Object::Kind::kTensor) {
      push(arguments->items[0]);
    } else if (name == "_codecs.encode" && !arguments->items.empty()) {
      Value bytes = make(Object::Kind::kBytes);
      bytes->text = utf8_to_latin1(arguments->items[0]->text);
      push(bytes);
    } else {
      fail("unsupported pickled object '" + name +
           "' (only NumPy arrays and PyTorch tensors in dicts are read)");
    }
  }

  // ('storage', torch.<Type>Storage, key, location, elements): a record of the archive.
  void persistent_load() {
    const Value id = pop();
    const auto& fields = id->items;
    if (id->kind != Object::Kind::kTuple || fields.size() < 5 ||
        fields[0]->kind != Object::Kind::kString || fields[0]->text != "storage" ||
        fields[1]->kind != Object::Kind::kGlobal || fields[2]->kind != Object::Kind::kString ||
        fields[4]->kind != Object::Kind::kInt || fields[4]->integer < 0)
      fail("unsupported persistent id (only torch storages are read)");
    Value storage = make(Object::Kind::kStorage);
    const std::string& type = fields[1]->text;
    storage->storage_type = type.substr(type.rfind('.') + 1);
    storage->text = fields[2]->text;
    storage->integer = fields[4]->integer;
    push(storage);
  }

  // _rebuild_tensor_v2(storage, offset, sizes, strides, requires_grad, hooks[, metadata])
  Value rebuild_tensor(const std::vector<Value>& arguments) {
    const auto integers = [&](const Value& tuple, const char* what) {
      if (tuple->kind != Object::Kind::kTuple) fail(std::string("corrupt tensor ") + what);
      std::vector<long> values;
      for (const Value& item : tuple->items) {
        if (item->kind != Object::Kind::kInt) fail(std::string("corrupt tensor ") + what);
        values.push_back(static_cast<long>(item->integer));
      }
      return values;
    };
    if (arguments[0]->kind != Object::Kind::kStorage || arguments[1]->kind != Object::Kind::kInt)
      fail("corrupt tensor (no storage or offset)");
    Value tensor = make(Object::Kind::kTensor);
    tensor->dtype = arguments[0];
    tensor->integer = arguments[1]->integer;
    tensor->shape = integers(arguments[2], "sizes");
    tensor->strides = integers(arguments[3], "strides");
    return tensor;
  }

  // cls(*arguments) of the one class whose state is plain: the attribute holder LibTorch's
  // serialize::OutputArchive writes (the toolkit's checkpoints before format 2). Its code, if the
  // archive carries any, is never run: the object is read as the dict of its attributes.
  void new_object() {
    const Value arguments = pop();
    const Value type = pop();
    if (type->kind != Object::Kind::kGlobal || type->text != kAttributeHolder)
      fail("unsupported pickled object '" + type->text + "' (no Python class is instantiated)");
    Value holder = make(Object::Kind::kDict);
    holder->text = kAttributeHolder;
    push(holder);
  }

  void build() {
    const Value state = pop();
    if (stack_.empty()) fail("corrupt pickle (BUILD without an object)");
    Object& target = *stack_.back();
    if (target.kind == Object::Kind::kDict && target.text == kAttributeHolder) {
      if (state->kind != Object::Kind::kDict)
        fail("unsupported state of a '" + std::string(kAttributeHolder) +
             "' object (not a dict of attributes: the archive's own code would build it)");
      target.items = state->items;
      return;
    }
    if (target.kind == Object::Kind::kDict) return;  // an OrderedDict's attributes (_metadata)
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
    std::uint64_t elements = 1;
    target.shape.clear();
    for (const Value& extent : s[offset]->items) {
      if (extent->kind != Object::Kind::kInt || extent->integer < 0)
        fail("corrupt pickle (an ndarray extent is not a non-negative integer)");
      if (__builtin_mul_overflow(elements, static_cast<std::uint64_t>(extent->integer), &elements))
        fail("corrupt pickle (the ndarray shape overflows)");
      target.shape.push_back(static_cast<long>(extent->integer));
    }
    target.dtype = s[offset + 1];
    const bool fortran = s[offset + 2]->integer != 0;
    const Value& data = s[offset + 3];
    if (data->kind == Object::Kind::kList) {
      target.objects = data->items;
    } else {
      decode_numeric(target, data->text);
      if (target.values.size() != elements)
        fail("corrupt pickle (the ndarray shape does not match its data: " +
             std::to_string(elements) + " elements declared, " +
             std::to_string(target.values.size()) + " stored)");
      if (fortran && target.shape.size() == 2) transpose_from_fortran(target);
    }
  }

  void decode_numeric(Object& array, const std::string& raw) {
    if (!array.dtype || array.dtype->kind != Object::Kind::kDtype) fail("array without dtype");
    const std::string& descr = array.dtype->text;
    // "f8", "i4", "u1", ...: one kind letter and a one-digit size, checked before any copy.
    const char kind = descr.size() == 2 ? descr[0] : '?';
    const std::size_t size =
        descr.size() == 2 && descr[1] >= '1' && descr[1] <= '8' ? std::size_t(descr[1] - '0') : 0;
    if (!supported_numeric_dtype(kind, size)) fail("unsupported array dtype '" + descr + "'");
    if (raw.size() % size != 0)
      fail("corrupt pickle (array data of " + std::to_string(raw.size()) +
           " bytes is not a whole number of '" + descr + "' elements)");
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    const bool swap = array.dtype->byte_order == '>';
#else
    const bool swap = array.dtype->byte_order == '<';
#endif
    const std::size_t count = raw.size() / static_cast<std::size_t>(size);
    // One memoised buffer reused by many arrays must not decode to more numbers than the stream
    // has bytes (each number of a genuine stream costs at least one of them).
    if (count > decode_budget_)
      fail("corrupt pickle (its arrays decode to more numbers than it has bytes)");
    decode_budget_ -= count;
    array.values.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      char element[8];
      std::memcpy(element, raw.data() + i * size, size);
      if (swap) std::reverse(element, element + size);
      double value = 0.0;
      if (kind == 'f' && size == 8) {
        double v;
        std::memcpy(&v, element, 8);
        value = v;
      } else if (kind == 'f' && size == 4) {
        float v;
        std::memcpy(&v, element, 4);
        value = v;
      } else if (kind == 'i' && size == 8) {
        std::int64_t v;
        std::memcpy(&v, element, 8);
        value = static_cast<double>(v);
      } else if (kind == 'i' && size == 4) {
        std::int32_t v;
        std::memcpy(&v, element, 4);
        value = v;
      } else if ((kind == 'u' || kind == 'b') && size == 1)
        value = static_cast<unsigned char>(element[0]);
      else
        fail("unsupported array dtype '" + descr + "'");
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
  std::unordered_map<std::size_t, Value> memo_;
  std::vector<Value> all_;  // every object made, see the destructor
  std::size_t decode_budget_ = bytes_.size();
};

}  // namespace rose::data::pickle
