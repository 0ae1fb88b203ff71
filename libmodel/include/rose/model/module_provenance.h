#pragma once

// Where the weights of each top-level module of a network came from, as a checkpoint records it
// (training_record.h): initial (nothing trained or loaded them), trained in a step of a run, or
// loaded from a file. A module whose weights are initial is not run where it is optional: RoSe's
// AFEM after a pre-training that never used it.

#include <map>
#include <string>
#include <vector>

namespace torch::nn {
class Module;  // the network's functions take one; the types need no LibTorch
}

namespace rose::model {

struct ModuleSource {
  enum class Kind { kInitial, kTrained, kLoaded };
  Kind kind = Kind::kInitial;
  std::string step, run;     // kTrained: the training step's name and the recipe's
  std::string file, sha256;  // kLoaded: the file, and its SHA-256 where the loader took one

  bool operator==(const ModuleSource& other) const;
  bool operator!=(const ModuleSource& other) const { return !(*this == other); }
};

// By module name (the network's top-level children), in name order.
using ModuleProvenance = std::map<std::string, ModuleSource>;

// "initial", "trained", "loaded"; module_source_kind_from_name throws std::invalid_argument for
// another name.
const char* module_source_kind_name(ModuleSource::Kind kind);
ModuleSource::Kind module_source_kind_from_name(const std::string& name);

// Weights loaded from `file` (with its SHA-256 where the loader took one).
ModuleSource loaded_source(const std::string& file, const std::string& sha256 = "");

// Every top-level module of `network` with initial weights.
ModuleProvenance initial_provenance(torch::nn::Module& network);

// The provenance of a network whose weights come from `file`: that file's own record where it has
// one (modules it lists as initial stay so), otherwise every module loaded from the file.
ModuleProvenance loaded_provenance(torch::nn::Module& network, const ModuleProvenance* recorded,
                                   const std::string& file);

// Marks `module` trained in `step` of the run `run`.
void mark_trained(ModuleProvenance& provenance, const std::string& module, const std::string& step,
                  const std::string& run);

// Whether the record says `module`'s weights are initial (false when it does not list it).
bool has_initial_weights(const ModuleProvenance& provenance, const std::string& module);

// The top-level modules of RoSe's forward, in registration order: every one but AFEM
// (enhance_block) when `enhance` is false.
std::vector<std::string> modules_run(torch::nn::Module& network, bool enhance);

// One line for logs: "cnet trained (pretrain, sample-pretrain), enhance_block initial, ...".
std::string describe_provenance(const ModuleProvenance& provenance);

}  // namespace rose::model
