// One supervised training step of the RoSe network (train-mode forward, sequence L1, backward,
// gradient clipping, AdamW) in libtrain against the released PyTorch code in eager mode: seconds
// per step (best of --rounds after a warm-up) and peak resident memory, side by side in one run,
// with the ratio.
//
//   train_step [--rounds 2] [--threads 2] [--iters 6] [--batch 2] [--rose-official DIR]
//
// Two configurations: the recipes' small network (manifests/train/networks/small.yaml with the
// reference script's hidden size of 128) on 320x96 crops, and the paper's ViT-B network on a
// 256x512 crop. DIR is the released RoSe code (holding models/), run through
// scripts/reference/rose_reference.py --train-step with Debian's python3-torch at the same thread
// count, with the same deterministic weights (tests/support/deterministic_weights.cpp), the same
// pair and the same target. Without DIR only the C++ side runs. Each side runs under glibc's
// default allocator and under the toolkit's (rose/core/freed_memory.h). Every measurement runs in
// its own process, so that each peak memory is its own.

#include <torch/torch.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "bench_support.h"
#include "deterministic_weights.h"
#include "network_timing.h"
#include "rose/data/image_io.h"
#include "rose/model/rose_network.h"
#include "rose/train/optimizer_state.h"
#include "rose/train/training_objective.h"

namespace fs = std::filesystem;
using rose::bench::Timing;

