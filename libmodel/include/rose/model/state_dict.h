#pragma once

// Weights by name, as PyTorch's state_dict() names them ("cnet.layer1.0.conv1.weight"), loaded
// into a module with every mismatch reported: no partial, silent loads.

#include <torch/torch.h>

#include <map>
#include <string>
#include <vector>

namespace rose::model {

using StateDict = std::map<std::string, torch::Tensor>;

// Every parameter and buffer of `module` under its state-dict name (shared submodules appear under
// each of their names, as in PyTorch).
StateDict state_dict_of(torch::nn::Module& module);

struct StateDictMismatch {
  std::vector<std::string> missing;     // in the module, not in the file
  std::vector<std::string> unexpected;  // in the file, not in the module
  std::vector<std::string> mis_shaped;  // "name: file [a, b] vs module [c, d]"

  bool empty() const { return missing.empty() && unexpected.empty() && mis_shaped.empty(); }
  // Every mismatch, one per line, grouped by kind.
  std::string describe() const;
};

// `weights` without a prefix every key has ("module." of a DataParallel save); unchanged if some
// key lacks it.
StateDict strip_common_prefix(const StateDict& weights, const std::string& prefix);

// What loading `weights` into `module` would not match.
StateDictMismatch compare_state_dict(torch::nn::Module& module, const StateDict& weights);

// Copies every tensor of `weights` into `module` (converted to each target's dtype and device).
// Throws core::MismatchError naming `source`, with StateDictMismatch::describe(), when anything
// does not match, before anything is copied.
void load_state_dict(torch::nn::Module& module, const StateDict& weights,
                     const std::string& source);

}  // namespace rose::model
