// The benchmark tables: runs with typed scoring options, items with their counts, and the
// panels kept for a report's pictures, as rows.

#include "rose/catalog/benchmark_store.h"

#include <gtest/gtest.h>

#include "benchmark_rows_fixture.h"

namespace rose::catalog {
namespace {

using BenchmarkStoreTest = testing::BenchmarkRowsTest;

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

TEST_F(BenchmarkStoreTest, PanelsAreRowsByBenchmarkSplitAndRank) {
  BenchmarkStore store(*catalog_);
  const std::int64_t benchmark = store.save(sgbm_record("b"));
  const std::int64_t item = store.record(done_item(benchmark, samples_[0], 150.0));
  StoredPanel panel;
  panel.split_label = "clear";
  panel.rank = PanelRank::kWorst;
  panel.item_id = item;
  panel.sample_id = 12345;  // not stored: the item says
  panel.epe = 1.5;
  panel.disparity_scale = 93.0;
  panel.png = std::string("\x89PNG\0bytes", 10);
  store.keep_panel(benchmark, panel);

  const std::vector<StoredPanel> panels = store.panels(benchmark);
  ASSERT_EQ(panels.size(), 1u);
  EXPECT_EQ(panels[0].split_label, "clear");
  EXPECT_EQ(panels[0].rank, PanelRank::kWorst);
  EXPECT_EQ(panels[0].item_id, item);
  EXPECT_EQ(panels[0].sample_id, samples_[0]);
  EXPECT_EQ(panels[0].epe, 1.5);
  EXPECT_EQ(panels[0].disparity_scale, 93.0);
  EXPECT_EQ(panels[0].png, panel.png);  // bytes as given, a zero byte included
  EXPECT_TRUE(store.panels(benchmark, false).at(0).png.empty());

  // Keeping another item in the same place replaces it; removing an item's drops it.
  const std::int64_t other = store.record(done_item(benchmark, samples_[1], 500.0));
  panel.item_id = other;
  store.keep_panel(benchmark, panel);
  ASSERT_EQ(store.panels(benchmark, false).size(), 1u);
  EXPECT_EQ(store.panels(benchmark, false)[0].item_id, other);
  store.remove_panels_of_item(other);
  EXPECT_TRUE(store.panels(benchmark, false).empty());

  // By place, and with the items: a forced rerun clears the items and what was kept for them.
  panel.item_id = item;
  store.keep_panel(benchmark, panel);
  store.remove_panel(benchmark, "clear", PanelRank::kBest);  // another place: nothing removed
  EXPECT_EQ(store.panels(benchmark, false).size(), 1u);
  store.remove_panel(benchmark, "clear", PanelRank::kWorst);
  EXPECT_TRUE(store.panels(benchmark, false).empty());
  store.keep_panel(benchmark, panel);
  store.clear_items(benchmark);
  EXPECT_TRUE(store.panels(benchmark, false).empty());
}

}  // namespace
}  // namespace rose::catalog
