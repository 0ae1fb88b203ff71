// rose-bench merge's policy: the benchmarks of shard catalogs folded into the catalog they were
// copied from, items by sample and rendition, the kept predictions re-chosen across shards, and
// any shard that does not fit refused by name before anything is written.

#include "rose/eval/benchmark_merge.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>

#include "benchmark_rows_fixture.h"
#include "rose/catalog/rendition_store.h"
#include "rose/core/error.h"
#include "rose/eval/kept_prediction.h"

namespace rose::eval {
namespace {

using namespace catalog;  // the rows a merge reads and writes
using testing::TemporaryFolder;

class BenchmarkMergeTest : public testing::BenchmarkRowsTest {
 protected:
  // Records a done item with this EPE (100 valid pixels) and keeps it as the best and the worst
  // of its split, as a run scoring only it would.
  static std::int64_t score_alone(BenchmarkStore& store, std::int64_t benchmark,
                                  const BenchmarkItem& item, double epe) {
    const std::int64_t id = store.record(item);
    for (const PanelRank rank : {PanelRank::kBest, PanelRank::kWorst})
      keep_prediction(
          store, benchmark,
          {item.split_label, rank, id, 0, 0, epe, cv::Mat1f(2, 3, static_cast<float>(epe))});
    return id;
  }
};

TEST_F(BenchmarkMergeTest, FoldsItemsCountsPanelsAndPeakMemoryOfShards) {
  const std::unique_ptr<Catalog> first = shard_copy("shard-0.db");
  const std::unique_ptr<Catalog> second = shard_copy("shard-1.db");
  const auto run_share = [&](Catalog& shard, std::int64_t sample, double abs_error_sum,
                             std::int64_t peak, const std::string& share) {
    BenchmarkStore store(shard);
    const std::int64_t benchmark = store.save(shard_record("b", share));
    score_alone(store, benchmark, done_item(benchmark, sample, abs_error_sum),
                abs_error_sum / 100.0);
    store.set_peak_memory(benchmark, peak);
  };
  run_share(*first, samples_[0], 150.0, 300, "0/2");
  run_share(*second, samples_[1], 250.0, 700, "1/2");

  BenchmarkStore store(*catalog_);
  const BenchmarkMergeSummary summary =
      merge_benchmark_shards(store.catalog(), {first->path(), second->path()});
  EXPECT_EQ(summary.benchmarks, 1u);
  EXPECT_EQ(summary.items, 2u);
  EXPECT_EQ(summary.failures_not_merged, 0u);
  EXPECT_EQ(summary.unmatched, 0u);
  EXPECT_EQ(summary.skipped_benchmarks, 0u);

  const BenchmarkRecord merged = *store.find("b");
  EXPECT_EQ(merged.predictor_version, "1");
  EXPECT_EQ(merged.peak_memory_bytes, 700);  // the largest of the shards'
  EXPECT_EQ(nlohmann::json::parse(merged.options_json), nlohmann::json({{"jobs", 1}}));
  const auto items = store.items(merged.id, /*with_counts=*/true);
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items.at({samples_[0], 0}).score.at(Scope::kFilled, Region::kAll)->abs_error_sum,
            150.0);
  EXPECT_EQ(items.at({samples_[1], 0}).score.at(Scope::kEst, Region::kAll)->abs_error_sum, 250.0);
  EXPECT_EQ(items.at({samples_[1], 0}).latency_ms, 12.5);
  EXPECT_EQ(items.at({samples_[1], 0}).score.predicted_pixels, 90);

  // Best of the split from the first shard, worst from the second, each naming this catalog's
  // item and carrying its picture.
  const std::vector<KeptPrediction> kept = kept_predictions(store, merged.id);
  ASSERT_EQ(kept.size(), 2u);
  for (const KeptPrediction& prediction : kept) {
    const bool best = prediction.rank == PanelRank::kBest;
    const std::int64_t sample = best ? samples_[0] : samples_[1];
    EXPECT_EQ(prediction.sample_id, sample);
    EXPECT_EQ(prediction.item_id, items.at({sample, 0}).id);
    EXPECT_DOUBLE_EQ(prediction.epe, best ? 1.5 : 2.5);
    EXPECT_NEAR(prediction.disparity(1, 2), best ? 1.5 : 2.5, 1e-2);
  }

