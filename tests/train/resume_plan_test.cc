// Where a training run into a folder starts, decided from the folder's files alone: which
// checkpoint, and the refusals that keep another run's checkpoints from being overwritten.

#include "rose/train/resume_plan.h"

#include <gtest/gtest.h>

#include "rose/core/error.h"
#include "rose/data/dataset_manifest.h"
#include "rose/model/training_record.h"
#include "test_support.h"

namespace rose::train {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

TrainingRecipe sample_pretraining(const std::vector<std::string>& overrides = {}) {
  std::vector<std::string> all = {"catalog=c.db"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  return load_training_recipe(data::default_manifest_folder() / "train" / "sample-pretrain.yaml",
                              all);
}

// What the trainer decides before building a network: the checkpoint, then that it is this run's.
ResumePlan planned(const fs::path& out_dir, const TrainingRecipe& recipe) {
  ResumePlan plan = find_resume_checkpoint(out_dir);
  require_same_run(plan, recipe, out_dir);
  return plan;
}

class ResumePlanTest : public ::testing::Test {
 protected:
  // A checkpoint of `network` at `step` of a run of `recipe` (weights are not what a plan reads).
  void write_checkpoint(const fs::path& file, std::int64_t step, const TrainingRecipe& recipe,
                        const std::string& network = "rose") {
    model::Checkpoint checkpoint;
    checkpoint.network = network;
    checkpoint.config = network == "rose" ? model::to_json(model::RoseConfig{})
                                          : model::to_json(model::RaftStereoConfig{});
    checkpoint.training = {{"step", step}, {"recipe", recipe.to_json()}};
    fs::create_directories(file.parent_path());
    model::save_checkpoint(file, checkpoint);
  }

  std::string notes(const ResumePlan& plan) const {
    std::string all;
    for (const std::string& note : plan.notes) all += note + "\n";
    return all;
  }

  testing::TemporaryFolder folder_;
  fs::path out_ = folder_.path();
  fs::path last_ = out_ / "last.ckpt";
  TrainingRecipe recipe_ = sample_pretraining();
};

TEST_F(ResumePlanTest, AFolderWithoutCheckpointsStartsAtStepZero) {
  const ResumePlan plan = planned(out_ / "new", recipe_);
  EXPECT_FALSE(plan.from);
  EXPECT_FALSE(plan.checkpoint);
  EXPECT_EQ(plan.step(), 0);
  EXPECT_TRUE(plan.notes.empty());
}

TEST_F(ResumePlanTest, TheCheckpointHoldingTheLatestStepWinsWhateverItsName) {
  write_checkpoint(last_, 4, recipe_);
  write_checkpoint(step_checkpoint(out_, 9), 2, recipe_);  // a name that proves nothing
  write_checkpoint(step_checkpoint(out_, 6), 6, recipe_);  // written just before a kill
  const ResumePlan plan = planned(out_, recipe_);
  ASSERT_TRUE(plan.from);
  EXPECT_EQ(*plan.from, step_checkpoint(out_, 6));
  EXPECT_EQ(plan.step(), 6);
  EXPECT_NE(notes(plan).find("step-000009.ckpt holds step 2, not the step 9"), std::string::npos)
      << notes(plan);
  EXPECT_NE(notes(plan).find("it holds step 6, later than last.ckpt's 4"), std::string::npos)
      << notes(plan);
}

TEST_F(ResumePlanTest, LastWinsATieAndNeedsNoWord) {
  write_checkpoint(step_checkpoint(out_, 6), 6, recipe_);
  write_checkpoint(last_, 6, recipe_);
  const ResumePlan plan = planned(out_, recipe_);
  EXPECT_EQ(plan.from, last_);
  EXPECT_TRUE(plan.notes.empty()) << notes(plan);
}

TEST_F(ResumePlanTest, AnUnreadableLastGivesWayToTheNewestThatReads) {
  write_checkpoint(step_checkpoint(out_, 3), 3, recipe_);
  testing::write_text(last_, "cut short");
  const ResumePlan plan = planned(out_, recipe_);
  EXPECT_EQ(plan.from, step_checkpoint(out_, 3));
  EXPECT_NE(notes(plan).find("resuming from"), std::string::npos);
  EXPECT_NE(notes(plan).find(last_.string()), std::string::npos) << notes(plan);  // its problem
}

// A newer toolkit's checkpoint is not damaged: passing over it to an older file would train from
// an earlier step and write over the newer run's checkpoints. The same for a checkpoint that
// loads but whose record of the run (validation, status, loss scale) does not read.
TEST_F(ResumePlanTest, ANewerToolkitsOrADamagedRecordIsRefusedNotPassedOver) {
  write_checkpoint(step_checkpoint(out_, 2), 2, recipe_);
  model::Checkpoint newer = model::load_checkpoint(step_checkpoint(out_, 2));
  newer.training["step"] = 5;
  newer.training["version"] = model::kTrainingRecordVersion + 1;
  model::save_checkpoint(last_, newer);
  EXPECT_THROW(find_resume_checkpoint(out_), core::NewerFormatError);

  newer.training["version"] = model::kTrainingRecordVersion;
  newer.training["validation"] = {{"step", "late"}};
  model::save_checkpoint(last_, newer);
  try {
    find_resume_checkpoint(out_);
    FAIL() << "a damaged record was passed over";
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), last_);
  }
}

