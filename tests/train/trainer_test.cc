// The trainer's parts where they live, in this process: the network a run trains and where its
// weights come from (training_network.h), a run stopped after some updates that a second
// Trainer resumes to the weights of one never stopped (its state restored from the checkpoint),
// and crafted checkpoints refused by name wherever one is read.

#include "rose/train/trainer.h"

#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "rose/core/error.h"
#include "rose/data/dataset_manifest.h"
#include "rose/eval/predictor_registry.h"
#include "rose/model/checkpoint.h"
#include "rose/train/training_network.h"
#include "rose/train/training_state.h"
#include "test_support.h"

namespace rose::train {
namespace {

namespace fs = std::filesystem;

class TrainerTest : public ::testing::Test {
 protected:
  void SetUp() override { catalog_ = testing::index_street_scene(folder_.path(), 3, 160, 64); }

  // The sample pre-training, small: 128x64 crops, 3 iterations, a checkpoint every update.
  TrainingRecipe recipe(int steps, std::vector<std::string> more = {}) const {
    std::vector<std::string> overrides = {"catalog=" + (folder_ / "c.db").string(),
                                          "crop=128,64",
                                          "train_iterations=3",
                                          "steps=" + std::to_string(steps),
                                          "checkpoint_every=1",
                                          "validate_every=0",
                                          "threads=1"};
    overrides.insert(overrides.end(), more.begin(), more.end());
    return load_training_recipe(data::default_manifest_folder() / "train" / "sample-pretrain.yaml",
                                overrides);
  }

  model::Checkpoint last_of(const std::string& out) const {
    return model::load_checkpoint(folder_ / out / "last.ckpt");
  }

  testing::TemporaryFolder folder_;
  std::unique_ptr<catalog::Catalog> catalog_;
};

TEST_F(TrainerTest, AStoppedRunResumesToTheWeightsOfOneNeverStopped) {
  Trainer(recipe(3), folder_ / "straight").run();

  TrainerOptions stopping;
  stopping.stop_after = 2;
  const TrainingStatus stopped = Trainer(recipe(3), folder_ / "resumed", stopping).run();
  EXPECT_EQ(stopped.step, 2);
  const TrainingState halfway = training_state_of(last_of("resumed"), "last.ckpt");
  EXPECT_EQ(halfway.record.step, 2);
  ASSERT_TRUE(halfway.status);
  EXPECT_EQ(halfway.status->step, 2);

  {
    Trainer resumed(recipe(3), folder_ / "resumed");  // holds the folder's lock while it lives
    EXPECT_EQ(resumed.start_step(), 2);
    EXPECT_EQ(resumed.run().state, "finished");
  }
  EXPECT_EQ(model::weights_hash(last_of("resumed").weights),
            model::weights_hash(last_of("straight").weights));
  // The optimiser's moments came back too: without them the third update would differ.
  const TrainingState straight = training_state_of(last_of("straight"), "last.ckpt");
  const TrainingState ended = training_state_of(last_of("resumed"), "last.ckpt");
  EXPECT_EQ(ended.record.step, 3);
  EXPECT_EQ(model::to_json(*ended.record.modules), model::to_json(*straight.record.modules));
  ASSERT_TRUE(ended.record.seen);
  EXPECT_EQ(ended.record.seen->frames, straight.record.seen->frames);

  // A finished run run again changes nothing.
  Trainer again(recipe(3), folder_ / "resumed");
  EXPECT_EQ(again.start_step(), 3);
  again.run();
  EXPECT_EQ(model::weights_hash(last_of("resumed").weights),
            model::weights_hash(last_of("straight").weights));
}

TEST_F(TrainerTest, TheNetworkComesFromTheRunToResumeElseTheStartElseItsSeed) {
  const TrainingRecipe pretrain = recipe(1);
  Trainer(pretrain, folder_ / "start").run();
  const fs::path start_file = folder_ / "start" / "last.ckpt";
  const model::RoseConfig config = training_network_config(pretrain, nullptr, nullptr);
  EXPECT_EQ(model::to_json(config), model::to_json(*pretrain.network));

  // Nothing to resume, no start: initial weights from the recipe's seed, every module so.
  TrainingNetwork fresh = build_training_network(pretrain, config, {}, nullptr);
  for (const auto& [module, source] : fresh.modules)
    EXPECT_EQ(source.kind, model::ModuleSource::Kind::kInitial) << module;
  EXPECT_EQ(model::weights_hash(model::state_dict_of(*fresh.network)),
            model::weights_hash(model::state_dict_of(
                *build_training_network(pretrain, config, {}, nullptr).network)));

  // A start: its weights, and the modules it trained named as trained there.
  const StartingWeights start = read_starting_weights(start_file, "init");
  TrainingNetwork started = build_training_network(pretrain, config, {}, &start);
  EXPECT_EQ(model::weights_hash(model::state_dict_of(*started.network)),
            model::weights_hash(model::load_checkpoint(start_file).weights));
  EXPECT_EQ(started.modules.at("fnet").kind, model::ModuleSource::Kind::kTrained);

  // The run to resume wins over the start (another run's weights here), and it must be the
  // network the recipe gives.
  Trainer(recipe(1, {"seed=7"}), folder_ / "other").run();
  const StartingWeights other_start =
      read_starting_weights(folder_ / "other" / "last.ckpt", "init");
  const ResumePlan plan = find_resume_checkpoint(folder_ / "start");
  ASSERT_TRUE(plan.checkpoint);
  TrainingNetwork resumed = build_training_network(pretrain, config, plan, &other_start);
  EXPECT_EQ(model::weights_hash(model::state_dict_of(*resumed.network)),
            model::weights_hash(plan.checkpoint->weights));
  EXPECT_NE(model::weights_hash(plan.checkpoint->weights),
            model::weights_hash(other_start.weights));
  EXPECT_EQ(resumed.modules.at("fnet").kind, model::ModuleSource::Kind::kTrained);
  model::RoseConfig wider = config;
  wider.raft.hidden_dims = {64, 64, 64};
  EXPECT_THROW(build_training_network(pretrain, wider, plan, nullptr), core::MismatchError);

  // A recipe's network other than the start's is refused naming the start (adding AFEM is not:
  // StartingWeights.AddingAfemIsTheOnlyDifferenceARecipeMayMake).
  TrainingRecipe other = pretrain;
  other.network = wider;
  try {
    training_network_config(other, &start, nullptr);
    FAIL() << "a start of another network was taken";
  } catch (const core::MismatchError& error) {
    EXPECT_EQ(error.path(), start_file);
    EXPECT_NE(std::string(error.what()).find("(raft)"), std::string::npos) << error.what();
  }
  // Without a network of its own the recipe takes the start's.
  TrainingRecipe unnamed = pretrain;
  unnamed.network.reset();
  EXPECT_EQ(model::to_json(training_network_config(unnamed, &start, nullptr)),
            model::to_json(*pretrain.network));
}

TEST_F(TrainerTest, ARecipeNamingWhatTheNetworkLacksIsRefusedNamingTheManifest) {
  const TrainingRecipe pretrain = recipe(1, {"batch_statistics=no_such_module"});
  const model::RoseConfig config = training_network_config(pretrain, nullptr, nullptr);
  try {
    build_training_network(pretrain, config, {}, nullptr);
    FAIL() << "an unknown module was taken";
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), pretrain.manifest);
    EXPECT_NE(std::string(error.what()).find("no_such_module"), std::string::npos) << error.what();
  }
}

