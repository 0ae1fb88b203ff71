// Seconds per KITTI-size pair for a small convolutional TorchScript translator on the CPU: the two
// views of a pair as two forwards of one image each, side by side with one forward of both views
// as a batch of 2 (what rose-synth does), and the ratio.
//
//   translator_throughput [--rounds 5] [--threads 0]
//
// The network (conv 3->16, ReLU, conv 16->16, ReLU, conv 16->3, tanh; 3x3 kernels) is made here,
// scripted and saved with its rose.json; a real CycleGAN-Turbo is ~1.4 B parameters, so this
// measures the batching and the toolkit's own overhead, not a GAN's cost.

#include <torch/script.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "bench_support.h"
#include "rose/torchscript/torchscript_file.h"

namespace fs = std::filesystem;

namespace {

fs::path save_small_translator(const fs::path& folder) {
  torch::jit::Module module("SmallTranslator");
  torch::manual_seed(1);
  module.register_parameter("w1", torch::randn({16, 3, 3, 3}) * 0.2, false);
  module.register_parameter("w2", torch::randn({16, 16, 3, 3}) * 0.1, false);
  module.register_parameter("w3", torch::randn({3, 16, 3, 3}) * 0.1, false);
  module.define(R"(
def forward(self, x):
    y = torch.relu(torch.conv2d(x, self.w1, padding=1))
    y = torch.relu(torch.conv2d(y, self.w2, padding=1))
    return torch.tanh(torch.conv2d(y, self.w3, padding=1))
)");
  fs::create_directories(folder);
  const fs::path file = folder / "small_translator.pt";
  module.save(file.string(),
              {{"rose.json", R"({"name": "small", "weather": "night", "multiple_of": 8})"}});
  return file;
}

}  // namespace

int main(int argc, char** argv) {
  const rose::bench::Flags flags(argc, argv);
  const int rounds = flags.integer("--rounds", 5);
  rose::torchscript::set_torch_threads(flags.integer("--threads", 0));
  const fs::path file = save_small_translator(fs::temp_directory_path() / "rose-bench-translator");
  rose::torchscript::TorchScriptFile network =
      rose::torchscript::load_torchscript_file(file, "cpu");
  torch::NoGradGuard no_grad;
  // KITTI's 1242x375, padded to the network's multiple of 8.
  const torch::Tensor pair = torch::rand({2, 3, 376, 1248}) * 2 - 1;
  const auto forward = [&](const torch::Tensor& batch) {
    return network.module.forward({batch}).toTensor().sum().item<double>();
  };
  forward(pair);  // warm-up: the first call of a TorchScript module compiles its graph

  double best_single = INFINITY, best_batched = INFINITY, checksum = 0;
  for (int round = 0; round < rounds; ++round) {
    auto start = std::chrono::steady_clock::now();
    checksum += forward(pair.slice(0, 0, 1)) + forward(pair.slice(0, 1, 2));
    best_single = std::min(best_single, rose::bench::seconds_since(start));
    start = std::chrono::steady_clock::now();
    checksum += forward(pair);
    best_batched = std::min(best_batched, rose::bench::seconds_since(start));
  }
  std::printf("small conv translator, KITTI size (1248x376 padded), CPU, best of %d rounds:\n",
              rounds);
  std::printf("  one view per forward (2 forwards): %.3f s per pair\n", best_single);
  std::printf("  both views in one forward:         %.3f s per pair\n", best_batched);
  std::printf("  ratio one-view / batched: %.2f%s\n", best_single / best_batched,
              std::isfinite(checksum) ? "" : " (non-finite output)");
  return 0;
}
