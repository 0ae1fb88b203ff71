#include "rose/eval/report_panels.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "rose/data/dataset_manifest.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/disparity_interpolation.h"
#include "rose/eval/benchmark_inputs.h"
#include "rose/eval/disparity_colors.h"
#include "rose/eval/predictor.h"

namespace rose::eval {

namespace {

std::string encode_png(const cv::Mat& rgb, int max_width, int interpolation) {
  cv::Mat picture = rgb;
  if (picture.cols > max_width) {
    const double scale = static_cast<double>(max_width) / picture.cols;
    cv::resize(picture, picture, cv::Size(), scale, scale, interpolation);
  }
  cv::Mat bgr;
  cv::cvtColor(picture, bgr, picture.channels() == 1 ? cv::COLOR_GRAY2BGR : cv::COLOR_RGB2BGR);
  std::vector<std::uint8_t> bytes;
  cv::imencode(".png", bgr, bytes);
  return std::string(bytes.begin(), bytes.end());
}

cv::Mat eight_bit(const cv::Mat& image) {
  if (image.depth() == CV_8U) return image;
  cv::Mat converted;
  image.convertTo(converted, CV_8U, 1.0 / 257.0);
  return converted;
}

PredictorOptions recorded_predictor_options(const RunResults& run) {
  PredictorOptions options;
  const nlohmann::json recorded = nlohmann::json::parse(run.benchmark.options_json);
  if (recorded.contains("predictor_parameters"))
    for (const auto& [key, value] : recorded["predictor_parameters"].items())
      options.parameters[key] = value.get<std::string>();
  options.max_disparity = run.max_disparity;
  return options;
}

// The best and worst scored images of a split by EPE.
std::vector<std::pair<std::string, const ScoredImage*>> extremes(const SplitResults& split) {
  std::vector<const ScoredImage*> scored;
  for (const ScoredImage& image : split.images)
    if (image.counts.valid > 0) scored.push_back(&image);
  if (scored.empty()) return {};
  const auto by_epe = [](const ScoredImage* a, const ScoredImage* b) {
    return metrics_of(a->counts).epe < metrics_of(b->counts).epe;
  };
  const auto [best, worst] = std::minmax_element(scored.begin(), scored.end(), by_epe);
  if (best == worst) return {{"best", *best}};
  return {{"best", *best}, {"worst", *worst}};
}

}  // namespace

PanelSet make_qualitative_panels(data::Catalog& catalog, const std::vector<RunResults>& runs,
                                 int max_width) {
  PanelSet set;
  const BenchmarkInputs everything = collect_benchmark_inputs(
      catalog, BenchmarkSelection{}, data::default_manifest_folder() / "weather");
  std::map<std::pair<std::int64_t, std::int64_t>, const BenchmarkInput*> inputs;
  for (const BenchmarkInput& input : everything.inputs)
    inputs[{input.sample->sample.id, input.rendition_id()}] = &input;
  std::map<std::string, std::unique_ptr<data::DatasetAdapter>> adapters;

  for (const RunResults& run : runs) {
    std::unique_ptr<Predictor> predictor;
    try {
      predictor = make_predictor(run.benchmark.predictor, recorded_predictor_options(run));
    } catch (const std::exception& error) {
      set.notes.push_back(run.benchmark.name + ": no pictures, its predictor cannot be made again (" +
                          error.what() + ")");
      continue;
    }
    if (predictor->version() != run.benchmark.predictor_version)
      set.notes.push_back(run.benchmark.name + ": the predictor changed since the run; pictures "
                                               "show its current output");
    for (const auto& [label, split] : run.splits) {
      for (const auto& [rank, image] : extremes(split)) {
        const auto found = inputs.find({image->sample_id, image->rendition_id});
        if (found == inputs.end()) continue;  // the sample or rendition is gone
        const BenchmarkInput& input = *found->second;
        const std::string& dataset = input.sample->sample.dataset;
        if (!adapters.count(dataset)) adapters[dataset] = data::make_dataset_adapter(dataset);
        try {
          const LoadedPair pair = load_benchmark_pair(input, *adapters[dataset], true);
          cv::Mat1f prediction = predictor->predict(pair.prediction_input).disparity;
          cv::Mat1f scored = prediction.clone();
          if (run.interpolated) data::interpolate_background(scored);
          double max_disparity = 1.0;
          cv::minMaxLoc(pair.truth.disparity, nullptr, &max_disparity,
                        nullptr, nullptr, pair.truth.disparity == pair.truth.disparity);
          const float scale = static_cast<float>(std::max(1.0, max_disparity));
          const Metrics metrics = metrics_of(image->counts);
          QualitativePanel panel;
          panel.run = run.benchmark.name;
          panel.label = label;
          panel.rank = rank;
          char figures[96];
          std::snprintf(figures, sizeof figures, "EPE %.2f px, bad3 %.1f%%", metrics.epe,
                        metrics.bad[3]);
          panel.caption = input.left_image().filename().string() + " (" +
                          input.sample->sample.dataset + " " + input.sample->sample.frame + "): " +
                          figures;
          panel.pngs = {
              encode_png(eight_bit(pair.prediction_input.left), max_width, cv::INTER_AREA),
              encode_png(colorize_disparity(pair.truth.disparity, scale), max_width, cv::INTER_NEAREST),
              encode_png(colorize_disparity(prediction, scale), max_width, cv::INTER_NEAREST),
              encode_png(colorize_error(pair.truth.disparity, scored), max_width, cv::INTER_NEAREST)};
          set.panels.push_back(std::move(panel));
        } catch (const std::exception& error) {
          set.notes.push_back(run.benchmark.name + " " + label + " " + rank + ": " + error.what());
        }
      }
    }
  }
  return set;
}

}  // namespace rose::eval
