#pragma once

// Writes a state dict as PyTorch itself writes it (torch.save of an OrderedDict, a zip archive),
// through Debian's python3-torch, so that tests read files exactly as users download them.

#include <filesystem>
#include <string>

#include "rose/model/state_dict.h"

namespace rose::testing {

// Saves `weights` (names with `prefix` prepended) to `path`; with `as_training_checkpoint` inside
// {"model": state_dict, "optimizer": {}, "step": 5, "epoch": 1}, the released RoSe scripts'
// layout. Work files go next to `path`. Fails the test when python does.
void torch_save_with_python(const model::StateDict& weights, const std::filesystem::path& path,
                            const std::string& prefix = "", bool as_training_checkpoint = false);

}  // namespace rose::testing