  // Merging the same shards again changes nothing: their items are no later than the catalog's.
  const BenchmarkMergeSummary again =
      merge_benchmark_shards(store.catalog(), {first->path(), second->path()});
  EXPECT_EQ(again.items, 0u);
  EXPECT_EQ(again.failures_not_merged, 0u);
  EXPECT_EQ(store.items(merged.id).size(), 2u);
  EXPECT_EQ(kept_predictions(store, merged.id, false).size(), 2u);
}

TEST_F(BenchmarkMergeTest, KeepsTheCatalogsPanelUnlessAShardBeatsItAndTiesGoToTheFirstPair) {
  BenchmarkStore store(*catalog_);
  const std::int64_t benchmark = store.save(sgbm_record("b"));
  score_alone(store, benchmark, done_item(benchmark, samples_[1], 200.0), 2.0);
  const std::unique_ptr<Catalog> shard = shard_copy("shard.db");
  {
    // The shard rescored the first sample with the catalog's EPE: a tie, which a single run gives
    // to the pair it scores first (the first sample), as best and as worst.
    BenchmarkStore shard_store(*shard);
    const std::int64_t id = shard_store.save(shard_record("b", "0/1"));
    score_alone(shard_store, id, done_item(id, samples_[0], 200.0), 2.0);
  }
  merge_benchmark_shards(store.catalog(), {shard->path()});
  for (const KeptPrediction& kept : kept_predictions(store, benchmark, false))
    EXPECT_EQ(kept.sample_id, samples_[0]) << panel_rank_name(kept.rank);

  // A worse pair in a later shard takes the worst place only.
  const std::unique_ptr<Catalog> later = shard_copy("later.db");
  {
    BenchmarkStore shard_store(*later);
    const std::int64_t id = shard_store.save(shard_record("b", "0/1"));
    BenchmarkItem worse = done_item(id, samples_[1], 900.0);
    const std::int64_t item = shard_store.record(worse);
    keep_prediction(shard_store, id,
                    {"clear", PanelRank::kWorst, item, 0, 0, 9.0, cv::Mat1f(2, 3, 9.0f)});
  }
  merge_benchmark_shards(store.catalog(), {later->path()});
  const std::vector<KeptPrediction> kept = kept_predictions(store, benchmark, false);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].rank, PanelRank::kBest);
  EXPECT_EQ(kept[0].sample_id, samples_[0]);
  EXPECT_EQ(kept[1].sample_id, samples_[1]);
  EXPECT_DOUBLE_EQ(kept[1].epe, 9.0);
}

TEST_F(BenchmarkMergeTest, AShardsFailureNeverReplacesADoneItem) {
  BenchmarkStore store(*catalog_);
  const std::int64_t benchmark = store.save(sgbm_record("b"));
  store.record(done_item(benchmark, samples_[0], 150.0));
  BenchmarkItem failed = done_item(benchmark, samples_[1], 0.0);
  failed.status = ItemStatus::kFailed;
  failed.problem = "unreadable";
  store.record(failed);
  const std::unique_ptr<Catalog> shard = shard_copy("shard.db");
  {
    // Scored later in the shard: the first sample fails, the second is done.
    BenchmarkStore shard_store(*shard);
    const std::int64_t id = shard_store.save(shard_record("b", "0/1"));
    BenchmarkItem now_failed = done_item(id, samples_[0], 0.0);
    now_failed.status = ItemStatus::kFailed;
    now_failed.problem = "prediction missing";
    now_failed.created_at = "2999-01-01T00:00:00.000Z";
    shard_store.record(now_failed);
    BenchmarkItem now_done = done_item(id, samples_[1], 400.0);
    now_done.created_at = "2999-01-01T00:00:00.000Z";
    shard_store.record(now_done);
  }
  const BenchmarkMergeSummary summary = merge_benchmark_shards(store.catalog(), {shard->path()});
  EXPECT_EQ(summary.items, 1u);
  EXPECT_EQ(summary.failures_not_merged, 1u);
  const auto items = store.items(benchmark, /*with_counts=*/true);
  EXPECT_EQ(items.at({samples_[0], 0}).status, ItemStatus::kDone);
  EXPECT_EQ(items.at({samples_[0], 0}).score.at(Scope::kFilled, Region::kAll)->abs_error_sum,
            150.0);
  EXPECT_EQ(items.at({samples_[1], 0}).status, ItemStatus::kDone);
  EXPECT_EQ(items.at({samples_[1], 0}).score.at(Scope::kFilled, Region::kAll)->abs_error_sum,
            400.0);
  EXPECT_TRUE(items.at({samples_[1], 0}).problem.empty());
}

