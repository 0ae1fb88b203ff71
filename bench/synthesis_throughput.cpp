// Seconds per KITTI-size stereo pair for each physics weather, side by side with the identity
// translator, which measures the pipeline's floor (load, decode, encode, hash, record).
//
//   synthesis_throughput [--pairs 20] [--jobs 1] [--rounds 2] [--work DIR]
//
// Renders the built-in street scene at 1242x375 with dense GT (once; reused on later runs),
// indexes it, then synthesises every weather over all pairs, `rounds` times in interleaved order,
// and prints the best time of each and its ratio to identity. Then the camera model alone (both
// views of a pair through camera_model.h, as every physics weather ends; without and with the
// night preset's motion blur), in the same rounds, as a ratio to the identity floor.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "bench_support.h"
#include "rose/catalog/catalog.h"
#include "rose/catalog/dataset_indexer.h"
#include "rose/core/freed_memory.h"
#include "rose/data/dataset_manifest.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/street_scene.h"
#include "rose/translate/camera_model.h"
#include "rose/translate/photometry.h"
#include "rose/translate/scene_geometry.h"
#include "rose/translate/synthesis_pipeline.h"
#include "rose/translate/weather_spec.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  // The allocator as rose-bench and rose-synth set it (tool_support.h): both sides of the ratio
  // run under it, in this one process.
  rose::core::retain_freed_memory();
  const rose::bench::Flags flags(argc, argv);
  const int pairs = flags.integer("--pairs", 20), jobs = flags.integer("--jobs", 1);
  const int rounds = flags.integer("--rounds", 2);
  const fs::path work = flags.path("--work", fs::temp_directory_path() / "rose-bench-synthesis");
  const fs::path sample = work / ("sample-" + std::to_string(pairs));
  rose::bench::prepare_once(sample / "complete", [&] {
    std::printf("rendering %d street-scene pairs at 1242x375 ...\n", pairs);
    rose::data::StreetSceneOptions options;
    options.frames = pairs;
    rose::data::write_street_scene_dataset(sample, options);
  });

  const std::vector<std::string> weathers = {"identity", "fog", "rain", "night"};
  std::map<std::string, double> best;
  for (int round = 0; round < rounds; ++round) {
    for (const std::string& weather : weathers) {
      const fs::path db = work / "bench.db";
      for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db.string() + suffix);
      fs::remove_all(work / "out");
      rose::catalog::Catalog catalog(db);
      rose::catalog::index_dataset(catalog, *rose::data::make_dataset_adapter("kitti2015"), sample);
      rose::translate::SynthesisOptions options;
      options.output_root = work / "out";
      options.weathers = {weather};
      options.preset_folders =
          rose::translate::preset_folders(rose::data::default_manifest_folder());
      options.jobs = jobs;
      const auto start = std::chrono::steady_clock::now();
      const auto report = rose::translate::run_synthesis(catalog, options);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (report.done + report.rejected != static_cast<std::size_t>(pairs)) {
        std::fprintf(stderr, "%s: %zu of %d pairs done\n", weather.c_str(), report.done, pairs);
        return 1;
      }
      const double per_pair = seconds / pairs;
      best[weather] = best.count(weather) ? std::min(best[weather], per_pair) : per_pair;
    }
  }
  // The camera model on its own, per pair, on the first frame's clear light.
  const rose::translate::StereoScene scene = rose::translate::make_stereo_scene(
      rose::data::to_stereo_frame(rose::data::render_street_scene({}, 0)));
  rose::translate::StereoLight light;
  light.left = rose::translate::srgb_to_linear(scene.left);
  light.right = rose::translate::srgb_to_linear(scene.right);
  const auto presets = rose::data::default_manifest_folder() / "weather";
  const auto fog = rose::translate::resolve_weather(
      rose::translate::load_weather_preset(presets / "fog.yaml"), 0);
  const auto night = rose::translate::resolve_weather(
      rose::translate::load_weather_preset(presets / "night.yaml"), 0);
  const std::vector<std::pair<std::string, rose::translate::WeatherSpec>> cameras = {
      {"camera", fog}, {"camera+blur", night}};
  for (int round = 0; round < rounds; ++round)
    for (const auto& [name, spec] : cameras) {
      const int repeats = 5;
      const auto start = std::chrono::steady_clock::now();
      for (int i = 0; i < repeats; ++i) rose::translate::photograph_pair(scene, light, spec, i);
      const double per_pair = rose::bench::seconds_since(start) / repeats;
      best[name] = best.count(name) ? std::min(best[name], per_pair) : per_pair;
    }

  std::printf("pairs: %d at 1242x375, jobs: %d, best of %d rounds\n", pairs, jobs, rounds);
  std::printf("%-10s %12s %12s\n", "weather", "s/pair", "x identity");
  for (const std::string& weather : weathers)
    std::printf("%-10s %12.4f %12.2f\n", weather.c_str(), best[weather],
                best[weather] / best["identity"]);
  std::printf("the camera model alone, both views of one pair (one thread):\n");
  for (const auto& [name, spec] : cameras)
    std::printf("%-12s %10.4f %12.2f\n", name.c_str(), best[name], best[name] / best["identity"]);
  return 0;
}
