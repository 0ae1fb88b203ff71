#include "rose/data/pickled_tensors.h"

#include "pickle_machine.h"
#include "rose/core/error.h"

namespace rose::data {

namespace {

using pickle::Object;
using pickle::Value;

// Nesting a checkpoint has: {"model": {name: tensor}} or {"optimizer": {"state": {0: {...}}}}.
constexpr int kMaxDepth = 16;

std::string key_text(const std::filesystem::path& path, const Value& key) {
  if (key->kind == Object::Kind::kString) return key->text;
  if (key->kind == Object::Kind::kInt) return std::to_string(key->integer);
  throw core::FileError(path, "a dict key is neither a string nor an integer");
}

// What the walk may still visit and copy. A dict or a string shared through the memo under many
// keys would otherwise expand exponentially: a genuine stream has at least one byte per entry, and
// the names and strings copied out of it stay within a few times its bytes (a name repeats its
// dicts' keys).
struct WalkBudget {
  std::size_t entries;
  std::size_t bytes;
};

void collect(const std::filesystem::path& path, const Value& dict, const std::string& prefix,
             int depth, WalkBudget& budget, PickledContents& contents) {
  if (depth > kMaxDepth)
    throw core::FileError(path,
                          "dicts nested more than " + std::to_string(kMaxDepth) + " levels deep");
  for (std::size_t i = 0; i + 1 < dict->items.size(); i += 2) {
    if (budget.entries-- == 0)
      throw core::FileError(path, "the dicts hold more entries than the pickle has bytes");
    const std::string name = prefix + key_text(path, dict->items[i]);
    const Value& value = dict->items[i + 1];
    const std::size_t copied =
        name.size() + (value->kind == Object::Kind::kString ? value->text.size() : 0);
    if (copied > budget.bytes)
      throw core::FileError(path,
                            "its names and strings, shared through the pickle's memo, expand "
                            "to far more than the pickle holds (refused before they are "
                            "copied)");
    budget.bytes -= copied;
    if (value->kind == Object::Kind::kDict) {
      collect(path, value, name + ".", depth + 1, budget, contents);
    } else if (value->kind == Object::Kind::kString) {
      contents.strings[name] = value->text;
    } else if (value->kind == Object::Kind::kTensor) {
      PickledTensor& tensor = contents.tensors[name];
      tensor.storage_key = value->dtype->text;
      tensor.storage_type = value->dtype->storage_type;
      tensor.storage_elements = value->dtype->integer;
      tensor.storage_offset = value->integer;
      tensor.sizes.assign(value->shape.begin(), value->shape.end());
      tensor.strides.assign(value->strides.begin(), value->strides.end());
    }
  }
}

}  // namespace

PickledContents parse_pickled_contents(const std::filesystem::path& path,
                                       const std::string& pickle_bytes) {
  pickle::Unpickler unpickler(path, pickle_bytes);
  const Value root = unpickler.run();
  if (root->kind != Object::Kind::kDict)
    throw core::FileError(path, "the pickle is not a dict (a state dict or a checkpoint of dicts)");
  PickledContents contents;
  WalkBudget budget{pickle_bytes.size(), 8 * pickle_bytes.size() + (1u << 20)};
  collect(path, root, "", 0, budget, contents);
  return contents;
}

PickledTensorIndex parse_pickled_tensors(const std::filesystem::path& path,
                                         const std::string& pickle_bytes) {
  return parse_pickled_contents(path, pickle_bytes).tensors;
}

}  // namespace rose::data