TEST_F(ResumePlanTest, CheckpointsNoneOfWhichReadsAreRefusedAndLeftAsTheyAre) {
  testing::write_text(last_, "cut short");
  testing::write_text(step_checkpoint(out_, 2), "also cut");
  try {
    planned(out_, recipe_);
    FAIL() << "a folder of unreadable checkpoints was taken for a new run";
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), out_);
    EXPECT_NE(std::string(error.what()).find("none of them reads"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find(last_.string()), std::string::npos);  // each named
  }
  EXPECT_EQ(testing::read_bytes(last_), "cut short");
  EXPECT_EQ(testing::read_bytes(step_checkpoint(out_, 2)), "also cut");
}

TEST_F(ResumePlanTest, ARunOfAnotherRecipeIsRefusedByTheKeyThatDiffers) {
  write_checkpoint(last_, 5, recipe_);
  try {
    planned(out_, sample_pretraining({"lr=1e-3"}));
    FAIL() << "another recipe's run was resumed";
  } catch (const core::UsageError& error) {
    EXPECT_NE(std::string(error.what()).find("another recipe (lr differs)"), std::string::npos)
        << error.what();
  }
}

TEST_F(ResumePlanTest, WhatWasFoundIsSaidBeforeTheRunIsRefused) {
  write_checkpoint(last_, 4, recipe_);
  write_checkpoint(step_checkpoint(out_, 6), 6, recipe_);
  const ResumePlan plan = find_resume_checkpoint(out_);
  EXPECT_NE(notes(plan).find("resuming from " + step_checkpoint(out_, 6).string()),
            std::string::npos);
  EXPECT_THROW(require_same_run(plan, sample_pretraining({"lr=1e-3"}), out_), core::UsageError);
}

TEST_F(ResumePlanTest, HowLongAndHowOftenMayChangeOnResume) {
  write_checkpoint(last_, 5, recipe_);
  const ResumePlan plan =
      planned(out_, sample_pretraining({"steps=999", "checkpoint_every=7", "threads=1"}));
  EXPECT_EQ(plan.step(), 5);
}

TEST_F(ResumePlanTest, ARunRecordedBeforeARecipeKeyExistedResumes) {
  // The key meant its default then.
  model::Checkpoint older;
  older.network = "rose";
  older.config = model::to_json(model::RoseConfig{});
  older.training = {{"step", 3}, {"recipe", recipe_.to_json()}};
  older.training["recipe"].erase("afem_warmup_steps");
  older.training["recipe"]["loss"].erase("consistency_ground_truth_mask");
  model::save_checkpoint(last_, older);
  EXPECT_EQ(planned(out_, recipe_).step(), 3);
}

TEST_F(ResumePlanTest, ACheckpointOfAnotherNetworkIsAMismatch) {
  write_checkpoint(last_, 5, recipe_, "raft-stereo");
  EXPECT_THROW(planned(out_, recipe_), core::MismatchError);
}

TEST_F(ResumePlanTest, TheResumedRunKeepsTheNetworkItTrained) {
  write_checkpoint(last_, 5, recipe_);
  const ResumePlan plan = planned(out_, recipe_);
  EXPECT_NO_THROW(require_resumed_network(plan, model::RoseConfig{}));
  model::RoseConfig other;
  other.enhancement = false;
  try {
    require_resumed_network(plan, other);
    FAIL() << "a run was resumed with another network";
  } catch (const core::MismatchError& error) {
    EXPECT_EQ(error.path(), last_);
    EXPECT_NE(std::string(error.what()).find("(enhancement)"), std::string::npos) << error.what();
  }
  EXPECT_NO_THROW(require_resumed_network(planned(out_ / "new", recipe_), other));
}

}  // namespace
}  // namespace rose::train
