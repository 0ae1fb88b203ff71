#pragma once

// The toolkit's part of what a checkpoint records of the training that made it
// (Checkpoint::training, checkpoint.h): the step, where each module's weights came from, and what
// the training drew from. Every reader of a checkpoint or an export needs these; rose-train adds
// the sections only it reads (train::TrainingState, training_state.h: recipe, validation, status,
// loss scale). This file and training_state.h are the only places that know the record's keys.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "rose/data/training_exposure.h"
#include "rose/model/module_provenance.h"

namespace rose::model {

struct Checkpoint;

struct TrainingRecord {
  std::int64_t step = 0;
  // Where each module's weights came from; none when the checkpoint neither records it nor its
  // recipe implies it (training_record_from_json).
  std::optional<ModuleProvenance> modules;
  std::optional<data::TrainingExposure> seen;  // none: not recorded (not known)
};

// Reads the record out of a checkpoint's training JSON. For a checkpoint written before module
// provenance was recorded, `modules` is what its recipe implies: a pre-training of the paper's
// variant (`config`, the network's configuration) never ran AFEM, so enhance_block is initial.
// Throws std::invalid_argument for a key of the wrong type: a step that is no whole number 0 or
// more, modules that are not a map of sources, a record of frames that does not read.
TrainingRecord training_record_from_json(const nlohmann::json& training,
                                         const nlohmann::json& config);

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