namespace {

// The flags of the reference script for each configuration, and the same network here.
struct Configuration {
  std::string name;
  int height, width;
  std::string reference_flags;
  nlohmann::json network;
};

std::vector<Configuration> configurations() {
  return {
      {"small",
       96,
       320,
       " --vfm custom --vit-dim 32 --vit-depth 4 --vit-heads 2 --vit-grid 8 --taps 0,1,2,3 "
       "--dpt-channels 16,16,16,16 --features 32 --gru-layers 2 --levels 3 --radius 3",
       {{"encoder", "custom"},
        {"embed_dim", 32},
        {"depth", 4},
        {"num_heads", 2},
        {"position_grid", 8},
        {"taps", {0, 1, 2, 3}},
        {"dpt_channels", {16, 16, 16, 16}},
        {"features", 32},
        {"n_gru_layers", 2},
        {"corr_levels", 3},
        {"corr_radius", 3}}},
      {"paper (ViT-B)", 256, 512, " --vfm vitb", {{"encoder", "vitb"}}},
  };
}

torch::Tensor unit_image(const fs::path& path, int batch) {
  const cv::Mat rgb = rose::data::read_image(path);
  cv::Mat floats;
  rgb.convertTo(floats, CV_32FC3, 1.0 / 255.0);
  return torch::from_blob(floats.data, {1, rgb.rows, rgb.cols, 3}, torch::kFloat)
      .permute({0, 3, 1, 2})
      .clone()
      .repeat({batch, 1, 1, 1});
}

int run_child(const Configuration& configuration, const fs::path& folder, int iterations,
              int batch_size, int rounds) {
  rose::train::TrainingRecipe recipe;
  recipe.step = rose::train::TrainingStep::kPretrain;
  recipe.schedule.train_iterations = iterations;
  nlohmann::json network = configuration.network;
  network["variant"] = "released";  // as the reference script builds it
  rose::model::RoseNetwork rose(rose::model::rose_config_from_json(network));
  rose::testing::fill_deterministic_weights(*rose);

  rose::train::TrainingBatch batch;
  batch.clear_left = unit_image(folder / "left.ppm", batch_size);
  batch.clear_right = unit_image(folder / "right.ppm", batch_size);
  batch.disparity = torch::full({batch_size, 1, configuration.height, configuration.width}, 10.0f);
  batch.disparity_valid = torch::ones_like(batch.disparity);
  batch.weathers.assign(static_cast<std::size_t>(batch_size), "clear");

  const rose::train::NamedParameters parameters = rose::train::trainable_parameters(*rose);
  std::vector<torch::Tensor> tensors;
  for (const auto& [name, parameter] : parameters) tensors.push_back(parameter);
  torch::optim::AdamW optimizer(tensors,
                                torch::optim::AdamWOptions(2e-4).weight_decay(1e-5).eps(1e-8));
  rose::train::TrainingObjective objective(recipe, rose);
  rose->train();
  rose::train::freeze_batch_norm(*rose);
  const auto step = [&] {
    optimizer.zero_grad();
    objective(batch, 0).total.backward();
    torch::nn::utils::clip_grad_norm_(tensors, 1.0);
    optimizer.step();
  };
  const Timing timing = rose::bench::best_of(step, rounds);
  rose::bench::print_timing(timing);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const rose::bench::Flags flags(argc, argv);
  const int rounds = flags.integer("--rounds", 2);
  const int threads = flags.integer("--threads", 2);
  const int iterations = flags.integer("--iters", 6);
  const int batch = flags.integer("--batch", 2);
  torch::set_num_threads(threads);
  const std::vector<Configuration> all = configurations();
  const int child = flags.integer("--child", -1);
  if (child >= 0) {
    rose::bench::use_allocator(flags.path("--allocator", "retained").string());
    return run_child(all.at(static_cast<std::size_t>(child)), flags.path("--pair", ""), iterations,
                     batch, rounds);
  }

  const std::string self = fs::canonical("/proc/self/exe").string();
  const fs::path official = flags.path("--rose-official", "");
  const fs::path script = fs::path(ROSE_SOURCE_DIR) / "scripts" / "reference" / "rose_reference.py";
  const fs::path work = fs::temp_directory_path() / "rose-bench-train-step";
  fs::create_directories(work);
  std::printf(
      "A supervised training step of RoSe: libtrain (C++) against the released PyTorch "
      "code in eager mode, %d thread(s), batch %d, %d iterations, best of %d after a "
      "warm-up\n",
      threads, batch, iterations, rounds);
  rose::bench::print_side_by_side_header("network        size", 24);
  using rose::bench::Allocator;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Configuration& configuration = all[i];
    rose::bench::write_random_pair(work, configuration.height, configuration.width);
    const std::string common = " --rounds " + std::to_string(rounds) + " --threads " +
                               std::to_string(threads) + " --iters " + std::to_string(iterations) +
                               " --batch " + std::to_string(batch);
    const auto mine = [&](Allocator allocator) {
      return rose::bench::measure(configuration.name + ", libtrain, " +
                                      rose::bench::allocator_flag(allocator) + " allocator",
                                  self + " --child " + std::to_string(i) + " --pair " +
                                      work.string() + common + " --allocator " +
                                      rose::bench::allocator_flag(allocator));
    };
    rose::bench::SideBySide row;
    row.cpp = mine(Allocator::kRetained);
    row.cpp_default = mine(Allocator::kGlibcDefault);
    if (!official.empty()) {
      const std::string reference =
          "/usr/bin/python3 " + script.string() + " --official " + official.string() + " --left " +
          (work / "left.ppm").string() + " --right " + (work / "right.ppm").string() + " --out " +
          (work / "unused").string() + " --variant released --iters " + std::to_string(iterations) +
          " --threads " + std::to_string(threads) + " --batch " + std::to_string(batch) +
          " --train-step " + std::to_string(rounds) + configuration.reference_flags;
      const std::string released = configuration.name + ", released PyTorch, ";
      row.python = rose::bench::measure(released + "default allocator", reference);
      row.python_retained =
          rose::bench::measure(released + "retained allocator",
                               rose::bench::with_allocator(Allocator::kRetained, reference));
    }
    char label[64];
    std::snprintf(label, sizeof label, "%-14s %4dx%-4d", configuration.name.c_str(),
                  configuration.height, configuration.width);
    rose::bench::print_side_by_side_row(label, 24, row);
  }
  return 0;
}
