#pragma once

// What every TorchScript file the toolkit runs shares (stereo networks in rose-bench, weather
// translators in rose-synth): the module, its `rose.json` metadata (an extra file inside the .pt),
// the device and precision it runs in, the file's content hash for the catalog, and moving RGB
// images in and out of tensors.
//
// Threads: callers serialise forwards, and LibTorch's intra-op pool is sized once per process
// (all cores by default), so the TBB workers that load, score and write pairs run between
// forwards instead of competing with them.

#include <torch/script.h>

#include <atomic>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace rose::torchscript {

// A TorchScript file is a program: loading it runs its code, and so does each forward. A forward
// gets this long (seconds) unless the caller gives another limit (--timeout).
inline constexpr double kDefaultForwardLimitS = 600.0;

struct TorchScriptFile {
  torch::jit::Module module;
  double forward_limit_s = kDefaultForwardLimitS;  // 0: no limit
  // Set when a forward ran past the limit: the program may still be running in its thread, so
  // the file is not run again.
  std::shared_ptr<std::atomic<bool>> abandoned = std::make_shared<std::atomic<bool>>(false);
  nlohmann::json metadata = nlohmann::json::object();  // {} when the file has no rose.json
  bool has_metadata = false;
  std::string content_hash;  // XXH3-64 hex of the file
  torch::Device device = torch::kCPU;
  torch::Dtype dtype = torch::kFloat;  // the module's parameter type
};

// device: "cpu", "cuda" or "auto" (CUDA when this LibTorch build has it and a GPU is present).
// Throws FileError naming the file when it cannot be loaded or its rose.json is not JSON;
// UsageError when "cuda" is asked for and not available.
TorchScriptFile load_torchscript_file(const std::filesystem::path& path, const std::string& device);

// module.forward(inputs), without gradients, within file.forward_limit_s. Throws FileError naming
// `path`: when forward throws (with the program's own message, not only the interpreter's), and
// when it does not return in time (the forward is abandoned, and so is the file: every later call
// fails at once).
c10::IValue run_forward(TorchScriptFile& file, const std::filesystem::path& path,
                        std::vector<c10::IValue> inputs);

// Sets LibTorch's intra-op threads (0 = all cores); called once per process.
void set_torch_threads(int threads);

enum class PadMode { kReplicate, kReflect };

// Pads a [B,C,H,W] tensor at the bottom and right so that H and W become multiples of `multiple`
// (no shift of pixel coordinates, so disparities stay valid and cropping back is exact).
torch::Tensor pad_to_multiple(const torch::Tensor& batch, int multiple,
                              PadMode mode = PadMode::kReplicate);

// RGB 8-bit images of one size -> [N,3,H,W] float in 0..255, on the CPU.
torch::Tensor images_to_tensor(const std::vector<cv::Mat>& images);

// One [3,H,W] float tensor in 0..255 (any device) -> an RGB 8-bit image, rounded and clamped.
cv::Mat tensor_to_image(const torch::Tensor& image);

// "[1,3,64,80]", for error messages.
std::string shape_of(const torch::Tensor& tensor);

}  // namespace rose::torchscript
