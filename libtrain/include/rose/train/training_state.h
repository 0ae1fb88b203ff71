#pragma once

// Everything a rose-train checkpoint records of its run (model::Checkpoint::training): the
// toolkit's part that every reader needs (model::TrainingRecord: the step, where each module's
// weights came from, the frames it drew from) and rose-train's own: the resolved recipe, the last
// validation, the status when it was written, and fp16's loss scale. One to/from-JSON pair; the
// record's version is model::kTrainingRecordVersion (training_record.h).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "rose/model/checkpoint.h"
#include "rose/model/training_record.h"
#include "rose/train/loss_scale.h"
#include "rose/train/training_status.h"

namespace rose::train {

struct TrainingState {
  model::TrainingRecord record;
  // TrainingRecipe::to_json() as the run resolved it: what a resumption must match through
  // training_identity (an older record may lack keys added since; they meant their defaults).
  nlohmann::json recipe = nlohmann::json::object();
  std::optional<ValidationRecord> validation;  // the last one
  std::optional<TrainingStatus> status;        // when the checkpoint was written
  std::optional<LossScale> loss_scale;         // fp16 only
};

nlohmann::json to_json(const TrainingState& state);

// Throws core::FileError naming `source` for a record that is not one to_json wrote (a key of the
// wrong type), core::NewerFormatError for one of a newer version. `config` is the network's
// configuration (what model::training_record_from_json infers an older record's provenance from).
TrainingState training_state_from_json(const nlohmann::json& training, const nlohmann::json& config,
                                       const std::filesystem::path& source);

// The state of a checkpoint read from `source`.
TrainingState training_state_of(const model::Checkpoint& checkpoint,
                                const std::filesystem::path& source);

}  // namespace rose::train