TEST_F(BenchmarkMergeTest, AConflictingOrBadShardChangesNothing) {
  BenchmarkStore store(*catalog_);
  const std::unique_ptr<Catalog> good = shard_copy("good.db");
  const std::unique_ptr<Catalog> other = shard_copy("other.db");
  {
    BenchmarkStore shard_store(*good);
    const std::int64_t id = shard_store.save(shard_record("b", "0/2"));
    score_alone(shard_store, id, done_item(id, samples_[0], 150.0), 1.5);
  }
  {
    BenchmarkStore shard_store(*other);
    BenchmarkRecord record = shard_record("b", "1/2");
    record.scoring.interpolate = false;
    const std::int64_t id = shard_store.save(record);
    shard_store.record(done_item(id, samples_[1], 150.0));
  }
  // Two shards of one name scored differently: the second is named, nothing is merged.
  try {
    merge_benchmark_shards(store.catalog(), {good->path(), other->path()});
    ADD_FAILURE() << "merged shards of different scoring options";
  } catch (const core::MismatchError& error) {
    EXPECT_EQ(error.path(), other->path());
    EXPECT_NE(std::string(error.what()).find("interpolate false"), std::string::npos)
        << error.what();
    EXPECT_NE(std::string(error.what()).find(good->path().string()), std::string::npos)
        << error.what();
  }
  EXPECT_FALSE(store.find("b"));

  // Another predictor version or other weights than the catalog's benchmark of the name.
  BenchmarkRecord here = sgbm_record("b");
  here.weights_hash = "aaaa";
  store.save(here);
  {
    BenchmarkStore shard_store(*good);
    BenchmarkRecord record = shard_record("b", "0/2");
    record.weights_hash = "bbbb";
    shard_store.save(record);
  }
  try {
    merge_benchmark_shards(store.catalog(), {good->path()});
    ADD_FAILURE() << "merged a shard scored with other weights";
  } catch (const core::MismatchError& error) {
    EXPECT_EQ(error.path(), good->path());
    EXPECT_NE(std::string(error.what()).find("weights bbbb"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("weights aaaa"), std::string::npos) << error.what();
  }
  EXPECT_TRUE(store.items(store.find("b")->id).empty());

  // A file that is no catalog after a good shard: named, and nothing of the good one is merged.
  {
    BenchmarkStore shard_store(*good);
    BenchmarkRecord record = shard_record("b", "0/2");
    record.weights_hash = here.weights_hash;
    shard_store.save(record);
  }
  const std::filesystem::path text = folder_ / "text.db";
  testing::write_bytes(text, "not a catalog");
  EXPECT_THROW(
      {
        try {
          merge_benchmark_shards(store.catalog(), {good->path(), text});
        } catch (const core::FileError& error) {
          EXPECT_EQ(error.path(), text) << error.what();
          throw;
        }
      },
      core::FileError);
  EXPECT_TRUE(store.items(store.find("b")->id).empty());
  EXPECT_TRUE(kept_predictions(store, store.find("b")->id, false).empty());
  // The catalog is no shard of its own.
  EXPECT_THROW(merge_benchmark_shards(store.catalog(), {catalog_->path()}), core::UsageError);
  // With the weights agreeing, the good shard merges.
  EXPECT_EQ(merge_benchmark_shards(store.catalog(), {good->path()}).items, 1u);
}

TEST_F(BenchmarkMergeTest, LeavesTheBenchmarksTheShardsDidNotRunAsShards) {
  // The catalog has another benchmark when the copies are made; while the array runs, it is
  // rerun with --force under another predictor version and keeps one item only.
  BenchmarkStore store(*catalog_);
  const std::int64_t other = store.save(sgbm_record("other"));
  store.record(done_item(other, samples_[0], 100.0));
  store.record(done_item(other, samples_[1], 100.0));
  const std::unique_ptr<Catalog> shard = shard_copy("shard.db");
  BenchmarkRecord rerun = sgbm_record("other");
  rerun.predictor_version = "2";
  store.save(rerun);
  store.clear_items(other);
  BenchmarkItem rescored = done_item(other, samples_[0], 300.0);
  rescored.created_at = "2999-01-01T00:00:00.000Z";  // a forced rerun's item is the newest
  store.record(rescored);
  {
    BenchmarkStore shard_store(*shard);
    const std::int64_t id = shard_store.save(shard_record("b", "0/1"));
    shard_store.record(done_item(id, samples_[1], 150.0));
  }

  // No mismatch for the other benchmark, and its cleared item does not come back from the copy.
  const BenchmarkMergeSummary summary = merge_benchmark_shards(store.catalog(), {shard->path()});
  EXPECT_EQ(summary.benchmarks, 1u);
  EXPECT_EQ(summary.items, 1u);
  EXPECT_EQ(summary.skipped_benchmarks, 1u);
  const auto items = store.items(other, /*with_counts=*/true);
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items.at({samples_[0], 0}).score.at(Scope::kFilled, Region::kAll)->abs_error_sum,
            300.0);
  EXPECT_EQ(store.find("other")->predictor_version, "2");
  EXPECT_EQ(store.items(store.find("b")->id).size(), 1u);
}

