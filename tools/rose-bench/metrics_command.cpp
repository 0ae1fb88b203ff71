#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "rose/core/error.h"
#include "rose/data/disparity_io.h"
#include "rose/eval/disparity_scoring.h"
#include "rose/eval/metrics.h"

namespace rose::tools::bench {

namespace {

nlohmann::json metrics_json(const eval::ErrorCounts& counts, std::int64_t ground_truth_pixels,
                            std::int64_t predicted_pixels) {
  const eval::Metrics metrics = eval::metrics_of(counts);
  nlohmann::json json;
  const auto number = [](double value) {
    return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json();
  };
  for (const std::string& name : eval::error_metric_names())
    json[name] = number(metrics.value(name));
  json["valid"] = counts.valid;
  json["density"] = number(eval::aggregate_density({{ground_truth_pixels, predicted_pixels}},
                                                   eval::Aggregation::kPixelWeighted));
  return json;
}

}  // namespace

void add_metrics_command(CLI::App& app, ToolContext&) {
  struct Options {
    std::string gt, pred;
    double max_disp = 0.0, gt_scale = 256.0, pred_scale = 256.0;
    bool no_interpolate = false, json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "metrics",
      "Score one predicted disparity map against its ground truth (PNG x scale, PFM or NPY): EPE, "
      "Bad 0.5-5, D1 and density as the KITTI devkit defines them. Holes in the prediction are "
      "filled by the devkit's background interpolation unless --no-interpolate; 'est' repeats the "
      "metrics over the predicted pixels only.");
  command->add_option("--gt", options->gt, "Ground-truth disparity file")->required();
  command->add_option("--pred", options->pred, "Predicted disparity file")->required();
  command->add_option("--max-disp", options->max_disp, "Do not score GT disparities >= this")
      ->check(positive_number());
  command->add_option("--gt-scale", options->gt_scale, "Value of 1 px in a GT PNG")
      ->check(positive_number())
      ->capture_default_str();
  command->add_option("--pred-scale", options->pred_scale, "Value of 1 px in a predicted PNG")
      ->check(positive_number())
      ->capture_default_str();
  command->add_flag("--no-interpolate", options->no_interpolate, "Score only the predicted pixels");
  command->add_flag("--json", options->json, "One JSON object on stdout");
  command->callback([options] {
    eval::GroundTruth truth;
    truth.disparity = data::read_disparity(options->gt, data::DisparityOptions{options->gt_scale});
    const cv::Mat1f prediction =
        data::read_disparity(options->pred, data::DisparityOptions{options->pred_scale});
    eval::ScoringOptions scoring;
    if (options->max_disp > 0) scoring.max_disparity = options->max_disp;
    scoring.interpolate = !options->no_interpolate;
    eval::SampleScore score;
    try {
      score = eval::score_disparity(truth, prediction, scoring);
    } catch (const std::invalid_argument& error) {
      throw core::FileError(options->pred, error.what());
    }
    const eval::Scope primary = scoring.interpolate ? eval::Scope::kFilled : eval::Scope::kEst;
    nlohmann::json json = metrics_json(*score.at(primary, eval::Region::kAll),
                                       score.ground_truth_pixels, score.predicted_pixels);
    json["est"] = metrics_json(*score.at(eval::Scope::kEst, eval::Region::kAll),
                               score.ground_truth_pixels, score.predicted_pixels);
    if (options->json) {
      std::cout << json.dump() << '\n';
      return;
    }
    std::cout << "scored " << json["valid"] << " pixels"
              << (scoring.interpolate ? " (holes filled by background interpolation)" : "") << "\n";
    std::printf("%-8s %10s %10s\n", "metric", "all", "est");
    for (const std::string& name : eval::error_metric_names())
      std::printf("%-8s %10s %10s\n", name.c_str(), json[name].dump().c_str(),
                  json["est"][name].dump().c_str());
    std::printf("%-8s %10s\n", "density", json["density"].dump().c_str());
  });
}

}  // namespace rose::tools::bench
