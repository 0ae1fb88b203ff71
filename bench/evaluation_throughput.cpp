// Scoring throughput of rose-bench with precomputed predictions (the dir: predictor), side by side
// with only decoding the same PNG files (ground truth, noc ground truth, object map, prediction):
// the codec is the floor, and the goal is a ratio of at most 1.1 (issue #40). With --jobs N the
// floor decodes on N threads too, as the scoring run does.
//
//   evaluation_throughput [--pairs 200] [--jobs 1] [--rounds 3] [--work DIR]
//
// Renders 10 street-scene frames at KITTI size (1242x375) once, repeats them to `pairs` KITTI 2015
// frames, writes a dense prediction for each (the ground truth perturbed, with 5% holes), indexes
// them, then times both paths `rounds` times in alternation and prints the best of each.

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_support.h"
#include "rose/catalog/catalog.h"
#include "rose/catalog/dataset_indexer.h"
#include "rose/core/freed_memory.h"
#include "rose/core/procedural_noise.h"
#include "rose/data/dataset_manifest.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/disparity_io.h"
#include "rose/data/image_io.h"
#include "rose/data/street_scene.h"
#include "rose/eval/benchmark_run.h"
#include "rose/eval/predictor_registry.h"

namespace fs = std::filesystem;

namespace {

constexpr int kDistinctFrames = 10;

std::string frame_name(int index) {
  char name[16];
  std::snprintf(name, sizeof name, "%06d", index);
  return name;
}

void prepare(const fs::path& dataset, const fs::path& predictions, int pairs) {
  const fs::path source = dataset.parent_path() / "distinct";
  rose::data::StreetSceneOptions options;
  options.frames = kDistinctFrames;
  rose::data::write_street_scene_dataset(source, options);
  for (int i = 0; i < pairs; ++i) {
    const std::string from = frame_name(i % kDistinctFrames), to = frame_name(i);
    for (const char* folder : {"image_2", "image_3", "disp_occ_0", "disp_noc_0", "obj_map"}) {
      fs::create_directories(dataset / "training" / folder);
      fs::copy_file(source / "training" / folder / (from + "_10.png"),
                    dataset / "training" / folder / (to + "_10.png"),
                    fs::copy_options::overwrite_existing);
    }
    fs::create_directories(dataset / "training/calib_cam_to_cam");
    fs::copy_file(source / "training/calib_cam_to_cam" / (from + ".txt"),
                  dataset / "training/calib_cam_to_cam" / (to + ".txt"),
                  fs::copy_options::overwrite_existing);
    // A plausible network output: dense, off by a smooth error of up to ~2 px, with 5% holes.
    cv::Mat1f prediction =
        rose::data::read_disparity(dataset / "training/disp_occ_0" / (to + "_10.png"));
    rose::core::SplitMix64 random(static_cast<std::uint64_t>(i) + 1);
    for (int y = 0; y < prediction.rows; ++y)
      for (int x = 0; x < prediction.cols; ++x) {
        float& d = prediction(y, x);
        if (!std::isfinite(d)) d = 1.0f;  // networks predict the sky too
        d += static_cast<float>(2.0 * std::sin(0.05 * x + i) * std::cos(0.07 * y));
        d = std::max(d, 0.5f);
        if (random.uniform() < 0.05) d = NAN;
      }
    rose::data::write_disparity(predictions / "training/image_2" / (to + "_10.png"), prediction);
  }
  fs::remove_all(source);
}

}  // namespace

int main(int argc, char** argv) {
  // The allocator as rose-bench and rose-synth set it (tool_support.h): both sides of the ratio
  // run under it, in this one process.
  rose::core::retain_freed_memory();
  const rose::bench::Flags flags(argc, argv);
  const int pairs = flags.integer("--pairs", 200), jobs = flags.integer("--jobs", 1);
  const int rounds = flags.integer("--rounds", 3);
  const fs::path work = flags.path("--work", fs::temp_directory_path() / "rose-bench-evaluation");
  const fs::path base = work / ("pairs-" + std::to_string(pairs));
  const fs::path dataset = base / "kitti", predictions = base / "predictions";
  rose::bench::prepare_once(base / "complete", [&] {
    std::printf("writing %d KITTI-size pairs with predictions ...\n", pairs);
    prepare(dataset, predictions, pairs);
  });
  const fs::path db = base / "bench.db";
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db.string() + suffix);
  rose::catalog::Catalog catalog(db);
  rose::catalog::index_dataset(catalog, *rose::data::make_dataset_adapter("kitti2015"), dataset);
  const auto samples = catalog.samples();

  const std::string spec = "dir:" + predictions.string();
  auto predictor = rose::eval::make_predictor(spec);
  rose::eval::BenchmarkOptions options;
  options.name = "throughput";
  options.predictor_spec = spec;
  options.jobs = jobs;
  options.force = true;
  options.scoring.max_disparity = 192;

  double best_decode = INFINITY, best_score = INFINITY;
  for (int round = 0; round < rounds; ++round) {
    auto start = std::chrono::steady_clock::now();
    // One slot per sample, so that the threads share no counter.
    std::vector<double> checksums(samples.size());
    tbb::task_arena(jobs).execute([&] {
      tbb::parallel_for(std::size_t{0}, samples.size(), [&](std::size_t index) {
        const fs::path& root = samples[index].root;
        const auto& files = samples[index].sample.files;
        checksums[index] = rose::data::read_disparity(root / *files.disparity)(0, 0) +
                           rose::data::read_disparity(root / *files.disparity_noc)(0, 0) +
                           rose::data::read_image(root / *files.object_map).at<std::uint8_t>(0, 0) +
                           rose::data::read_disparity(predictions / files.left)(0, 0);
      });
    });
    double checksum = 0;
    for (const double value : checksums) checksum += value;
    best_decode = std::min(best_decode, rose::bench::seconds_since(start));

    start = std::chrono::steady_clock::now();
    const auto report = rose::eval::run_benchmark(catalog, *predictor, options);
    best_score = std::min(best_score, rose::bench::seconds_since(start));
    if (report.done != samples.size()) {
      std::fprintf(stderr, "scored %zu of %zu pairs\n", report.done, samples.size());
      return 1;
    }
    if (std::isnan(checksum)) std::printf("(checksum NaN)\n");
  }
  std::printf("%zu pairs at 1242x375, %d job(s), best of %d rounds:\n", samples.size(), jobs,
              rounds);
  std::printf("  decode only (4 PNGs per pair, %d thread(s)): %.3f s  %.1f ms/pair\n", jobs,
              best_decode, 1000 * best_decode / static_cast<double>(samples.size()));
  std::printf("  rose-bench scoring (dir:):     %.3f s  %.1f ms/pair\n", best_score,
              1000 * best_score / static_cast<double>(samples.size()));
  std::printf("  ratio scoring / decode: %.2f (goal <= 1.1)\n", best_score / best_decode);
  return 0;
}