// `read` throws an error naming `file` ("FILE: ..."), never a JSON library's own.
void expect_refused_naming(const std::function<void()>& read, const fs::path& file,
                           const std::string& what) {
  try {
    read();
    ADD_FAILURE() << what << ": taken";
  } catch (const nlohmann::json::exception& error) {
    ADD_FAILURE() << what << ": the JSON library's error escaped: " << error.what();
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find(file.string() + ": "), std::string::npos)
        << what << ": " << error.what();
  }
}

// A checkpoint whose header was crafted is refused naming the file by every reader of
// checkpoints: a run's starting weights, the run it would resume, and rose-bench's rose:
// predictor. (tools/rose_train_weights_test sees one such file through the tools' processes.)
TEST_F(TrainerTest, CraftedHeadersAreRefusedByNameByEveryReader) {
  Trainer(recipe(1), folder_ / "genuine").run();
  const model::Checkpoint genuine = last_of("genuine");
  using Change = std::function<void(model::Checkpoint&)>;
  const std::vector<std::pair<std::string, Change>> crafted = {
      {"raft-string", [](model::Checkpoint& c) { c.config["raft"] = "x"; }},
      {"dims-string", [](model::Checkpoint& c) { c.config["raft"]["hidden_dims"] = "big"; }},
      {"enhancement-number", [](model::Checkpoint& c) { c.config["enhancement"] = 7; }},
      {"encoder-unknown",
       [](model::Checkpoint& c) {
         c.config["foundation"] = {{"encoder", 5}};
       }},
      {"seen-number", [](model::Checkpoint& c) { c.training["seen"] = 5; }},
      {"seen-strings",
       [](model::Checkpoint& c) {
         c.training["seen"] = {{"samples", {"a"}}};
       }},
      {"modules-list",
       [](model::Checkpoint& c) {
         c.training["modules"] = {1, 2};
       }},
      {"step-text", [](model::Checkpoint& c) { c.training["step"] = "ten"; }},
      {"step-negative", [](model::Checkpoint& c) { c.training["step"] = -3; }},
      {"recipe-number", [](model::Checkpoint& c) { c.training["recipe"] = 5; }},
      {"validation-list", [](model::Checkpoint& c) { c.training["validation"] = {1}; }},
      {"network-unknown", [](model::Checkpoint& c) { c.network = "pwc-net"; }},
  };
  for (const auto& [name, change] : crafted) {
    model::Checkpoint checkpoint = genuine;
    change(checkpoint);
    const fs::path file = folder_ / ("crafted-" + name + ".ckpt");
    model::save_checkpoint(file, checkpoint);
    const fs::path planted = folder_ / ("resume-" + name) / "last.ckpt";
    fs::create_directories(planted.parent_path());
    model::save_checkpoint(planted, checkpoint);
    expect_refused_naming(
        [&] { Trainer(recipe(1, {"init=" + file.string()}), folder_ / ("init-" + name)); }, file,
        name + " as init");
    expect_refused_naming([&] { Trainer(recipe(2), planted.parent_path()); }, planted,
                          name + " to resume");
    expect_refused_naming([&] { eval::make_predictor("rose:" + file.string()); }, file,
                          name + " as a predictor");
  }
  // A well-formed header of another network is not the run to resume:
  // ResumePlanTest.TheResumedRunKeepsTheNetworkItTrained.
}

}  // namespace
}  // namespace rose::train