TEST_F(BenchmarkMergeTest, LeavesTheScoresOfARenditionMadeAgainSinceTheShardRan) {
  // A rendition of the first sample, in a folder it keeps when it is made again.
  RenditionRecord rendition;
  rendition.sample_id = samples_[0];
  rendition.weather = "fog";
  rendition.severity = 1;
  rendition.translator = "physics:fog";
  rendition.translator_version = "1";
  rendition.output_root = (folder_ / "adverse").string();
  rendition.folder = "fog-1";
  rendition.split_label = "syn-fog";
  rendition.left_path = "fog-1/left.png";
  rendition.right_path = "fog-1/right.png";
  rendition.left_hash = "aaaa";
  rendition.right_hash = "bbbb";
  RenditionStore(*catalog_).record(rendition);
  const std::int64_t rendition_id = RenditionStore(*catalog_).all().at(0).id;
  const std::unique_ptr<Catalog> shard = shard_copy("shard.db");
  {
    BenchmarkStore shard_store(*shard);
    const std::int64_t id = shard_store.save(shard_record("b", "0/1"));
    for (const std::int64_t sample : samples_) shard_store.record(done_item(id, sample, 150.0));
    BenchmarkItem of_rendition = done_item(id, samples_[0], 250.0);
    of_rendition.rendition_id = RenditionStore(*shard).all().at(0).id;
    of_rendition.split_label = rendition.split_label;
    of_rendition.input_hash = rendition.left_hash;  // what a run records: the image it scored
    shard_store.record(of_rendition);
  }

  // Made again into the same folder while the shard ran: another image, not the one scored.
  rendition.left_hash = "cccc";
  RenditionStore(*catalog_).record(rendition);
  BenchmarkStore store(*catalog_);
  const BenchmarkMergeSummary summary = merge_benchmark_shards(store.catalog(), {shard->path()});
  EXPECT_EQ(summary.items, 2u);  // the samples' own pairs
  EXPECT_EQ(summary.unmatched, 1u);
  EXPECT_FALSE(store.items(store.find("b")->id).count({samples_[0], rendition_id}));

  // The rendition as the shard scored it merges.
  rendition.left_hash = "aaaa";
  RenditionStore(*catalog_).record(rendition);
  const BenchmarkMergeSummary again = merge_benchmark_shards(store.catalog(), {shard->path()});
  EXPECT_EQ(again.unmatched, 0u);
  EXPECT_EQ(again.items, 1u);
  const auto items = store.items(store.find("b")->id);
  ASSERT_TRUE(items.count({samples_[0], rendition_id}));
  EXPECT_EQ(items.at({samples_[0], rendition_id}).input_hash, "aaaa");
}

