#pragma once

// Where a training run into a folder starts: the checkpoint of this recipe's run it goes on from,
// if the folder holds one. Decided from the files alone, before any network is built, so that
// every refusal comes before compute: find_resume_checkpoint, then require_same_run, then (once
// the network is known) require_resumed_network; the trainer restores what the plan read.
//
// Of OUT/last.ckpt and OUT/checkpoints/step-*.ckpt, the one that holds the latest step and reads
// is taken. Ordered by the step each file holds (its header), not by its name: a name proves
// nothing of the content (a step-000009.ckpt holding step 2 must not win over step-000004), and a
// step checkpoint written just before a kill is newer than the last.ckpt not yet swapped to it.
// last.ckpt wins a tie: it is a link to the newest.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rose/model/checkpoint.h"
#include "rose/model/rose_config.h"
#include "rose/train/training_recipe.h"
#include "rose/train/training_state.h"

namespace rose::train {

struct ResumePlan {
  // The checkpoint to go on from and what it holds; none: the run starts at step 0. The three are
  // set together or not at all.
  std::optional<std::filesystem::path> from;
  std::optional<model::Checkpoint> checkpoint;
  std::optional<TrainingState> state;  // the checkpoint's, read
  // What the log should say: a file whose name disagrees with the step it holds, why the run
  // resumes from another file than last.ckpt.
  std::vector<std::string> notes;

  std::int64_t step() const;
};

// The checkpoint of `out_dir` to go on from (none when the folder has no checkpoint), with the
// notes to say as soon as it is chosen. Throws core::FileError when the folder holds checkpoints
// and none of them reads (starting over would overwrite them), or when the one chosen reads but
// its record of the run does not; core::NewerFormatError when any is a newer toolkit's.
ResumePlan find_resume_checkpoint(const std::filesystem::path& out_dir);

// Throws core::MismatchError when the plan's checkpoint holds another network than RoSe, and
// core::UsageError when it is a run of another recipe (training_identity differs; the key is
// named): the folder is another run.
void require_same_run(const ResumePlan& plan, const TrainingRecipe& recipe,
                      const std::filesystem::path& out_dir);

// Throws core::MismatchError naming the checkpoint when the network it trained is not `network`
// (the one the recipe and its starting weights give): the folder is another run.
void require_resumed_network(const ResumePlan& plan, const model::RoseConfig& network);

// OUT/checkpoints/step-NNNNNN.ckpt.
std::filesystem::path step_checkpoint(const std::filesystem::path& out_dir, int step);

// The first key whose value differs between two maps ("" when they are equal), for messages.
std::string differing_key(const nlohmann::json& a, const nlohmann::json& b);

}  // namespace rose::train
