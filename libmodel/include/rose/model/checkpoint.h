#pragma once

// The toolkit's own checkpoint (.ckpt): the weights, the network's name and configuration, the
// training state, and content hashes of the weights and of the record of the frames the training
// drew from (the leakage guard's, training_exposure.h), which a load verifies. It is data only (the
// tensor container of rose/data/tensor_container.h, hashed as a whole): opening one runs nothing.
// Checkpoints of toolkits before format 2 were LibTorch archives, which can carry TorchScript
// code; they are never opened here (legacy_checkpoint.h converts them once, without running
// their code). rose-train writes and rose-bench reads the same format.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "rose/model/state_dict.h"

namespace rose::model {

struct Checkpoint {
  std::string network;                               // "raft-stereo", "rose"
  nlohmann::json config = nlohmann::json::object();  // the network's configuration
  StateDict weights;
  // The training record as the file holds it: training_record.h reads and writes the toolkit's
  // part (step, module provenance, frames seen), train::TrainingState rose-train's whole state.
  nlohmann::json training = nlohmann::json::object();
  StateDict optimizer;  // the optimiser's state by parameter name (rose-train; empty otherwise)
};

// XXH3 of every tensor's name, dtype, shape and bytes, in name order (16 hex digits).
std::string weights_hash(const StateDict& weights);

// XXH3 of a training record's "seen" (null when it has none), as its text (16 hex digits): what
// checkpoints and exports record beside it, so that a record emptied by hand is refused, not
// believed. A hash, not a signature: it catches an edit, not someone who recomputes it.
std::string exposure_hash(const nlohmann::json& training);

// Throws FileError naming `path` when it cannot be written (a full disk included); the old file
// stays until the new one is complete, and no temporary is left behind. Returns the weights'
// hash it recorded (weights_hash()).
std::string save_checkpoint(const std::filesystem::path& path, const Checkpoint& checkpoint);

// Throws FileError naming `path` when it is not a toolkit checkpoint, is cut short or damaged, or
// its weights or (format 3 on) its record of the frames it trained on do not match their hashes.
Checkpoint load_checkpoint(const std::filesystem::path& path);

// The step a toolkit checkpoint's training record holds (0 when it records none), from its header
// alone: what a run orders the checkpoints it may resume from by, before it loads the one it takes
// (load_checkpoint then checks that one whole). Throws FileError naming `path` when the header
// does not read or its step is no whole number.
std::int64_t checkpoint_step(const std::filesystem::path& path);

// Whether `path` is a toolkit checkpoint of the current format (by its first bytes).
bool is_toolkit_checkpoint(const std::filesystem::path& path);

}  // namespace rose::model
