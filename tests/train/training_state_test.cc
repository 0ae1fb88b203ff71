// rose-train's whole record in a checkpoint: one to/from-JSON pair, an unversioned (older) record
// still read, a newer one refused naming the file.

#include "rose/train/training_state.h"

#include <gtest/gtest.h>

#include "rose/core/error.h"
#include "rose/model/rose_config.h"

namespace rose::train {
namespace {

using nlohmann::json;

TrainingState full_state() {
  TrainingState state;
  state.record.step = 30;
  state.record.modules = model::ModuleProvenance{{"enhance_block", model::ModuleSource{}}};
  model::mark_trained(*state.record.modules, "fnet", "pretrain", "sample-pretrain");
  state.record.seen = data::TrainingExposure{};
  state.record.seen->frames = {7};
  state.recipe = {{"name", "sample-pretrain"}, {"step", "pretrain"}, {"lr", 2e-4}};
  ValidationRecord validation;
  validation.step = 30;
  validation.splits["fog"] = SplitScore{2, 1.5, 10.0};
  state.validation = validation;
  TrainingStatus status;
  status.name = "sample-pretrain";
  status.step_kind = "pretrain";
  status.state = "running";
  status.step = 30;
  status.steps = 60;
  status.modules = *state.record.modules;
  state.status = status;
  state.loss_scale = LossScale(1024.0, 100);
  return state;
}

json newer_than_known() { return {{"version", model::kTrainingRecordVersion + 1}}; }

TEST(TrainingState, ReadsBackAsWritten) {
  const TrainingState state = full_state();
  const json written = to_json(state);
  EXPECT_EQ(written["version"], model::kTrainingRecordVersion);
  const TrainingState again =
      training_state_from_json(written, model::to_json(model::RoseConfig{}), "a.ckpt");
  EXPECT_EQ(to_json(again), written);
  EXPECT_EQ(again.record.step, 30);
  EXPECT_EQ(*again.record.modules, *state.record.modules);
  ASSERT_TRUE(again.loss_scale);
  EXPECT_EQ(again.loss_scale->scale(), 1024.0);
  ASSERT_TRUE(again.validation);
  EXPECT_EQ(again.validation->splits.at("fog").epe, 1.5);
  ASSERT_TRUE(again.status);
  EXPECT_EQ(again.status->steps, 60);

  // Nothing validated yet: an empty record in the file, none in memory.
  TrainingState fresh;
  EXPECT_FALSE(training_state_from_json(to_json(fresh), json::object(), "b.ckpt").validation);
}

TEST(TrainingState, AnOlderRecordReadsAndANewerOneIsRefused) {
  // As checkpoints before versions were written: no version, no loss scale.
  json older = to_json(full_state());
  older.erase("version");
  older.erase("loss_scale");
  const TrainingState read = training_state_from_json(older, json::object(), "old.ckpt");
  EXPECT_EQ(read.record.version, 0);
  EXPECT_EQ(read.record.step, 30);
  EXPECT_FALSE(read.loss_scale);
  EXPECT_THROW(training_state_from_json(newer_than_known(), json::object(), "new.ckpt"),
               core::NewerFormatError);

  json newer = to_json(full_state());
  newer["version"] = model::kTrainingRecordVersion + 1;
  for (const auto& [training, words] : std::vector<std::pair<json, std::string>>{
           {newer, "newer than"},
           {{{"version", "one"}}, "'version' must be a whole number"},
           {{{"version", 4294967297ULL}}, "newer than"},
           {{{"recipe", 5}}, "'recipe' must be a map"},
           {{{"loss_scale", {{"scale", 2.0}}}}, "loss_scale"},
           {{{"validation", {{"step", "late"}}}}, "step"},
           {{{"step", -1}}, "'step' must be a whole number"}}) {
    try {
      training_state_from_json(training, json::object(), "crafted.ckpt");
      ADD_FAILURE() << training.dump();
    } catch (const core::FileError& error) {
      EXPECT_EQ(error.path(), "crafted.ckpt");
      EXPECT_NE(std::string(error.what()).find(words), std::string::npos)
          << training.dump() << ": " << error.what();
    }
  }
}

}  // namespace
}  // namespace rose::train
