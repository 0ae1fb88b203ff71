// Validation while training scores the network as rose-bench scores it: the same pairs per split
// label, the same metrics, so the curves of a training and the tables of its benchmark agree.

#include "rose/train/validation.h"

#include <gtest/gtest.h>

#include "rose/core/error.h"
#include "rose/data/dataset_manifest.h"
#include "rose/eval/benchmark_run.h"
#include "rose/eval/rose_network_predictor.h"
#include "rose/eval/run_results.h"
#include "rose/model/rose_network.h"
#include "rose/train/training_recipe.h"
#include "rose/translate/synthesis_pipeline.h"
#include "test_support.h"

namespace rose::train {
namespace {

namespace fs = std::filesystem;

constexpr int kValidationIterations = 2;

class ValidationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    catalog_ = testing::index_street_scene(folder_.path(), 3, 160, 64);
    translate::SynthesisOptions synthesis;
    synthesis.output_root = folder_ / "adverse";
    synthesis.weathers = {"fog"};
    synthesis.preset_folders = translate::preset_folders(data::default_manifest_folder());
    synthesis.jobs = 1;
    translate::run_synthesis(*catalog_, synthesis);
    // The sample recipes' small network, its weights drawn from a fixed seed.
    const TrainingRecipe recipe = load_training_recipe(
        data::default_manifest_folder() / "train" / "sample-pretrain.yaml", {"catalog=c.db"});
    torch::manual_seed(5);
    network_ = model::RoseNetwork(*recipe.network);
    network_->eval();
  }

  ValidationOptions options() const {
    ValidationOptions validation;
    validation.catalog = folder_ / "c.db";
    validation.splits = {"training"};
    validation.iterations = kValidationIterations;
    return validation;
  }

  testing::TemporaryFolder folder_;
  std::unique_ptr<catalog::Catalog> catalog_;
  model::RoseNetwork network_{nullptr};
};

// What a recipe's validation scores: its first catalog, its splits or else the training split,
// and its pairs, holdout, iterations and disparity cap.
TEST(ValidationOptions, AreTheRecipesValidationKeys) {
  const fs::path manifest = data::default_manifest_folder() / "train" / "sample-self.yaml";
  ValidationOptions options = validation_options(load_training_recipe(
      manifest,
      {"catalog=a.db,b.db", "split=training", "validation_pairs=3", "validation_holdout=0.25",
       "validation_iterations=5", "loss.max_disparity=96"},
      /*for_running=*/false));
  EXPECT_EQ(options.catalog, "a.db");
  EXPECT_EQ(options.splits, std::vector<std::string>{"training"});
  EXPECT_EQ(options.max_pairs_per_label, 3u);
  EXPECT_EQ(options.holdout, 0.25);
  EXPECT_EQ(options.iterations, 5);
  EXPECT_EQ(options.max_disparity, 96.0);
  options = validation_options(load_training_recipe(
      manifest, {"catalog=a.db", "split=training", "validation_split=testing,val"}, false));
  EXPECT_EQ(options.splits, (std::vector<std::string>{"testing", "val"}));
}

TEST_F(ValidationTest, ScoresEachSplitLabelAsRoseBenchScoresTheSameNetwork) {
  const Validation validation(options());
  EXPECT_EQ(validation.pairs(), 6u);  // 3 clear pairs, 3 foggy renditions
  const std::vector<catalog::ValidationScore> scores = validation.score(network_.ptr(), false);
  ASSERT_EQ(scores.size(), 2u);

  eval::BenchmarkOptions benchmark;
  benchmark.name = "validation";
  benchmark.predictor_spec = "rose:in-training";
  benchmark.scoring.max_disparity = options().max_disparity;
  benchmark.selection.splits = {"training"};
  benchmark.jobs = 1;
  const auto predictor =
      eval::make_rose_network_predictor(network_.ptr(), kValidationIterations, false);
  eval::run_benchmark(*catalog_, *predictor, benchmark);
  const eval::RunResults results = eval::load_run_results(*catalog_, "validation");
  for (const catalog::ValidationScore& score : scores) {
    SCOPED_TRACE(score.label);
    ASSERT_TRUE(results.splits.count(score.label));
    const eval::SplitResults& split = results.splits.at(score.label);
    EXPECT_EQ(score.pairs, split.images.size());
    const eval::Metrics metrics = split.metrics(eval::Aggregation::kImageMean);
    ASSERT_TRUE(score.epe && score.bad_3);
    EXPECT_NEAR(*score.epe, metrics.epe, 1e-9);
    EXPECT_NEAR(*score.bad_3, metrics.bad[3], 1e-9);
  }
  EXPECT_EQ(scores[0].label, "clear");
  EXPECT_EQ(scores[1].label, "syn-fog");
}

TEST_F(ValidationTest, TakesAtMostTheAskedPairsPerLabelAndTheSameOnesEachTime) {
  ValidationOptions few = options();
  few.max_pairs_per_label = 1;
  const Validation validation(few);
  EXPECT_EQ(validation.pairs(), 2u);
  const auto first = validation.score(network_.ptr(), false);
  const auto second = validation.score(network_.ptr(), false);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].pairs, 1u);
    ASSERT_TRUE(first[i].epe);
    EXPECT_EQ(first[i].epe, second[i].epe);
  }
}

TEST_F(ValidationTest, SplitsWithoutAPairToScoreAreRefusedNamingTheCatalog) {
  ValidationOptions none = options();
  none.splits = {"testing"};
  try {
    Validation validation(none);
    FAIL() << "a validation without pairs was accepted";
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), folder_ / "c.db");
    EXPECT_NE(std::string(error.what()).find("testing"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace rose::train
