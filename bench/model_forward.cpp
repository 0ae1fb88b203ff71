// The networks of libmodel against their official PyTorch implementations in eager mode, and
// LibTorch with Debian's reference BLAS against OpenBLAS: seconds per forward (best of --rounds
// after a warm-up) and peak resident memory, side by side in one run, with the ratios.
//
//   model_forward [--rounds 2] [--threads 2] [--iters 8] [--kitti-iters 4] [--all-allocators 0]
//                 [--blas-size 128x256] [--raft-official DIR] [--rose-official DIR]
//
// DIR: the official code (princeton-vl/RAFT-Stereo holding core/; the released RoSe code holding
// models/), run through scripts/reference/*.py --time with Debian's python3-torch at the same
// thread count, on the same pair and with the same weights (the deterministic pattern of
// tests/support/deterministic_weights.cpp): the same arithmetic on the same numbers, so that
// neither side is timed on values the other never sees (denormals cost). Without a DIR that
// comparison is skipped. Each side runs under glibc's default allocator and under the toolkit's
// (freed blocks kept in the heap, rose/data/freed_memory.h), so the table shows both what a user
// gets from each and the ratio of like to like; at KITTI size only under the toolkit's unless
// --all-allocators 1 (under glibc's default those four runs take about 7 minutes: with both DIRs
// the default run takes about 6 minutes on 2 cores, --all-allocators 1 about 13). Every
// measurement runs in its own process so that each peak memory is its own; the BLAS comparison
// runs the same process under LD_LIBRARY_PATH pointing at each BLAS (the ViT-B foundation model
// on --blas-size, smaller than the networks' pairs because the reference BLAS takes a minute per
// forward at 256x512; its attention and MLPs are matrix products, while convolutions go through
// oneDNN either way).

#include <sys/wait.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>

#include "bench_support.h"
#include "deterministic_weights.h"
#include "network_timing.h"
#include "rose/data/image_io.h"
#include "rose/model/raft_stereo.h"
#include "rose/model/rose_network.h"

namespace fs = std::filesystem;