TEST_F(BenchmarkMergeTest, KeepsEachSharesBestWhenTheCatalogsBestIsRescoredWorse) {
  // The catalog keeps the first sample as best and worst of its split. Its shard rescores it
  // worse; the other shard keeps the best of its own share (the second sample), as a shard's
  // run does when it does not start from the panels of other shares.
  BenchmarkStore store(*catalog_);
  const std::int64_t benchmark = store.save(sgbm_record("b"));
  score_alone(store, benchmark, done_item(benchmark, samples_[0], 100.0), 1.0);
  const std::unique_ptr<Catalog> first = shard_copy("shard-0.db");
  const std::unique_ptr<Catalog> second = shard_copy("shard-1.db");
  const auto rescore = [&](Catalog& shard, const std::string& share, std::int64_t sample,
                           double epe) {
    BenchmarkStore shard_store(shard);
    const std::int64_t id = shard_store.save(shard_record("b", share));
    BenchmarkItem item = done_item(id, sample, 100.0 * epe);
    item.created_at = "2999-01-01T00:00:00.000Z";
    score_alone(shard_store, id, item, epe);
  };
  rescore(*first, "0/2", samples_[0], 5.0);
  rescore(*second, "1/2", samples_[1], 2.0);

  merge_benchmark_shards(store.catalog(), {first->path(), second->path()});
  const std::vector<KeptPrediction> kept = kept_predictions(store, benchmark, false);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].rank, PanelRank::kBest);
  EXPECT_EQ(kept[0].sample_id, samples_[1]);
  EXPECT_DOUBLE_EQ(kept[0].epe, 2.0);
  EXPECT_EQ(kept[1].rank, PanelRank::kWorst);
  EXPECT_EQ(kept[1].sample_id, samples_[0]);
  EXPECT_DOUBLE_EQ(kept[1].epe, 5.0);
}

TEST_F(BenchmarkMergeTest, RefusesShardsOfOtherSelectionsOrOptions) {
  const auto run_share = [&](const std::string& path, const std::string& share,
                             const nlohmann::json& options) {
    const std::unique_ptr<Catalog> shard = shard_copy(path);
    BenchmarkStore shard_store(*shard);
    BenchmarkRecord record = shard_record("b", share);
    nlohmann::json recorded = nlohmann::json::parse(record.options_json);
    recorded.update(options);
    record.options_json = recorded.dump();
    const std::int64_t id = shard_store.save(record);
    shard_store.record(done_item(id, samples_[share == "0/2" ? 0 : 1], 150.0));
    return shard->path();
  };
  const nlohmann::json laptop = {{"cpu", "Laptop CPU"}, {"threads", 4}, {"device", "cpu"}};
  const nlohmann::json node = {
      {"cpu", "Node CPU"}, {"threads", 64}, {"device", "cuda:0"}, {"gpus", {"NVIDIA H100"}}};
  const std::filesystem::path fog =
      run_share("fog.db", "0/2", {{"labels", {"syn-fog"}}, {"hardware", laptop}});
  const std::filesystem::path rain = run_share("rain.db", "1/2", {{"labels", {"syn-rain"}}});
  // Another number of workers, or another machine, is no other run.
  const std::filesystem::path more_jobs =
      run_share("jobs.db", "1/2", {{"labels", {"syn-fog"}}, {"jobs", 8}, {"hardware", node}});
  const std::filesystem::path seen =
      run_share("seen.db", "1/2", {{"labels", {"syn-fog"}}, {"allow_seen", true}});

  BenchmarkStore store(*catalog_);
  for (const auto& [shard, option] : {std::pair{rain, "labels"}, std::pair{seen, "allow_seen"}}) {
    try {
      merge_benchmark_shards(store.catalog(), {fog, shard});
      ADD_FAILURE() << "merged shards of other options: " << option;
    } catch (const core::MismatchError& error) {
      EXPECT_EQ(error.path(), shard);
      const std::string message = error.what();
      EXPECT_NE(message.find(std::string("option ") + option), std::string::npos) << message;
      EXPECT_NE(message.find(fog.string()), std::string::npos) << message;
    }
    EXPECT_FALSE(store.find("b"));
  }
  EXPECT_EQ(merge_benchmark_shards(store.catalog(), {fog, more_jobs}).items, 2u);
  // The merged benchmark names every machine its shards ran on.
  EXPECT_EQ(nlohmann::json::parse(store.find("b")->options_json)["hardware"],
            nlohmann::json::array({laptop, node}));
}

