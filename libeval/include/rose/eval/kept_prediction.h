#pragma once

// The predictions a report shows: per split, the best and the worst item by EPE (all pixels, the
// benchmark's primary scope), kept as they are scored (benchmark_run.h) and stored in the catalog
// as 16-bit PNGs (catalog::StoredPanel).

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "rose/catalog/benchmark_store.h"

namespace rose::eval {

struct KeptPrediction {
  std::string split_label;
  catalog::PanelRank rank = catalog::PanelRank::kBest;
  std::int64_t item_id = 0;
  std::int64_t sample_id = 0;
  std::int64_t rendition_id = 0;
  double epe = 0.0;
  cv::Mat1f disparity;  // NaN where the predictor gave none
};

// What the catalog stores of `kept`: its map at the finest 16-bit scale that holds its largest
// value (KITTI's 1/256 px up to 255 px), as a PNG.
catalog::StoredPanel stored_panel_of(const KeptPrediction& kept);

// Keeps `kept` as the best or worst of its split, replacing the one kept before.
void keep_prediction(catalog::BenchmarkStore& store, std::int64_t benchmark_id,
                     const KeptPrediction& kept);

// What is kept for a benchmark; `with_disparity` false leaves the maps empty. Throws
// core::FileError naming the catalog for a stored map that is no 16-bit disparity PNG.
std::vector<KeptPrediction> kept_predictions(const catalog::BenchmarkStore& store,
                                             std::int64_t benchmark_id, bool with_disparity = true);

}  // namespace rose::eval
