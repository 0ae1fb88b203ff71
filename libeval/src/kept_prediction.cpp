#include "rose/eval/kept_prediction.h"

#include <algorithm>
#include <cmath>

#include "rose/core/error.h"
#include "rose/data/disparity_png.h"
#include "rose/data/image_io.h"

namespace rose::eval {

namespace {

// Disparities beyond 255 px (Middlebury at full size) would clip at KITTI's fixed 1/256 px, so the
// 16-bit scale is the finest that holds the map's largest value.
double png_scale_for(const cv::Mat1f& disparity) {
  double largest = 0.0;
  for (const float value : disparity)
    if (std::isfinite(value) && value > largest) largest = value;
  return std::min(256.0, 65535.0 / std::max(largest, 1.0));
}

}  // namespace

catalog::StoredPanel stored_panel_of(const KeptPrediction& kept) {
  catalog::StoredPanel panel;
  panel.split_label = kept.split_label;
  panel.rank = kept.rank;
  panel.item_id = kept.item_id;
  panel.epe = kept.epe;
  panel.disparity_scale = png_scale_for(kept.disparity);
  panel.png =
      data::encode_png(data::encode_disparity_png_values(kept.disparity, panel.disparity_scale));
  return panel;
}

void keep_prediction(catalog::BenchmarkStore& store, std::int64_t benchmark_id,
                     const KeptPrediction& kept) {
  store.keep_panel(benchmark_id, stored_panel_of(kept));
}

std::vector<KeptPrediction> kept_predictions(const catalog::BenchmarkStore& store,
                                             std::int64_t benchmark_id, bool with_disparity) {
  std::vector<KeptPrediction> kept;
  for (const catalog::StoredPanel& panel : store.panels(benchmark_id, with_disparity)) {
    KeptPrediction prediction;
    prediction.split_label = panel.split_label;
    prediction.rank = panel.rank;
    prediction.item_id = panel.item_id;
    prediction.sample_id = panel.sample_id;
    prediction.rendition_id = panel.rendition_id;
    prediction.epe = panel.epe;
    if (with_disparity) {
      const std::string what = store.catalog().path().string() + " (kept prediction of item " +
                               std::to_string(prediction.item_id) + ")";
      const cv::Mat values = data::decode_png(panel.png, what);
      if (values.type() != CV_16UC1)
        throw core::FileError(what, "is not a 16-bit single-channel disparity PNG");
      prediction.disparity = data::decode_disparity_png_values(values, panel.disparity_scale);
    }
    kept.push_back(std::move(prediction));
  }
  return kept;
}

}  // namespace rose::eval
