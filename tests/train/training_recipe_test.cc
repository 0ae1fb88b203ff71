#include "rose/train/training_recipe.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "rose/core/error.h"
#include "rose/data/dataset_manifest.h"
#include "test_support.h"

namespace rose::train {
namespace {

namespace fs = std::filesystem;

fs::path sample_recipe(const std::string& name) {
  return data::default_manifest_folder() / "train" / (name + ".yaml");
}

std::string error_of(const fs::path& manifest, const std::vector<std::string>& overrides) {
  try {
    load_training_recipe(manifest, overrides);
  } catch (const std::exception& error) {
    return error.what();
  }
  return "";
}

// The paper recipes take the defaults; the released ones name every choice of the released code.
TEST(TrainingRecipe, PaperAndReleasedRecipesDifferInTheReleasedChoices) {
  const TrainingRecipe paper = load_training_recipe(sample_recipe("sample-self"), {"catalog=c.db"});
  EXPECT_EQ(paper.schedule.batch_statistics, std::vector<std::string>{"enhance_block"});
  EXPECT_DOUBLE_EQ(paper.loss.smoothness_scale, 0.0);  // 1 / the width
  EXPECT_EQ(paper.to_json()["loss"]["smoothness_scale"], "width");
  EXPECT_FALSE(paper.loss.bidirectional || paper.loss.imagenet_loss_images ||
               paper.loss.smoothness_by_weight_sum || paper.loss.upsampling_temperature ||
               paper.loss.separate_consistency_update || paper.loss.consistency_ground_truth_mask);
  EXPECT_DOUBLE_EQ(paper.data.augmentation.color.operation_probability, 1.0);

  const TrainingRecipe released =
      load_training_recipe(sample_recipe("sample-self-released"), {"catalog=c.db"});
  EXPECT_EQ(released.schedule.batch_statistics, std::vector<std::string>{"all"});
  EXPECT_DOUBLE_EQ(released.loss.smoothness_scale, 0.05);
  EXPECT_TRUE(released.loss.bidirectional && released.loss.imagenet_loss_images &&
              released.loss.smoothness_by_weight_sum && released.loss.upsampling_temperature &&
              released.loss.separate_consistency_update &&
              released.loss.consistency_ground_truth_mask && released.loss.photometric_on_adverse);
  EXPECT_DOUBLE_EQ(released.data.augmentation.color.operation_probability, 0.5);
  EXPECT_EQ(released.loss.photometric.penalty, Penalty::kSquareRoot);

  // Written and read back, a recipe is the same recipe (the resume check compares them).
  const TrainingRecipe overridden =
      load_training_recipe(sample_recipe("sample-self"),
                           {"catalog=c.db", "batch_statistics=", "loss.smoothness_scale=0.05",
                            "loss.every_iteration=false"});
  EXPECT_TRUE(overridden.schedule.batch_statistics.empty());
  EXPECT_DOUBLE_EQ(overridden.loss.smoothness_scale, 0.05);
  EXPECT_FALSE(overridden.loss.self_supervise_every_iteration);
  EXPECT_NE(error_of(sample_recipe("sample-self"), {"catalog=c.db", "loss.smoothness_scale=-1"}),
            "");
}

TEST(TrainingRecipe, TheSampleRecipesLoadWithACatalogAndOverrides) {
  const TrainingRecipe recipe = load_training_recipe(
      sample_recipe("sample-self"),
      {"catalog=/tmp/c.db", "steps=7", "batch_size=3", "loss.tau=1.5", "augment.occlusion=0.25",
       "weathers=fog,night", "seed=9", "init=/tmp/start.ckpt"});
  EXPECT_EQ(recipe.step, TrainingStep::kSelf);
  EXPECT_EQ(recipe.data.catalogs, std::vector<fs::path>{"/tmp/c.db"});
  EXPECT_EQ(recipe.schedule.steps, 7);
  EXPECT_EQ(recipe.schedule.batch_size, 3);
  EXPECT_DOUBLE_EQ(recipe.loss.tau, 1.5);
  EXPECT_DOUBLE_EQ(recipe.data.augmentation.occlusion_probability, 0.25);
  EXPECT_EQ(recipe.data.weathers, (std::vector<std::string>{"fog", "night"}));
  EXPECT_EQ(recipe.seed, 9u);
  EXPECT_EQ(*recipe.init, fs::path("/tmp/start.ckpt"));
  ASSERT_TRUE(recipe.network);  // from networks/small.yaml
  EXPECT_EQ(recipe.network->vfm.encoder, "custom");
  EXPECT_EQ(recipe.to_json()["loss"]["tau"], 1.5);
  for (const char* name : {"sample-pretrain", "sample-photometric"})
    EXPECT_NO_THROW(load_training_recipe(sample_recipe(name), {"catalog=c.db"}).to_json()) << name;
  EXPECT_NO_THROW(
      load_training_recipe(sample_recipe("sample-distill"), {"catalog=c.db", "teacher=t.ckpt"}));
}

// The DrivingStereo and MS2 recipes train on the paper's selection: the dataset manifests' lists.
TEST(TrainingRecipe, SequenceListsOfTheDatasetManifestSelectThePapersTrainingScenes) {
  const TrainingRecipe drivingstereo =
      load_training_recipe(sample_recipe("drivingstereo-self"), {"catalog=c.db"});
  ASSERT_EQ(drivingstereo.data.sequences.size(), 19u);
  EXPECT_EQ(drivingstereo.data.sequences.front(), "2018-07-09-16-11-56");
  const TrainingRecipe ms2 =
      load_training_recipe(sample_recipe("ms2-distill"), {"catalog=c.db", "teacher=t.ckpt"});
  EXPECT_EQ(ms2.data.sequences,
            (std::vector<std::string>{"_2021-08-06-10-59-33", "_2021-08-06-11-37-46",
                                      "_2021-08-13-16-50-57", "_2021-08-13-17-06-04"}));
  // Names that are no list are sequences; a list and a name mix.
  const TrainingRecipe mixed = load_training_recipe(
      sample_recipe("ms2-self"), {"catalog=c.db", "sequences=clear_day_train,_2021-08-13-16-08-46",
                                  "exclude_sequences=_2021-08-06-10-59-33"});
  EXPECT_EQ(mixed.data.sequences.size(), 5u);
  EXPECT_EQ(mixed.data.exclude_sequences, std::vector<std::string>{"_2021-08-06-10-59-33"});
  EXPECT_EQ(mixed.to_json()["sequences"].size(), 5u);
}

TEST(TrainingRecipe, EveryShippedRecipeLoads) {
  std::size_t count = 0;
  for (const auto& entry : fs::directory_iterator(data::default_manifest_folder() / "train")) {
    if (entry.path().extension() != ".yaml") continue;
    std::vector<std::string> overrides{"catalog=c.db"};
    if (entry.path().stem().string().find("distill") != std::string::npos)
      overrides.push_back("teacher=t.ckpt");
    EXPECT_NO_THROW(load_training_recipe(entry.path(), overrides)) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 11u);
  const TrainingRecipe paper =
      load_training_recipe(sample_recipe("drivingstereo-self"), {"catalog=c.db"});
  EXPECT_EQ(paper.schedule.batch_size, 16);
  EXPECT_DOUBLE_EQ(paper.schedule.lr, 2e-5);
  EXPECT_EQ(paper.data.crop_width, 832);
  EXPECT_EQ(paper.data.validation_splits, (std::vector<std::string>{"sunny", "foggy", "rainy"}));
  ASSERT_TRUE(paper.network);
  EXPECT_EQ(paper.network->vfm.encoder, "vitb");
}

// The ablation compares losses: each shipped step-1 recipe has a photometric baseline, and the
// two differ in their step alone, not in the schedule, crop, batch, augmentation, data or network
// (the keys only step 1 reads may differ too: the photometric step has no such terms).
TEST(TrainingRecipe, EachPhotometricBaselineDiffersFromItsStepOneInTheLossesAlone) {
  const std::vector<std::string> step_one_terms = {"feature_weight",
                                                   "disparity_weight",
                                                   "feature_distance",
                                                   "consistency_penalty",
                                                   "tau",
                                                   "min_valid_fraction",
                                                   "photometric_on_adverse",
                                                   "separate_consistency_update",
                                                   "consistency_ground_truth_mask"};
  const auto comparable = [&](const fs::path& manifest) {
    nlohmann::json resolved = load_training_recipe(manifest, {"catalog=c.db"}).to_json();
    for (const char* key : {"name", "manifest", "step"}) resolved.erase(key);
    for (const std::string& key : step_one_terms) resolved["loss"].erase(key);
    return resolved;
  };
  std::size_t pairs = 0;
  for (const auto& entry : fs::directory_iterator(data::default_manifest_folder() / "train")) {
    const std::string stem = entry.path().stem().string();
    if (entry.path().extension() != ".yaml" || stem.find("-self") == std::string::npos) continue;
    ASSERT_EQ(load_training_recipe(entry.path(), {"catalog=c.db"}).step, TrainingStep::kSelf)
        << stem;
    std::string twin = stem;
    twin.replace(twin.find("-self"), 5, "-photometric");
    const fs::path baseline = entry.path().parent_path() / (twin + ".yaml");
    ASSERT_TRUE(fs::exists(baseline)) << stem << " has no photometric baseline " << baseline;
    EXPECT_EQ(load_training_recipe(baseline, {"catalog=c.db"}).step, TrainingStep::kPhotometric);
    EXPECT_EQ(comparable(baseline), comparable(entry.path())) << twin << " against " << stem;
    ++pairs;
  }
  EXPECT_GE(pairs, 6u);  // sample, sample released, DrivingStereo (both), MS2, KITTI
  EXPECT_DOUBLE_EQ(
      load_training_recipe(sample_recipe("sample-photometric"), {"catalog=c.db"}).schedule.lr,
      2e-5);
}

// A recipe that extends another names only what it changes: maps merge key by key, the base's
// name is not inherited, and a missing base or a circle is named.
TEST(TrainingRecipe, ARecipeExtendsAnotherKeyByKey) {
  testing::TemporaryFolder folder;
  testing::write_text(folder / "variant.yaml",
                      "extends: " + sample_recipe("sample-self").string() +
                          "\nlr: 1.0e-3\nloss:\n  tau: 2\naugment:\n  occlusion: 0.25\n");
  const TrainingRecipe variant = load_training_recipe(folder / "variant.yaml", {"catalog=c.db"});
  const TrainingRecipe base = load_training_recipe(sample_recipe("sample-self"), {"catalog=c.db"});
  EXPECT_EQ(variant.name, "variant");
  EXPECT_DOUBLE_EQ(variant.schedule.lr, 1e-3);
  EXPECT_DOUBLE_EQ(variant.loss.tau, 2);
  EXPECT_DOUBLE_EQ(variant.loss.feature_weight, base.loss.feature_weight);
  EXPECT_DOUBLE_EQ(variant.data.augmentation.occlusion_probability, 0.25);
  EXPECT_EQ(variant.data.augmentation.color_target, base.data.augmentation.color_target);
  EXPECT_EQ(variant.data.weathers, base.data.weathers);
  EXPECT_EQ(variant.schedule.steps, base.schedule.steps);

  testing::write_text(folder / "a.yaml", "extends: b\n");
  testing::write_text(folder / "b.yaml", "extends: a\n");
  EXPECT_NE(error_of(folder / "a.yaml", {"catalog=c.db"}).find("in a circle"), std::string::npos);
  testing::write_text(folder / "orphan.yaml", "extends: no-such-recipe\n");
  EXPECT_NE(error_of(folder / "orphan.yaml", {"catalog=c.db"})
                .find("extends: no recipe 'no-such-recipe'"),
            std::string::npos);
  EXPECT_NE(error_of(sample_recipe("sample-self"), {"catalog=c.db", "extends=sample-pretrain"}),
            "");
}

// The smoothness scale by name: the toolkit's width, the paper's raw D, the released D/20.
TEST(TrainingRecipe, SmoothnessScalesHaveNames) {
  const fs::path self = sample_recipe("sample-self");
  EXPECT_DOUBLE_EQ(load_training_recipe(self, {"catalog=c.db"}).loss.smoothness_scale, 0.0);
  EXPECT_DOUBLE_EQ(load_training_recipe(self, {"catalog=c.db", "loss.smoothness_scale=raw"})
                       .loss.smoothness_scale,
                   1.0);
  EXPECT_DOUBLE_EQ(load_training_recipe(self, {"catalog=c.db", "loss.smoothness_scale=released"})
                       .loss.smoothness_scale,
                   0.05);
  EXPECT_NE(error_of(self, {"catalog=c.db", "loss.smoothness_scale=wide"}), "");
}

// Every key the writer writes, the reader reads back to the same recipe: the resolved recipe of
// every shipped manifest, saved as a manifest, loads to the same resolved recipe.
TEST(TrainingRecipe, WhatIsWrittenReadsBackToTheSameRecipe) {
  testing::TemporaryFolder folder;
  std::size_t count = 0;
  for (const auto& entry : fs::directory_iterator(data::default_manifest_folder() / "train")) {
    if (entry.path().extension() != ".yaml") continue;
    std::vector<std::string> overrides{"catalog=c.db", "init=i.ckpt", "foundation=random"};
    if (error_of(entry.path(), overrides).find("teacher") != std::string::npos)
      overrides.push_back("teacher=t.ckpt");  // a distill recipe
    nlohmann::json resolved = load_training_recipe(entry.path(), overrides).to_json();
    resolved.erase("manifest");  // where it was read from: written, never read
    const fs::path saved = folder / entry.path().filename();
    testing::write_text(saved, resolved.dump(2));  // JSON is YAML
    nlohmann::json again = load_training_recipe(saved).to_json();
    again.erase("manifest");
    EXPECT_EQ(again, resolved) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 11u);
}

TEST(TrainingRecipe, AResumedRunMayChangeHowLongAndHowOftenNotWhat) {
  const fs::path self = sample_recipe("sample-self");
  const nlohmann::json identity =
      training_identity(load_training_recipe(self, {"catalog=c.db"}).to_json());
  for (const char* how : {"steps=9", "checkpoint_every=3", "threads=2", "catalog=d.db",
                          "init=other.ckpt", "validation_pairs=2", "validation_iterations=4"})
    EXPECT_EQ(training_identity(load_training_recipe(self, {"catalog=c.db", how}).to_json()),
              identity)
        << how;
  for (const char* what :
       {"lr=1e-3", "loss.tau=2", "augment.occlusion=0.1", "seed=4", "crop=64,64", "weathers=fog"})
    EXPECT_NE(training_identity(load_training_recipe(self, {"catalog=c.db", what}).to_json()),
              identity)
        << what;
  // A run recorded with its network keys as the manifest gave them, and without a key added
  // since (its default then), is the same run.
  nlohmann::json recorded = load_training_recipe(self, {"catalog=c.db"}).to_json();
  recorded["network"] = nlohmann::json::parse(R"({"encoder": "custom", "embed_dim": 32,
      "depth": 4, "num_heads": 2, "position_grid": 8, "taps": [0, 1, 2, 3],
      "dpt_channels": [16, 16, 16, 16], "features": 32, "hidden_dims": 32, "n_gru_layers": 2,
      "corr_levels": 3, "corr_radius": 3, "variant": "paper"})");  // networks/small.yaml
  recorded["loss"].erase("consistency_ground_truth_mask");
  EXPECT_EQ(training_identity(recorded), identity);
}

// The released steps' mix: Virtual KITTI 2 twice; a repeat of 0 drops a dataset, and a mix of
// what has no adapter, of the recipe's own dataset or of no map is named.
TEST(TrainingRecipe, AMixNamesOtherDatasetsAndHowOftenEachJoinsAnEpoch) {
  const fs::path released = sample_recipe("drivingstereo-self-released");
  const std::vector<std::string> run{"catalog=c.db", "init=i.ckpt", "foundation=random"};
  EXPECT_EQ(load_training_recipe(released, run).data.mixed_datasets,
            (std::map<std::string, int>{{"vkitti2", 2}}));
  std::vector<std::string> without = run;
  without.push_back("mix.vkitti2=0");
  EXPECT_TRUE(load_training_recipe(released, without).data.mixed_datasets.empty());
  EXPECT_TRUE(
      load_training_recipe(sample_recipe("drivingstereo-self"), run).data.mixed_datasets.empty());
  const fs::path self = sample_recipe("sample-self");
  EXPECT_NE(error_of(self, {"catalog=c.db", "mix.nosuch=1"}).find("no dataset adapter 'nosuch'"),
            std::string::npos);
  EXPECT_NE(error_of(self, {"catalog=c.db", "mix=3"}).find("mix: must be a map"),
            std::string::npos);
  EXPECT_NE(error_of(self, {"catalog=c.db", "mix.vkitti2=-1"}).find("mix.vkitti2"),
            std::string::npos);
  EXPECT_NE(error_of(self, {"catalog=c.db", "mix.vkitti2=1e9"}).find("mix.vkitti2"),
            std::string::npos);
  EXPECT_NE(error_of(self, {"catalog=c.db", "dataset=vkitti2", "mix.vkitti2=1"})
                .find("the recipe's dataset"),
            std::string::npos);
}

// The released schedules: the pre-training anneals linearly, and each script's OneCycleLR runs
// past its last step (num_steps + 100, + 10).
TEST(TrainingRecipe, TheReleasedSchedulesAnnealAsTheScriptsDo) {
  const std::vector<std::string> run{"catalog=c.db", "init=i.ckpt", "foundation=random"};
  const TrainingRecipe pretrain =
      load_training_recipe(sample_recipe("sceneflow-pretrain-released"), run);
  EXPECT_EQ(pretrain.schedule.anneal, Anneal::kLinear);
  EXPECT_EQ(pretrain.schedule.one_cycle().total_steps, 10000 + 100);
  EXPECT_EQ(load_training_recipe(sample_recipe("drivingstereo-self-released"), run)
                .schedule.one_cycle()
                .total_steps,
            10000 + 10);
  const TrainingRecipe paper = load_training_recipe(sample_recipe("sceneflow-pretrain"), run);
  EXPECT_EQ(paper.schedule.anneal, Anneal::kCosine);
  EXPECT_EQ(paper.schedule.one_cycle().total_steps, paper.schedule.steps);
  EXPECT_NE(error_of(sample_recipe("sample-self"), {"catalog=c.db", "anneal=step"}).find("anneal"),
            std::string::npos);
}

TEST(TrainingRecipe, BadInputIsNamedBeforeAnythingRuns) {
  const fs::path self = sample_recipe("sample-self");
  EXPECT_NE(error_of(self, {}).find("catalog"), std::string::npos);
  EXPECT_NE(error_of(self, {"catalog=c.db", "loss.taw=1"}).find("loss.taw: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of(self, {"catalog=c.db", "stepz=3"}).find("stepz: unknown key"),
            std::string::npos);
  EXPECT_NE(
      error_of(self, {"catalog=c.db", "steps=many"}).find("steps: 'many' is not a whole number"),
      std::string::npos);
  EXPECT_NE(error_of(self, {"catalog=c.db", "crop=100,96"}).find("multiples of 32"),
            std::string::npos);
  // Numbers: decimal, in range and said so; a list may be written in brackets.
  EXPECT_NE(error_of(self, {"catalog=c.db", "seed=18446744073709551616"})
                .find("seed: '18446744073709551616' is out of range"),
            std::string::npos);
  EXPECT_NE(
      error_of(self, {"catalog=c.db", "lr=0x1p-12"}).find("lr: '0x1p-12' is not a finite number"),
      std::string::npos);
  EXPECT_EQ(load_training_recipe(self, {"catalog=c.db", "crop=[64,32]"}).data.crop_width, 64);
  EXPECT_NE(error_of(self, {"catalog=c.db", "loss.feature_distance=dot"}).find("dot"),
            std::string::npos);
  EXPECT_NE(error_of(sample_recipe("sample-distill"), {"catalog=c.db"}).find("teacher"),
            std::string::npos);
  EXPECT_NE(error_of(sample_recipe("sample-pretrain"), {"catalog=c.db", "weathers=fog"})
                .find("clear pairs only"),
            std::string::npos);
  EXPECT_NE(error_of(self, {"catalog=c.db", "network=huge"}).find("no network file 'huge'"),
            std::string::npos);
  EXPECT_NE(error_of(self, {"nothing"}).find("key=value"), std::string::npos);

  testing::TemporaryFolder folder;
  testing::write_text(folder / "broken.yaml", "step: self\ncatalog: c.db\n? [a]: 1\n");
  EXPECT_FALSE(error_of(folder / "broken.yaml", {}).empty());
  testing::write_text(folder / "step.yaml", "step: finetune\ncatalog: c.db\n");
  EXPECT_NE(error_of(folder / "step.yaml", {}).find("unknown step 'finetune'"), std::string::npos);
}

}  // namespace
}  // namespace rose::train
