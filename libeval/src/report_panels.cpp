#include "rose/eval/report_panels.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgproc.hpp>

#include "rose/catalog/benchmark_store.h"
#include "rose/core/error.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/disparity_interpolation.h"
#include "rose/data/image_io.h"
#include "rose/eval/benchmark_inputs.h"
#include "rose/eval/disparity_colors.h"
#include "rose/eval/kept_prediction.h"

namespace rose::eval {

namespace {

std::string picture_png(const cv::Mat& rgb, int max_width, int interpolation) {
  cv::Mat picture = rgb;
  if (picture.cols > max_width) {
    const double scale = static_cast<double>(max_width) / picture.cols;
    cv::resize(picture, picture, cv::Size(), scale, scale, interpolation);
  }
  return data::encode_png(picture);
}

cv::Mat eight_bit(const cv::Mat& image) {
  if (image.depth() == CV_8U) return image;
  cv::Mat converted;
  image.convertTo(converted, CV_8U, 1.0 / 257.0);
  return converted;
}

// The scored image of a run for an item, for the caption's figures in the report's region.
const ScoredImage* scored_image(const SplitResults& split, const KeptPrediction& kept) {
  for (const ScoredImage& image : split.images)
    if (image.sample_id == kept.sample_id && image.rendition_id == kept.rendition_id) return &image;
  return nullptr;
}

}  // namespace

PanelSet make_qualitative_panels(catalog::Catalog& catalog, const std::vector<RunResults>& runs,
                                 int max_width) {
  PanelSet set;
  const BenchmarkInputs everything = collect_benchmark_inputs(catalog, BenchmarkSelection{});
  std::map<std::pair<std::int64_t, std::int64_t>, const BenchmarkInput*> inputs;
  for (const BenchmarkInput& input : everything.inputs)
    inputs[{input.sample->sample.id, input.rendition_id()}] = &input;
  std::map<std::string, std::unique_ptr<data::DatasetAdapter>> adapters;
  const catalog::BenchmarkStore store(catalog);

  for (const RunResults& run : runs) {
    std::vector<KeptPrediction> kept;
    try {
      kept = kept_predictions(store, run.benchmark.id);
    } catch (const catalog::CatalogError&) {
      throw;                                  // the catalog itself failed, not a picture in it
    } catch (const core::FileError& error) {  // a damaged picture: the report goes on without
      set.notes.push_back(run.benchmark.name + ": no pictures, " + error.what());
      continue;
    }
    if (kept.empty() && !run.splits.empty())
      set.notes.push_back(run.benchmark.name +
                          ": no pictures, the run kept no predictions (it "
                          "was scored by an older toolkit; rerun it with --force)");
    for (const KeptPrediction& prediction : kept) {
      const auto split = run.splits.find(prediction.split_label);
      if (split == run.splits.end()) continue;
      // One pair only: its best is also its worst.
      if (prediction.rank == catalog::PanelRank::kWorst &&
          std::any_of(kept.begin(), kept.end(), [&](const KeptPrediction& other) {
            return other.rank == catalog::PanelRank::kBest &&
                   other.split_label == prediction.split_label &&
                   other.item_id == prediction.item_id;
          }))
        continue;
      const char* rank = catalog::panel_rank_name(prediction.rank);
      const auto found = inputs.find({prediction.sample_id, prediction.rendition_id});
      if (found == inputs.end()) {
        set.notes.push_back(run.benchmark.name + " " + prediction.split_label + " " + rank +
                            ": its sample or rendition is no longer in the catalog");
        continue;
      }
      const BenchmarkInput& input = *found->second;
      const std::string& dataset = input.sample->sample.dataset;
      if (!adapters.count(dataset)) adapters[dataset] = data::make_dataset_adapter(dataset);
      try {
        const LoadedPair pair = load_benchmark_pair(input, *adapters[dataset], true);
        if (prediction.disparity.size() != pair.truth.disparity.size())
          throw core::FileError(catalog.path(), "kept a prediction of another size than " +
                                                    input.left_image().string());
        cv::Mat1f scored = prediction.disparity.clone();
        if (run.interpolated) data::interpolate_background(scored);
        double max_disparity = 1.0;
        cv::minMaxLoc(pair.truth.disparity, nullptr, &max_disparity, nullptr, nullptr,
                      pair.truth.disparity == pair.truth.disparity);
        const float scale = static_cast<float>(std::max(1.0, max_disparity));
        QualitativePanel panel;
        panel.run = run.benchmark.name;
        panel.label = prediction.split_label;
        panel.rank = rank;
        panel.max_disparity = scale;
        char figures[96];
        if (const ScoredImage* image = scored_image(split->second, prediction)) {
          const Metrics metrics = metrics_of(image->counts);
          std::snprintf(figures, sizeof figures, "EPE %.2f px, bad3 %.1f%%", metrics.epe,
                        metrics.bad[3]);
        } else {
          std::snprintf(figures, sizeof figures, "EPE %.2f px", prediction.epe);
        }
        panel.caption = input.left_image().filename().string() + " (" +
                        input.sample->sample.dataset + " " + input.sample->sample.frame +
                        "): " + figures;
        panel.pngs = {picture_png(eight_bit(pair.prediction_input.left), max_width, cv::INTER_AREA),
                      picture_png(colorize_disparity(pair.truth.disparity, scale), max_width,
                                  cv::INTER_NEAREST),
                      picture_png(colorize_disparity(prediction.disparity, scale), max_width,
                                  cv::INTER_NEAREST),
                      picture_png(colorize_error(pair.truth.disparity, scored), max_width,
                                  cv::INTER_NEAREST)};
        set.panels.push_back(std::move(panel));
      } catch (const std::exception& error) {
        set.notes.push_back(run.benchmark.name + " " + prediction.split_label + " " + rank + ": " +
                            error.what());
      }
    }
  }
  return set;
}

}  // namespace rose::eval
