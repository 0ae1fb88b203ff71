#include "rose/data/pickled_arrays.h"

#include <fstream>

#include "pickle_machine.h"
#include "rose/core/error.h"
#include "rose/data/npy.h"

namespace rose::data {
namespace fs = std::filesystem;

namespace {

using pickle::Object;
using pickle::Unpickler;
using pickle::Value;

// Limits that keep a hostile stream from exhausting the stack or memory: lists and tuples nest at
// most kMaxNesting deep inside a dict entry, and all entries together expand to at most as many
// numbers as the pickle has bytes (each number of a genuine stream costs at least one byte of it;
// a memoised list repeated inside itself level after level would otherwise blow up).
constexpr int kMaxNesting = 32;

// `budget`: how many more numbers the entry may hold; `depth`: list/tuple nesting so far.
NumericArray to_numeric(const fs::path& path, const std::string& key, const Value& value,
                        std::size_t& budget, int depth = 0) {
  if (depth > kMaxNesting)
    throw core::FileError(path, "entry '" + key + "' is nested more than " +
                                    std::to_string(kMaxNesting) + " levels deep");
  NumericArray array;
  const auto spend = [&](std::size_t count) {
    if (count > budget)
      throw core::FileError(
          path, "entry '" + key + "' expands to more numbers than the pickle has bytes");
    budget -= count;
  };
  // Every visit costs one, even of an empty list: a list shared through the memo at every level
  // would otherwise be walked 2^depth times.
  spend(1);
  switch (value->kind) {
    case Object::Kind::kArray:
      if (!value->objects.empty())
        throw core::FileError(path, "entry '" + key + "' is not numeric");
      spend(value->values.size());
      array.shape = value->shape;
      array.values = value->values;
      return array;
    case Object::Kind::kFloat:
      spend(1);
      array.values = {value->real};
      return array;
    case Object::Kind::kInt:
      spend(1);
      array.values = {static_cast<double>(value->integer)};
      return array;
    case Object::Kind::kList:
    case Object::Kind::kTuple:
      for (const Value& item : value->items) {
        NumericArray element = to_numeric(path, key, item, budget, depth + 1);
        array.values.insert(array.values.end(), element.values.begin(), element.values.end());
      }
      array.shape = {static_cast<long>(array.values.size())};
      return array;
    default:
      throw core::FileError(path, "entry '" + key + "' is not numeric");
  }
}

}  // namespace

NumericArrayDict parse_pickled_array_dict(const fs::path& path, const std::string& pickle) {
  Unpickler unpickler(path, pickle);
  Value root = unpickler.run();
  // np.save wraps the dict in a 0-d object array.
  if (root->kind == Object::Kind::kArray && root->objects.size() == 1) root = root->objects[0];
  if (root->kind != Object::Kind::kDict)
    throw core::FileError(path, "the pickle does not hold a dict");
  NumericArrayDict result;
  std::size_t budget = pickle.size();
  for (std::size_t i = 0; i + 1 < root->items.size(); i += 2) {
    const Value& key = root->items[i];
    if (key->kind != Object::Kind::kString) continue;
    result[key->text] = to_numeric(path, key->text, root->items[i + 1], budget);
  }
  return result;
}

NumericArrayDict read_pickled_array_dict(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::error_code ec;
    throw core::FileError(path, fs::exists(path, ec) ? "cannot open" : "file does not exist");
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();
  const NpyHeader header = parse_npy_header(path, bytes);
  if (header.descr != "|O")
    throw core::FileError(path,
                          "expected a pickled object array (dtype |O), got '" + header.descr + "'");
  return parse_pickled_array_dict(path, bytes.substr(header.data_offset));
}

}  // namespace rose::data
