// Benchmark runs over a catalog: per-label items for samples and renditions, failures recorded
// with reasons, resuming (panels a killed run never wrote included), and the rules for reusing a
// name.

#include "rose/eval/benchmark_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "rose/catalog/benchmark_store.h"
#include "rose/catalog/dataset_indexer.h"
#include "rose/core/error.h"
#include "rose/data/dataset_manifest.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/disparity_io.h"
#include "rose/data/street_scene.h"
#include "rose/eval/benchmark_suite.h"
#include "rose/eval/kept_prediction.h"
#include "rose/eval/predictor_registry.h"
#include "rose/eval/run_results.h"
#include "rose/translate/synthesis_pipeline.h"
#include "test_support.h"

namespace rose::eval {
namespace {

namespace fs = std::filesystem;
using testing::TemporaryFolder;

class BenchmarkRunTest : public ::testing::Test {
 protected:
  void SetUp() override { catalog_ = testing::index_street_scene(folder_.path(), 3); }

  // Predictions that equal the ground truth, at dir:/training/image_2/<frame>.png.
  fs::path perfect_predictions() {
    const fs::path folder = folder_ / "predictions";
    for (const auto& row : catalog_->samples()) {
      const cv::Mat1f truth =
          data::read_disparity(row.root / *row.sample.files.disparity, data::DisparityOptions{});
      data::write_disparity(folder / row.sample.files.left, truth);
    }
    return folder;
  }

  BenchmarkOptions options(const std::string& name, const std::string& spec) {
    BenchmarkOptions o;
    o.name = name;
    o.predictor_spec = spec;
    o.jobs = 2;
    return o;
  }

  BenchmarkReport run(const std::string& name, const std::string& spec) {
    auto predictor = make_predictor(spec);
    return run_benchmark(*catalog_, *predictor, options(name, spec));
  }

