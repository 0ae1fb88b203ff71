#pragma once

// Loading a TorchScript file the toolkit runs (a stereo network here; weather translators share
// the same conventions): the module, its `rose.json` metadata (an extra file inside the .pt), the
// device it runs on, and the file's content hash for the catalog.
//
// Threads: LibTorch's intra-op pool is sized once, to the cores the caller leaves it, so that it
// and the TBB workers that load and score pairs do not oversubscribe the machine.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>
#include <torch/script.h>

namespace rose::eval {

struct TorchScriptFile {
  torch::jit::Module module;
  nlohmann::json metadata = nlohmann::json::object();  // {} when the file has no rose.json
  bool has_metadata = false;
  std::string content_hash;                            // XXH3-64 hex of the file
  torch::Device device = torch::kCPU;
  torch::Dtype dtype = torch::kFloat;                  // the module's parameter type
};

// device: "cpu", "cuda" or "auto" (CUDA when this LibTorch build has it and a GPU is present).
// Throws FileError naming the file when it cannot be loaded or its rose.json is not JSON;
// UsageError when "cuda" is asked for and not available.
TorchScriptFile load_torchscript_file(const std::filesystem::path& path, const std::string& device);

// Sets LibTorch's intra-op threads (0 = all cores); called once per process.
void set_torch_threads(int threads);

// Pads a [B,C,H,W] tensor at the bottom and right by replicating the border, so that H and W
// become multiples of `multiple` (no shift of pixel coordinates, so disparities stay valid).
torch::Tensor pad_to_multiple(const torch::Tensor& batch, int multiple);

}  // namespace rose::eval