namespace {

using rose::bench::format_number;
using rose::bench::measure;
using rose::bench::Timing;

template <typename Forward>
Timing time_forward(Forward forward, int rounds) {
  torch::NoGradGuard no_grad;
  return rose::bench::best_of(forward, rounds);
}

// An 8-bit RGB image as [1, 3, H, W] float values 0..255.
torch::Tensor image_tensor(const fs::path& path) {
  const cv::Mat rgb = rose::data::read_image(path);
  cv::Mat floats;
  rgb.convertTo(floats, CV_32FC3);
  return torch::from_blob(floats.data, {1, rgb.rows, rgb.cols, 3}, torch::kFloat)
      .permute({0, 3, 1, 2})
      .clone();
}

// One measurement in this process on the pair in `folder`: "raft", "rose" or "vfm" (the
// foundation model alone).
int run_child(const std::string& network, const fs::path& folder, int iterations, int rounds) {
  const torch::Tensor left = image_tensor(folder / "left.ppm");
  const torch::Tensor right = image_tensor(folder / "right.ppm");
  Timing timing;
  if (network == "raft") {
    rose::model::RaftStereo raft;
    rose::testing::fill_deterministic_weights(*raft);
    raft->eval();
    timing = time_forward([&] { raft->forward(left, right, iterations, true); }, rounds);
  } else {
    rose::model::RoseConfig config;
    config.variant = rose::model::RoseVariant::kReleased;  // as the official script runs it
    rose::model::RoseNetwork rose(config);
    rose::testing::fill_deterministic_weights(*rose);
    rose->eval();
    const torch::Tensor left_input = rose::model::imagenet_normalized(left);
    const torch::Tensor right_input = rose::model::imagenet_normalized(right);
    if (network == "vfm")
      timing = time_forward(
          [&] {
            rose->backbone()->forward(torch::cat({left_input, right_input}));
          },
          rounds);
    else
      timing =
          time_forward([&] { rose->forward(left_input, right_input, iterations, true); }, rounds);
  }
  rose::bench::print_timing(timing);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const rose::bench::Flags flags(argc, argv);
  const int rounds = flags.integer("--rounds", 2);
  const int threads = flags.integer("--threads", 2);
  torch::set_num_threads(threads);
  const fs::path child = flags.path("--child", "");
  if (!child.empty()) {
    rose::bench::use_allocator(flags.path("--allocator", "retained").string());
    return run_child(child.string(), flags.path("--pair", ""), flags.integer("--iters", 8), rounds);
  }

  const std::string self = fs::canonical("/proc/self/exe").string();
  const std::string common =
      " --rounds " + std::to_string(rounds) + " --threads " + std::to_string(threads);
  const fs::path scripts = fs::path(ROSE_SOURCE_DIR) / "scripts" / "reference";
  const fs::path raft_official = flags.path("--raft-official", "");
  const fs::path rose_official = flags.path("--rose-official", "");
  const fs::path work = fs::temp_directory_path() / "rose-bench-model-forward";
  fs::create_directories(work);
  const bool all_allocators = flags.integer("--all-allocators", 0) != 0;
  int blas_height = 0, blas_width = 0;
  const std::string blas_size = flags.path("--blas-size", "128x256").string();
  if (std::sscanf(blas_size.c_str(), "%dx%d", &blas_height, &blas_width) != 2 || blas_height <= 0 ||
      blas_width <= 0) {
    std::fprintf(stderr, "--blas-size %s: give HEIGHTxWIDTH, e.g. 128x256\n", blas_size.c_str());
    return 2;
  }

  std::printf(
      "LibTorch (C++) against the official PyTorch code in eager mode, %d thread(s), "
      "best of %d after a warm-up\n",
      threads, rounds);
  rose::bench::print_side_by_side_header("network       size     iters", 29);
  struct Size {
    int height, width, iterations;
    bool both_allocators;
  };
  const Size sizes[] = {{256, 512, flags.integer("--iters", 8), true},
                        {384, 1248, flags.integer("--kitti-iters", 4), all_allocators}};  // KITTI
  if (!all_allocators)
    std::printf(
        "(at 384x1248 under the toolkit's allocator only; --all-allocators 1 adds "
        "glibc's default there, about 7 minutes more)\n");
  using rose::bench::Allocator;
  for (const Size& size : sizes) {
    rose::bench::write_random_pair(work, size.height, size.width);
    const std::string pair = " --left " + (work / "left.ppm").string() + " --right " +
                             (work / "right.ppm").string() + " --iters " +
                             std::to_string(size.iterations) + " --threads " +
                             std::to_string(threads) + " --time " + std::to_string(rounds);
    for (const std::string network : {"raft", "rose"}) {
      char size_text[32];
      std::snprintf(size_text, sizeof size_text, " %dx%d", size.height, size.width);
      const auto mine = [&](Allocator allocator) {
        return measure(network + size_text + ", LibTorch, " +
                           rose::bench::allocator_flag(allocator) + " allocator",
                       self + " --child " + network + " --pair " + work.string() + " --iters " +
                           std::to_string(size.iterations) + common + " --allocator " +
                           rose::bench::allocator_flag(allocator));
      };
      rose::bench::SideBySide row;
      row.cpp = mine(Allocator::kRetained);
      if (size.both_allocators) row.cpp_default = mine(Allocator::kGlibcDefault);
      const fs::path& folder = network == "raft" ? raft_official : rose_official;
      if (!folder.empty()) {
        const std::string script =
            "/usr/bin/python3 " +
            (scripts / (network == "raft" ? "raft_stereo_reference.py" : "rose_reference.py"))
                .string() +
            " --official " + folder.string() + pair + " --out " + (work / "unused").string();
        const std::string official = network + size_text + ", official PyTorch, ";
        if (size.both_allocators) row.python = measure(official + "default allocator", script);
        row.python_retained = measure(official + "retained allocator",
                                      rose::bench::with_allocator(Allocator::kRetained, script));
      }
      char label[64];
      std::snprintf(label, sizeof label, "%-13s %4dx%-5d %3d",
                    network == "raft" ? "RAFT-Stereo" : "RoSe", size.height, size.width,
                    size.iterations);
      rose::bench::print_side_by_side_row(label, 29, row);
    }
  }

  std::printf("\nThe ViT-B foundation model (both views, %dx%d) with each BLAS\n", blas_height,
              blas_width);
  rose::bench::write_random_pair(work, blas_height, blas_width);
  const fs::path libraries = "/usr/lib/x86_64-linux-gnu";
  const auto with_blas = [&](const std::string& folders) -> std::optional<Timing> {
    return measure("the ViT-B with the BLAS in " + folders, "LD_LIBRARY_PATH=" + folders + " " +
                                                                self + " --child vfm --pair " +
                                                                work.string() + common);
  };
  const bool reference_present = fs::exists(libraries / "blas" / "libblas.so.3");
  const bool openblas_present = fs::exists(libraries / "openblas-pthread" / "libblas.so.3");
  const auto reference =
      reference_present
          ? with_blas((libraries / "blas").string() + ":" + (libraries / "lapack").string())
          : std::nullopt;
  const auto openblas =
      openblas_present ? with_blas((libraries / "openblas-pthread").string()) : std::nullopt;
  const auto installed = measure("the ViT-B with the installed BLAS",
                                 self + " --child vfm --pair " + work.string() + common);
  const auto row = [](const char* name, const std::optional<Timing>& timing, const char* note) {
    std::printf("%-26s %10s s %9s MB  %s\n", name,
                timing ? format_number(timing->seconds, "%.3f").c_str() : "-",
                timing ? format_number(timing->peak_mb, "%.0f").c_str() : "-", note);
  };
  row("reference BLAS (libblas3)", reference, reference_present ? "" : "(not installed)");
  row("OpenBLAS (pthread)", openblas,
      openblas_present ? "" : "(libopenblas0-pthread not installed)");
  row("as installed", installed, "(the alternatives system's choice)");
  if (reference && openblas)
    std::printf("reference / OpenBLAS = %.2f (how much faster OpenBLAS is)\n",
                reference->seconds / openblas->seconds);
  return 0;
}