  TemporaryFolder folder_;
  std::unique_ptr<catalog::Catalog> catalog_;
};

TEST_F(BenchmarkRunTest, PerfectPredictionsScoreZeroAndEverythingIsRecorded) {
  const std::string spec = "dir:" + perfect_predictions().string();
  const BenchmarkReport report = run("perfect", spec);
  EXPECT_EQ(report.items, 3u);
  EXPECT_EQ(report.done, 3u);
  EXPECT_EQ(report.failed, 0u);
  EXPECT_GT(report.peak_memory_bytes, 0);
  const RunResults results = load_run_results(*catalog_, "perfect");
  ASSERT_EQ(results.splits.count("clear"), 1u);
  const SplitResults& clear = results.splits.at("clear");
  EXPECT_EQ(clear.images.size(), 3u);
  EXPECT_DOUBLE_EQ(clear.metrics(Aggregation::kImageMean).epe, 0.0);
  EXPECT_DOUBLE_EQ(clear.density(Aggregation::kPixelWeighted), 100.0);
  // The street scene has noc maps and object maps: every region is recorded.
  catalog::BenchmarkStore store(*catalog_);
  for (const auto& [key, item] : store.items(report.benchmark_id, true))
    for (int r = 0; r < kRegionCount; ++r)
      EXPECT_TRUE(item.score.at(Scope::kFilled, static_cast<Region>(r)).has_value())
          << region_name(static_cast<Region>(r));
}

TEST_F(BenchmarkRunTest, FailuresAreRecordedWithTheFileAndTheRunGoesOn) {
  const fs::path predictions = perfect_predictions();
  const auto samples = catalog_->samples();
  fs::remove(predictions / samples[0].sample.files.left);
  data::write_disparity(predictions / samples[1].sample.files.left, cv::Mat1f(10, 10, 1.0f));
  const BenchmarkReport report = run("broken", "dir:" + predictions.string());
  EXPECT_EQ(report.done, 1u);
  ASSERT_EQ(report.failed, 2u);
  std::string problems;
  for (const BenchmarkFailure& failure : report.failures) problems += failure.problem + "\n";
  EXPECT_NE(problems.find("no prediction file"), std::string::npos) << problems;
  EXPECT_NE(problems.find("10x10 but the ground truth is 160x64"), std::string::npos) << problems;
  EXPECT_NE(problems.find((predictions / samples[1].sample.files.left).string()), std::string::npos)
      << problems;

  // Fixing the files and rerunning scores only what failed.
  data::write_disparity(predictions / samples[1].sample.files.left,
                        data::read_disparity(samples[1].root / *samples[1].sample.files.disparity));
  data::write_disparity(predictions / samples[0].sample.files.left,
                        data::read_disparity(samples[0].root / *samples[0].sample.files.disparity));
  const BenchmarkReport again = run("broken", "dir:" + predictions.string());
  EXPECT_EQ(again.already_done, 1u);
  EXPECT_EQ(again.done, 2u);
  EXPECT_EQ(again.failed, 0u);
}

TEST_F(BenchmarkRunTest, RenditionsAreScoredUnderSyntheticLabels) {
  translate::SynthesisOptions synthesis;
  synthesis.output_root = folder_ / "adverse";
  synthesis.weathers = {"fog", "night"};
  synthesis.preset_folders = translate::preset_folders(data::default_manifest_folder());
  translate::run_synthesis(*catalog_, synthesis);
  synthesis.weathers = {"fog"};
  synthesis.severity = 5;
  translate::run_synthesis(*catalog_, synthesis);

  const BenchmarkReport report = run("sgbm", "sgbm");
  EXPECT_EQ(report.done, 12u);
  const RunResults results = load_run_results(*catalog_, "sgbm");
  std::vector<std::string> labels;
  for (const auto& [label, split] : results.splits) labels.push_back(label);
  EXPECT_EQ(labels, (std::vector<std::string>{"clear", "syn-fog", "syn-fog-s5", "syn-night"}));

  // A selection by label scores only those.
  auto predictor = make_predictor("sgbm");
  BenchmarkOptions only_night = options("night-only", "sgbm");
  only_night.selection.labels = {"syn-night"};
  EXPECT_EQ(run_benchmark(*catalog_, *predictor, only_night).done, 3u);
}

TEST_F(BenchmarkRunTest, ASuiteColumnTakesOnlyTheSplitsItNames) {
  // Frame 0 becomes a test frame; every frame gets a night rendition.
  std::vector<catalog::CatalogSample> rows = catalog_->samples();
  data::StereoSample test_frame = rows.at(0).sample;
  test_frame.split = "testing";
  catalog_->upsert_sample(catalog_->datasets().at(0).id, test_frame, rows.at(0).fingerprint);
  translate::SynthesisOptions synthesis;
  synthesis.output_root = folder_ / "adverse";
  synthesis.weathers = {"night"};
  synthesis.preset_folders = translate::preset_folders(data::default_manifest_folder());
  translate::run_synthesis(*catalog_, synthesis);

  const fs::path suite_file = folder_ / "suite.yaml";
  testing::write_text(suite_file,
                      "name: split-test\nsplits: [training, testing]\ncolumns:\n"
                      "  - {label: clear, splits: [training]}\n"
                      "  - {label: syn-night, splits: [testing]}\n");
  const BenchmarkSuite suite = load_benchmark_suite(suite_file);
  BenchmarkOptions scored = options("by-split", "sgbm");
  scored.selection = suite_selection(suite, std::nullopt);
  auto predictor = make_predictor("sgbm");
  EXPECT_EQ(run_benchmark(*catalog_, *predictor, scored).done, 3u);
  const RunResults results = load_run_results(*catalog_, "by-split");
  EXPECT_EQ(results.splits.at("clear").images.size(), 2u);
  ASSERT_EQ(results.splits.at("syn-night").images.size(), 1u);
  EXPECT_EQ(results.splits.at("syn-night").images[0].sample_id, rows.at(0).sample.id);
  for (const ScoredImage& image : results.splits.at("clear").images)
    EXPECT_NE(image.sample_id, rows.at(0).sample.id);

  // --split narrows to one of the suite's splits, never to another.
  EXPECT_EQ(suite_selection(suite, std::string("testing")).splits,
            std::vector<std::string>{"testing"});
  EXPECT_THROW(suite_selection(suite, std::string("validation")), core::UsageError);
  // A column that would draw from a split the suite does not list is refused, naming the file.
  testing::write_text(suite_file,
                      "name: leaky\nsplits: [testing]\ncolumns:\n"
                      "  - {label: clear, splits: [training]}\n");
  try {
    load_benchmark_suite(suite_file);
    ADD_FAILURE() << "a column outside the suite's splits was accepted";
  } catch (const core::FileError& error) {
    EXPECT_NE(std::string(error.what()).find("suite.yaml"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("training"), std::string::npos) << error.what();
  }
}

// A pair's shard follows from what the pair is, not from its row: a catalog that indexed another
// dataset first (so every id differs) splits the same pairs into the same shares.
TEST_F(BenchmarkRunTest, ShardsTakeTheSamePairsInCatalogsIndexedApart) {
  // An odd number of decoy frames: every id moves by 3, so no parity of ids survives.
  const auto decoy = testing::index_street_scene(folder_ / "decoy", 3);  // folder_/decoy/sample
  catalog::Catalog shifted(folder_ / "shifted.db");
  catalog::index_dataset(shifted, *data::make_dataset_adapter("kitti2015"),
                         folder_ / "decoy" / "sample");
  catalog::index_dataset(shifted, *data::make_dataset_adapter("kitti2015"), folder_ / "sample");
  ASSERT_NE(shifted.samples().back().sample.id, catalog_->samples().back().sample.id);

  const std::string spec = "dir:" + perfect_predictions().string();
  const auto shared_pairs = [&](catalog::Catalog& catalog, int index) {
    auto predictor = make_predictor(spec);
    BenchmarkOptions o = options("shard-" + std::to_string(index), spec);
    o.shard = core::Shard{index, 2};
    const BenchmarkReport report = run_benchmark(catalog, *predictor, o);
    std::set<std::string> pairs;
    std::map<std::int64_t, std::string> left_of;
    for (const auto& row : catalog.samples())
      if (row.root.string().find("decoy") == std::string::npos)
        left_of[row.sample.id] = row.sample.files.left;
    for (const auto& [key, item] : catalog::BenchmarkStore(catalog).items(report.benchmark_id))
      if (left_of.count(item.sample_id))
        pairs.insert(left_of[item.sample_id] + " " + item.split_label);
    return pairs;
  };
  std::set<std::string> all;
  for (int index = 0; index < 2; ++index) {
    const std::set<std::string> here = shared_pairs(*catalog_, index);
    EXPECT_EQ(here, shared_pairs(shifted, index)) << "shard " << index;
    all.insert(here.begin(), here.end());
  }
  EXPECT_EQ(all.size(), 3u);  // the two shares are the three pairs
}

TEST(BenchmarkSuites, ThePaperSuitesScoreTestSplitsOnly) {
  const BenchmarkSuite drivingstereo = load_benchmark_suite(find_benchmark_suite("drivingstereo"));
  for (const SuiteColumn& column : drivingstereo.columns) {
    ASSERT_EQ(column.splits.size(), 1u) << column.label;
    EXPECT_EQ(column.splits[0], column.label == "syn-night" ? "test" : column.label);
  }
  const BenchmarkSuite ms2 = load_benchmark_suite(find_benchmark_suite("ms2"));
  for (const std::string& split : ms2.splits) EXPECT_EQ(split.rfind("test_", 0), 0u) << split;
  for (const SuiteColumn& column : ms2.columns) EXPECT_FALSE(column.splits.empty()) << column.label;
}

TEST_F(BenchmarkRunTest, ARunKilledBeforeWritingItsPanelsScoresTheirItemsAgain) {
  // SGBM's errors differ from pair to pair: the split has a best and a worst pair.
  const BenchmarkReport first = run("sgbm", "sgbm");
  ASSERT_EQ(first.done, 3u);
  catalog::BenchmarkStore store(*catalog_);
  const auto panels_of = [&] {
    std::set<std::tuple<std::string, catalog::PanelRank, std::int64_t, double>> panels;
    for (const KeptPrediction& kept : kept_predictions(store, first.benchmark_id, false))
      panels.insert({kept.split_label, kept.rank, kept.sample_id, kept.epe});
    return panels;
  };
  const auto written = panels_of();
  ASSERT_EQ(written.size(), 2u);
  ASSERT_NE(std::get<2>(*written.begin()), std::get<2>(*written.rbegin()));
  EXPECT_EQ(run("sgbm", "sgbm").items, 0u) << "every pair has its panel: nothing to score";

  // What a run killed between recording its items and writing their panels leaves.
  for (const KeptPrediction& kept : kept_predictions(store, first.benchmark_id, false))
    store.remove_panels_of_item(kept.item_id);
  const BenchmarkReport resumed = run("sgbm", "sgbm");
  EXPECT_EQ(resumed.items, 2u) << "the best and the worst pair, scored again";
  EXPECT_EQ(resumed.already_done, 1u);
  EXPECT_EQ(panels_of(), written);
  EXPECT_EQ(run("sgbm", "sgbm").items, 0u);

  // What a run killed after scoring the best pair again, worse (a remade input), leaves: its
  // recorded EPE above the worst, its panel still the old one.
  const auto best = std::find_if(written.begin(), written.end(), [](const auto& panel) {
    return std::get<1>(panel) == catalog::PanelRank::kBest;
  });
  ASSERT_NE(best, written.end());
  for (auto [key, item] : store.items(first.benchmark_id, true)) {
    if (key.first != std::get<2>(*best)) continue;
    for (auto& by_region : item.score.counts)
      for (auto& counts : by_region)
        if (counts) counts->abs_error_sum += 1000.0 * static_cast<double>(counts->valid);
    store.record(item);
  }
  const BenchmarkReport repaired = run("sgbm", "sgbm");
  EXPECT_GE(repaired.items, 1u) << "the pair whose panel went stale, scored again";
  EXPECT_EQ(panels_of(), written);
  EXPECT_EQ(run("sgbm", "sgbm").items, 0u) << "nothing left to repair";
}

TEST_F(BenchmarkRunTest, ANameIsReusedOnlyWithTheSamePredictorAndScoring) {
  run("bench", "sgbm");
  EXPECT_EQ(run("bench", "sgbm").already_done, 3u);
  EXPECT_THROW(run("bench", "dir:" + perfect_predictions().string()), core::UsageError);
  auto predictor = make_predictor("sgbm");
  BenchmarkOptions other = options("bench", "sgbm");
  other.scoring.max_disparity = 32.0;
  EXPECT_THROW(run_benchmark(*catalog_, *predictor, other), core::UsageError);
  other.force = true;
  EXPECT_EQ(run_benchmark(*catalog_, *predictor, other).done, 3u);
}

// A sharded run cannot be forced (a merge cannot start a benchmark over), and a name report
// --runs could never select is refused.
TEST_F(BenchmarkRunTest, AForcedShardAndANameWithACommaAreRefusedByName) {
  const auto predictor = make_predictor("sgbm");
  BenchmarkOptions forced = options("sharded", "sgbm");
  forced.shard = core::Shard{0, 2};
  forced.force = true;
  try {
    run_benchmark(*catalog_, *predictor, forced);
    FAIL() << "a forced shard was accepted";
  } catch (const core::UsageError& error) {
    EXPECT_NE(std::string(error.what()).find("--force with --shard 0/2"), std::string::npos)
        << error.what();
  }
  try {
    run_benchmark(*catalog_, *predictor, options("sgbm,tuned", "sgbm"));
    FAIL() << "a name with a comma was accepted";
  } catch (const core::UsageError& error) {
    EXPECT_NE(std::string(error.what()).find("report --runs could never select it"),
              std::string::npos)
        << error.what();
  }
  EXPECT_TRUE(catalog::BenchmarkStore(*catalog_).all().empty());
}

}  // namespace
}  // namespace rose::eval
