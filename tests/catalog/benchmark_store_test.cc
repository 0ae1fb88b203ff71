// The benchmark tables: runs with typed scoring options, items with their counts, and the
// predictions kept for a report's pictures.

#include "rose/catalog/benchmark_store.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rose/core/error.h"
#include "test_support.h"

namespace rose::catalog {
namespace {

using testing::TemporaryFolder;

class BenchmarkStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    catalog_ = testing::index_street_scene(folder_.path(), 2);
    for (const catalog::CatalogSample& row : catalog_->samples()) samples_.push_back(row.sample.id);
  }

  static BenchmarkRecord sgbm_record(const std::string& name) {
    BenchmarkRecord record;
    record.name = name;
    record.predictor = "sgbm";
    record.predictor_id = "sgbm";
    record.predictor_version = "1";
    return record;
  }

  BenchmarkItem done_item(std::int64_t benchmark, std::int64_t sample, double abs_error_sum) {
    BenchmarkItem item;
    item.benchmark_id = benchmark;
    item.sample_id = sample;
    item.split_label = "clear";
    item.status = ItemStatus::kDone;
    item.latency_ms = 12.5;
    ErrorCounts counts;
    counts.valid = 100;
    counts.abs_error_sum = abs_error_sum;
    counts.over = {50, 40, 30, 20, 10, 5};
    counts.d1 = 18;
    item.score.at(Scope::kFilled, Region::kAll) = counts;
    item.score.at(Scope::kEst, Region::kAll) = counts;
    item.score.ground_truth_pixels = 100;
    item.score.predicted_pixels = 90;
    return item;
  }

  TemporaryFolder folder_;
  std::unique_ptr<catalog::Catalog> catalog_;
  std::vector<std::int64_t> samples_;
};

TEST_F(BenchmarkStoreTest, ScoringOptionsAreTypedColumns) {
  BenchmarkStore store(*catalog_);
  BenchmarkRecord record = sgbm_record("sgbm");
  record.scoring.max_disparity = 192.0;
  record.scoring.interpolate = false;
  const std::int64_t id = store.save(record);
  const BenchmarkRecord read = *store.find("sgbm");
  EXPECT_EQ(read.id, id);
  EXPECT_EQ(read.scoring.max_disparity, 192.0);
  EXPECT_FALSE(read.scoring.interpolate);

  record.scoring = ScoringOptions{};  // no limit, holes filled
  EXPECT_EQ(store.save(record), id);  // the same name updates the same row
  const BenchmarkRecord updated = *store.find("sgbm");
  EXPECT_FALSE(updated.scoring.max_disparity);
  EXPECT_TRUE(updated.scoring.interpolate);
  EXPECT_FALSE(store.find("other"));
}

TEST_F(BenchmarkStoreTest, ItemsKeepTheirIdsAndCounts) {
  BenchmarkStore store(*catalog_);
  const std::int64_t benchmark = store.save(sgbm_record("b"));
  const std::int64_t first = store.record(done_item(benchmark, samples_[0], 150.0));
  EXPECT_EQ(store.record(done_item(benchmark, samples_[0], 250.0)), first);
  BenchmarkItem failed = done_item(benchmark, samples_[1], 0.0);
  failed.status = ItemStatus::kFailed;
  failed.problem = "prediction missing";
  const std::int64_t second = store.record(failed);
  EXPECT_NE(second, first);

  const auto items = store.items(benchmark, /*with_counts=*/true);
  ASSERT_EQ(items.size(), 2u);
  const BenchmarkItem& done = items.at({samples_[0], 0});
  EXPECT_EQ(done.status, ItemStatus::kDone);
  EXPECT_EQ(done.latency_ms, 12.5);
  ASSERT_TRUE(done.score.at(Scope::kFilled, Region::kAll));
  EXPECT_EQ(done.score.at(Scope::kFilled, Region::kAll)->abs_error_sum, 250.0);
  EXPECT_EQ(done.score.at(Scope::kFilled, Region::kAll)->over[3], 20);
  EXPECT_FALSE(done.score.at(Scope::kFilled, Region::kNoc));
  const BenchmarkItem& bad = items.at({samples_[1], 0});
  EXPECT_EQ(bad.status, ItemStatus::kFailed);
  EXPECT_EQ(bad.problem, "prediction missing");
  EXPECT_STREQ(item_status_name(ItemStatus::kFailed), "failed");
}

TEST_F(BenchmarkStoreTest, KeptPredictionsReadBackAtAnyDisparityRange) {
  BenchmarkStore store(*catalog_);
  const std::int64_t benchmark = store.save(sgbm_record("b"));
  const std::int64_t item = store.record(done_item(benchmark, samples_[0], 150.0));
  // Middlebury at full size reaches beyond KITTI's 256 px: the kept map keeps its precision.
  cv::Mat1f disparity(4, 5);
  for (int i = 0; i < disparity.rows * disparity.cols; ++i)
    disparity(i) = 0.37f + 37.0f * static_cast<float>(i);     // up to 703.37 px
  disparity(1, 1) = std::numeric_limits<float>::quiet_NaN();  // no prediction there
  store.keep_prediction(benchmark, {"clear", PanelRank::kWorst, item, 0, 0, 1.5, disparity});

  const std::vector<KeptPrediction> kept = store.kept_predictions(benchmark);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].split_label, "clear");
  EXPECT_EQ(kept[0].rank, PanelRank::kWorst);
  EXPECT_EQ(kept[0].item_id, item);
  EXPECT_EQ(kept[0].sample_id, samples_[0]);  // from the item, not from what was passed
  EXPECT_EQ(kept[0].epe, 1.5);
  ASSERT_EQ(kept[0].disparity.size(), disparity.size());
  for (int i = 0; i < disparity.rows * disparity.cols; ++i) {
    if (std::isnan(disparity(i))) {
      EXPECT_TRUE(std::isnan(kept[0].disparity(i)));
      continue;
    }
    EXPECT_NEAR(kept[0].disparity(i), disparity(i), 0.5 * 703.37 / 65535.0 + 1e-5) << i;
  }
  EXPECT_TRUE(store.kept_predictions(benchmark, false).at(0).disparity.empty());

  // Keeping another item in the same place replaces it; forgetting an item drops it.
  const std::int64_t other = store.record(done_item(benchmark, samples_[1], 500.0));
  store.keep_prediction(benchmark, {"clear", PanelRank::kWorst, other, 0, 0, 5.0, disparity});
  ASSERT_EQ(store.kept_predictions(benchmark, false).size(), 1u);
  EXPECT_EQ(store.kept_predictions(benchmark, false)[0].item_id, other);
  store.forget_prediction(other);
  EXPECT_TRUE(store.kept_predictions(benchmark, false).empty());

  // A forced rerun clears the items, and what was kept for them goes too.
  store.keep_prediction(benchmark, {"clear", PanelRank::kBest, item, 0, 0, 1.5, disparity});
  store.clear_items(benchmark);
  EXPECT_TRUE(store.kept_predictions(benchmark, false).empty());
}

}  // namespace
}  // namespace rose::catalog
