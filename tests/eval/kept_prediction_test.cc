// The predictions a report shows, kept in the catalog as 16-bit PNGs at the scale that holds them.

#include "rose/eval/kept_prediction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "benchmark_rows_fixture.h"
#include "rose/core/error.h"

namespace rose::eval {
namespace {

using KeptPredictionTest = testing::BenchmarkRowsTest;
using catalog::BenchmarkStore;

TEST_F(KeptPredictionTest, ReadsBackAtAnyDisparityRange) {
  BenchmarkStore store(*catalog_);
  const std::int64_t benchmark = store.save(sgbm_record("b"));
  const std::int64_t item = store.record(done_item(benchmark, samples_[0], 150.0));
  // Middlebury at full size reaches beyond KITTI's 256 px: the kept map keeps its precision.
  cv::Mat1f disparity(4, 5);
  for (int i = 0; i < disparity.rows * disparity.cols; ++i)
    disparity(i) = 0.37f + 37.0f * static_cast<float>(i);     // up to 703.37 px
  disparity(1, 1) = std::numeric_limits<float>::quiet_NaN();  // no prediction there
  keep_prediction(store, benchmark,
                  {"clear", catalog::PanelRank::kWorst, item, 0, 0, 1.5, disparity});

  const std::vector<KeptPrediction> kept = kept_predictions(store, benchmark);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].split_label, "clear");
  EXPECT_EQ(kept[0].rank, catalog::PanelRank::kWorst);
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
  EXPECT_TRUE(kept_predictions(store, benchmark, false).at(0).disparity.empty());

  // Keeping another item in the same place replaces it; forgetting an item drops it.
  const std::int64_t other = store.record(done_item(benchmark, samples_[1], 500.0));
  keep_prediction(store, benchmark,
                  {"clear", catalog::PanelRank::kWorst, other, 0, 0, 5.0, disparity});
  ASSERT_EQ(kept_predictions(store, benchmark, false).size(), 1u);
  EXPECT_EQ(kept_predictions(store, benchmark, false)[0].item_id, other);
  store.remove_panels_of_item(other);
  EXPECT_TRUE(kept_predictions(store, benchmark, false).empty());

  // A forced rerun clears the items, and what was kept for them goes too.
  keep_prediction(store, benchmark,
                  {"clear", catalog::PanelRank::kBest, item, 0, 0, 1.5, disparity});
  store.clear_items(benchmark);
  EXPECT_TRUE(kept_predictions(store, benchmark, false).empty());
}

TEST_F(KeptPredictionTest, AStoredMapThatIsNoDisparityPngIsRefusedNamingTheCatalog) {
  BenchmarkStore store(*catalog_);
  const std::int64_t benchmark = store.save(sgbm_record("b"));
  catalog::StoredPanel panel;
  panel.split_label = "clear";
  panel.item_id = store.record(done_item(benchmark, samples_[0], 150.0));
  panel.png = "not a PNG";
  store.keep_panel(benchmark, panel);
  EXPECT_EQ(kept_predictions(store, benchmark, false).size(), 1u);  // its bytes are not read
  try {
    kept_predictions(store, benchmark);
    FAIL() << "a map that is no PNG was decoded";
  } catch (const core::FileError& error) {
    EXPECT_NE(std::string(error.what()).find(catalog_->path().string()), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace rose::eval
