#pragma once

// The toolkit's part of what a checkpoint records of the training that made it
// (Checkpoint::training, checkpoint.h): the step, where each module's weights came from, and what
// the training drew from. Every reader of a checkpoint or an export needs these; rose-train adds
// the sections only it reads (train::TrainingState, training_state.h: recipe, validation, status,
// loss scale). The record is versioned as a whole (kTrainingRecordVersion): one without a version
// (written before 2026-12-24) reads as version 0, one newer than this toolkit knows is refused by
// every reader.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "rose/data/training_exposure.h"
#include "rose/model/module_provenance.h"

namespace rose::model {

struct Checkpoint;

// 1: the record carries its version.
inline constexpr int kTrainingRecordVersion = 1;

struct TrainingRecord {
  int version = kTrainingRecordVersion;  // as read; written as kTrainingRecordVersion
  std::int64_t step = 0;
  // Where each module's weights came from; none when the checkpoint neither records it nor its
  // recipe implies it (training_record_from_json).
  std::optional<ModuleProvenance> modules;
  std::optional<data::TrainingExposure> seen;  // none: not recorded (not known)
};

// Reads the record out of a checkpoint's training JSON. For a checkpoint written before module
// provenance was recorded, `modules` is what its recipe implies: a pre-training of the paper's
// variant (`config`, the network's configuration) never ran AFEM, so enhance_block is initial.
// Throws std::invalid_argument for a key of the wrong type: a version or a step that is no whole
// number 0 or more, modules that are not a map of sources, a record of frames that does not read;
// NewerVersionError for a version newer than kTrainingRecordVersion.
struct NewerVersionError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};
TrainingRecord training_record_from_json(const nlohmann::json& training,
                                         const nlohmann::json& config);

// The version and the step alone, checked as training_record_from_json checks them, the rest
// unread: what ordering the checkpoints a run may resume from needs of each (a record of the
// frames seen can hold millions of identities).
TrainingRecord training_record_version_and_step(const nlohmann::json& training);

// The modules and frames alone, held beside keys of another format (an export description, which
// has a version and a step of its own): the other keys are neither read nor written. The reader
// throws std::invalid_argument as training_record_from_json does; it infers no provenance.
TrainingRecord modules_and_frames_from_json(const nlohmann::json& holder);
void write_modules_and_frames(const TrainingRecord& record, nlohmann::json& holder);

// The record of a checkpoint that load_checkpoint read (and so checked).
TrainingRecord training_record_of(const Checkpoint& checkpoint);

// Writes the record's keys into `training` (a training JSON that may hold other sections).
void write_training_record(const TrainingRecord& record, nlohmann::json& training);

// {"<module>": {"source": "initial" | "trained" | "loaded", "step", "run", "file", "sha256"}}
// (only the keys its source has). module_provenance_from_json throws std::invalid_argument for
// another shape.
nlohmann::json to_json(const ModuleProvenance& provenance);
ModuleProvenance module_provenance_from_json(const nlohmann::json& json);

}  // namespace rose::model
