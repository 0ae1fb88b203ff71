#pragma once

// Reads what `torch.save` pickles (its archive's data.pkl): dicts, possibly nested (a checkpoint
// {"model": state_dict, "optimizer": ..., "step": ...}), whose leaves are tensors, numbers and
// strings. A tensor is described, not loaded: which storage record of the archive holds its data,
// the storage's element type, and its offset, sizes and strides. The same pickle subset as
// pickled_arrays.h, plus persistent ids, torch._utils._rebuild_tensor_v2 (and _rebuild_parameter)
// and collections.OrderedDict (and the attribute holder LibTorch's OutputArchive pickles, read as
// a dict); no Python code runs, anything else is rejected by name. Every reader is bounded: at
// most a million objects, dicts nested at most 16 deep.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace rose::data {

struct PickledTensor {
  std::string storage_key;   // the archive record "data/<key>"
  std::string storage_type;  // "FloatStorage", "HalfStorage", "LongStorage", ...
  std::int64_t storage_elements = 0;
  std::int64_t storage_offset = 0;
  std::vector<std::int64_t> sizes;
  std::vector<std::int64_t> strides;
};

// Every tensor reachable through nested dicts, named by its keys joined with '.' (a state dict's
// own names stay as they are: "cnet.conv1.weight"; nested: "model.cnet.conv1.weight"). Integer
// keys (an optimizer's state) are written in decimal. Other leaves are left out.
using PickledTensorIndex = std::map<std::string, PickledTensor>;

// Throws FileError naming `path` (the archive it came from) when the pickle is not such a tree.
PickledTensorIndex parse_pickled_tensors(const std::filesystem::path& path,
                                         const std::string& pickle);

// The tensors and the string leaves (named as the tensors are), for archives that carry text
// beside their tensors (the toolkit's checkpoints before format 2 hold their header so).
struct PickledContents {
  PickledTensorIndex tensors;
  std::map<std::string, std::string> strings;
};
PickledContents parse_pickled_contents(const std::filesystem::path& path,
                                       const std::string& pickle);

}  // namespace rose::data
