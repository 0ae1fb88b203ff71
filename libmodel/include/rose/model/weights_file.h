#pragma once

// Weights from the files users have: a toolkit checkpoint (.ckpt, checkpoint.h) or a PyTorch file
// as its authors released it (torch.save's zip archive: a state dict, possibly saved from
// DataParallel with a "module." prefix, or a training checkpoint {"model": state_dict, ...}).
// The kind is told by content, not by name. Both are read as data: no code in a file ever runs.
// A TorchScript archive (a program) is refused, a checkpoint of an earlier toolkit is refused with
// the command that converts it, and PyTorch's pre-1.6 (non-zip) format with the one-line command
// that re-saves it.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "rose/data/training_exposure.h"
#include "rose/model/module_provenance.h"
#include "rose/model/state_dict.h"

namespace rose::model {

struct WeightsFile {
  StateDict weights;
  std::optional<std::string> network;       // a .ckpt says which network it holds
  std::optional<nlohmann::json> config;     // ... and its configuration
  std::optional<ModuleProvenance> modules;  // ... and where each module's weights came from,
                                            // when rose-train recorded it
  data::TrainingExposure exposure;          // ... and what its training drew from (empty: not
                                            // recorded, or not known for files of other code)
};

// The state dict of a torch.save archive: the top-level dict's tensors, or those under "model",
// "state_dict" or "net" when the file is a training checkpoint. Float16 and float64 tensors are
// converted to float32. Throws FileError naming the file.
StateDict read_torch_state_dict(const std::filesystem::path& path);

// A .ckpt or a torch.save archive. Throws FileError naming the file.
WeightsFile read_weights_file(const std::filesystem::path& path);

}  // namespace rose::model
