// How much each physics weather hurts a stereo matcher, against what real weather does: OpenCV's
// SGBM (the paper's SGM baseline) on the clear pairs and on every weather at severities 1-5, with
// the ratio of each Bad 3.0 to the clear one, in the filled and the est scopes (pixel-weighted,
// all GT pixels), beside the ratio that real weather causes in the RoSe paper's DrivingStereo table
// (SGM Bad 3.0: clear 7.75, foggy 12.7, rainy 21.8, night 11.0 %).
//
//   weather_calibration [--scene sample|second] [--frames 4] [--width W] [--height H]
//
// `sample` is the built-in street scene on KITTI's rig at 1242x375; `second` differs from it in
// layout (seed 7), rig (881x400, fx 1000 px, baseline 0.545 m, DrivingStereo's size) and texture
// (grain half the size). The median stereo-consistency scores are printed with each row: of the
// scene-attached part (`consist`, what --max-inconsistency filters on) and of the pair as written
// (`pair`, lens drops and each camera's noise included). Every severity of a frame uses the same
// seed (the same lamps, the first drops again), so that rows differ by the severity alone. The last
// line says whether every default severity reaches the paper's ratio in both scopes and every
// weather is monotone in severity.

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "bench_support.h"
#include "rose/core/median.h"
#include "rose/core/procedural_noise.h"
#include "rose/data/dataset_manifest.h"
#include "rose/data/street_scene.h"
#include "rose/eval/disparity_scoring.h"
#include "rose/eval/metrics.h"
#include "rose/eval/predictor_registry.h"
#include "rose/translate/scene_geometry.h"
#include "rose/translate/stereo_consistency.h"
#include "rose/translate/translator.h"
#include "rose/translate/weather_spec.h"

namespace {

using rose::eval::ErrorCounts;
using rose::eval::Region;
using rose::eval::Scope;

struct Frame {
  rose::translate::StereoScene scene;
  rose::eval::GroundTruth truth;
  rose::translate::ConsistencyReference reference;
};

struct Scores {
  std::vector<ErrorCounts> filled, est;
  std::vector<double> consistency, pair_consistency;

  double bad3(const std::vector<ErrorCounts>& images) const {
    return rose::eval::aggregate(images, rose::eval::Aggregation::kPixelWeighted).bad[3];
  }
  static double median(std::vector<double> values) {
    return rose::core::median(std::move(values)).value_or(0.0);
  }
};

void add_score(Scores& scores, rose::eval::Predictor& sgbm, const Frame& frame, const cv::Mat& left,
               const cv::Mat& right) {
  rose::eval::PredictionInput input;
  input.left = left;
  input.right = right;
  input.size = left.size();
  input.image_path = "calibration.png";
  input.calibration = frame.scene.calibration;
  const cv::Mat1f prediction = sgbm.predict(input).disparity;
  const rose::eval::SampleScore score = rose::eval::score_disparity(frame.truth, prediction);
  scores.filled.push_back(*score.at(Scope::kFilled, Region::kAll));
  scores.est.push_back(*score.at(Scope::kEst, Region::kAll));
}

}  // namespace

int main(int argc, char** argv) {
  const rose::bench::Flags flags(argc, argv);
  const std::string scene_name = flags.path("--scene", "sample").string();
  rose::data::StreetSceneOptions options;
  if (scene_name == "second") {
    options.seed = 7;
    options.width = 881;
    options.height = 400;
    options.focal_px = 1000.0;
    options.baseline_m = 0.545;
    options.texture_scale = 0.5;
  } else if (scene_name != "sample") {
    std::fprintf(stderr, "--scene must be sample or second, not %s\n", scene_name.c_str());
    return 2;
  }
  options.width = flags.integer("--width", options.width);
  options.height = flags.integer("--height", options.height);
  const int frames = flags.integer("--frames", 4);

  std::printf("scene %s: %d frames at %dx%d, fx %.1f px, baseline %.3f m\n", scene_name.c_str(),
              frames, options.width, options.height, rose::data::street_scene_rig(options).fx,
              options.baseline_m);
  std::vector<Frame> scenes;
  for (int index = 0; index < frames; ++index) {
    const rose::data::StreetSceneFrame rendered = rose::data::render_street_scene(options, index);
    Frame frame;
    frame.scene = rose::translate::make_stereo_scene(rose::data::to_stereo_frame(rendered));
    frame.truth.disparity = rendered.disparity;
    frame.truth.disparity_noc = rendered.disparity_noc;
    frame.reference = rose::translate::make_consistency_reference(frame.scene, rendered.disparity);
    scenes.push_back(std::move(frame));
  }

  const auto sgbm = rose::eval::make_predictor("sgbm");
  Scores clear;
  for (const Frame& frame : scenes)
    add_score(clear, *sgbm, frame, frame.scene.left, frame.scene.right);
  const double clear_filled = clear.bad3(clear.filled), clear_est = clear.bad3(clear.est);
  std::printf("clear: Bad 3.0 filled %.2f %%, est %.2f %%\n\n", clear_filled, clear_est);

  // Real weather's ratio to clear in the paper's table (SGM, DrivingStereo).
  const std::map<std::string, double> paper = {
      {"fog", 12.7 / 7.75}, {"rain", 21.8 / 7.75}, {"night", 11.0 / 7.75}};
  const auto preset_folder = rose::data::default_manifest_folder() / "weather";
  bool all_reach = true, all_monotone = true;
  std::printf("%-6s %3s %10s %7s %10s %7s %8s %7s %7s\n", "weather", "sev", "filled %", "ratio",
              "est %", "ratio", "paper", "consist", "pair");
  for (const auto& [weather, paper_ratio] : paper) {
    const auto preset = rose::translate::load_weather_preset(preset_folder / (weather + ".yaml"));
    const auto translator = rose::translate::make_physics_translator(weather);
    double previous_filled = 0.0, previous_est = 0.0;
    for (int severity = 1; severity <= 5; ++severity) {
      const auto spec = rose::translate::resolve_weather(preset, severity, {});
      Scores scores;
      for (std::size_t index = 0; index < scenes.size(); ++index) {
        const Frame& frame = scenes[index];
        const auto pair = translator->translate(frame.scene, spec, index);
        add_score(scores, *sgbm, frame, pair.left, pair.right);
        const auto consistency =
            rose::translate::score_consistency(frame.reference, frame.scene, pair);
        scores.consistency.push_back(consistency.score);
        scores.pair_consistency.push_back(consistency.pair_score);
      }
      const double filled = scores.bad3(scores.filled) / clear_filled;
      const double est = scores.bad3(scores.est) / clear_est;
      const bool is_default = severity == preset.default_severity;
      if (is_default && (filled < paper_ratio || est < paper_ratio)) all_reach = false;
      if (filled < previous_filled || est < previous_est) all_monotone = false;
      previous_filled = filled;
      previous_est = est;
      std::printf("%-6s %2d%s %10.2f %7.2f %10.2f %7.2f %8.2f %7.2f %7.2f\n", weather.c_str(),
                  severity, is_default ? "*" : " ", scores.bad3(scores.filled), filled,
                  scores.bad3(scores.est), est, paper_ratio, Scores::median(scores.consistency),
                  Scores::median(scores.pair_consistency));
    }
  }
  std::printf(
      "\n* default severity. Every default reaches the paper's ratio in both scopes: %s; "
      "monotone in severity: %s\n",
      all_reach ? "yes" : "NO", all_monotone ? "yes" : "NO");
  return 0;
}
