#pragma once

// Checkpoints of toolkits before checkpoint format 2: LibTorch archives
// (torch::serialize::OutputArchive), which torch::jit::load opens by running the TorchScript code
// a crafted file may carry. They are read here as data, by the toolkit's own pickle reader: the
// archive's code is never run, and `rose-train upgrade-checkpoint` writes them in the current
// format once. Nothing else opens them.

#include <filesystem>
#include <string>
#include <vector>

#include "rose/core/option_table.h"
#include "rose/model/checkpoint.h"

namespace rose::model {

// Whether `path` is such an archive with a toolkit checkpoint's header (read without running it).
bool is_legacy_checkpoint(const std::filesystem::path& path);

// Throws FileError naming `path`, with the command that converts it, when it is one: what every
// reader of weights says instead of opening it.
void refuse_legacy_checkpoint(const std::filesystem::path& path);

// Throws FileError naming `path` when it is not one, or its weights do not match their hash.
Checkpoint read_legacy_checkpoint(const std::filesystem::path& path);

// What `rose-train upgrade-checkpoint` is asked, as an option table (rose/core/option_table.h).
struct CheckpointUpgradeRequest {
  std::vector<std::string> checkpoints;
  std::string out;     // empty: each in place; otherwise one checkpoint only
  bool force = false;  // replace a converted checkpoint at out
};
const core::OptionTable<CheckpointUpgradeRequest>& checkpoint_upgrade_request_options();

}  // namespace rose::model