// A shard is data anyone may have edited: options nested 100,000 deep (which crashed the merge
// once), counts no scoring gives and a kept prediction's impossible EPE each refuse the shard, by
// name, before anything of it is merged.
TEST_F(BenchmarkMergeTest, RefusesAShardWithDeeplyNestedOptionsOrImpossibleCounts) {
  const auto refused = [&](const std::filesystem::path& shard, const std::string& problem) {
    BenchmarkStore store(*catalog_);
    try {
      merge_benchmark_shards(store.catalog(), {shard});
      ADD_FAILURE() << "merged a shard holding " << problem;
    } catch (const core::FileError& error) {
      EXPECT_EQ(error.path(), shard);
      EXPECT_NE(std::string(error.what()).find(problem), std::string::npos) << error.what();
    }
    EXPECT_FALSE(store.find("b"));
  };
  {
    const std::unique_ptr<Catalog> shard = shard_copy("deep.db");
    BenchmarkStore shard_store(*shard);
    BenchmarkRecord record = shard_record("b", "0/2");
    record.options_json = "{\"shard\": \"0/2\", \"x\": " + std::string(100'000, '[') +
                          std::string(100'000, ']') + "}";
    shard_store.record(done_item(shard_store.save(record), samples_[0], 150.0));
    refused(shard->path(), "benchmark 'b' options: JSON nested deeper than 64 levels");
  }
  const auto with_counts = [&](const std::string& name,
                               const std::function<void(BenchmarkItem&)>& edit) {
    const std::unique_ptr<Catalog> shard = shard_copy(name);
    BenchmarkStore shard_store(*shard);
    const std::int64_t id = shard_store.save(shard_record("b", "0/2"));
    BenchmarkItem item = done_item(id, samples_[0], 150.0);
    edit(item);
    score_alone(shard_store, id, item, 1.5);
    return shard->path();
  };
  const auto all = [](BenchmarkItem& item) -> ErrorCounts& {
    return *item.score.at(Scope::kFilled, Region::kAll);
  };
  refused(with_counts("over.db", [&](BenchmarkItem& item) { all(item).over[3] = 1000; }),
          "1000 pixels over 3 px of 30 over the lower threshold (filled all)");
  refused(with_counts("sum.db", [&](BenchmarkItem& item) { all(item).abs_error_sum = -1e300; }),
          "a sum of errors of -1e+300 (filled all)");
  refused(with_counts("valid.db", [&](BenchmarkItem& item) { all(item).valid = 1000; }),
          "1000 valid pixels of 100 with ground truth (filled all)");
  refused(
      with_counts("predicted.db", [](BenchmarkItem& item) { item.score.predicted_pixels = 101; }),
      "101 predicted of 100 ground-truth pixels");
  refused(with_counts("d1.db", [&](BenchmarkItem& item) { all(item).d1 = 21; }),
          "21 D1 outliers of 20 pixels over 3 px");
  // The same shard with its counts as scored merges.
  BenchmarkStore store(*catalog_);
  EXPECT_EQ(merge_benchmark_shards(store.catalog(), {with_counts("good.db", [](BenchmarkItem&) {})})
                .items,
            1u);
}

}  // namespace
}  // namespace rose::eval
