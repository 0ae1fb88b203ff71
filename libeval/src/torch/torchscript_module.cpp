#include "torch/torchscript_module.h"

#include <mutex>
#include <thread>

#include <ATen/Parallel.h>
#include <torch/cuda.h>

#include "rose/data/error.h"
#include "rose/data/hashing.h"

namespace rose::eval {

namespace fs = std::filesystem;

TorchScriptFile load_torchscript_file(const fs::path& path, const std::string& device) {
  if (!fs::is_regular_file(path)) throw data::FileError(path, "no such TorchScript file");
  TorchScriptFile file;
  if (device == "cuda" && !torch::cuda::is_available())
    throw data::UsageError("--device cuda: this LibTorch build or machine has no CUDA device");
  if (device == "cuda" || (device == "auto" && torch::cuda::is_available()))
    file.device = torch::Device(torch::kCUDA);
  torch::jit::ExtraFilesMap extra_files{{"rose.json", ""}};
  try {
    file.module = torch::jit::load(path.string(), file.device, extra_files);
  } catch (const std::exception& error) {
    std::string message = error.what();
    message = message.substr(0, message.find('\n'));
    throw data::FileError(path, "is not a loadable TorchScript module: " + message);
  }
  file.module.eval();
  const std::string& metadata = extra_files["rose.json"];
  if (!metadata.empty()) {
    try {
      file.metadata = nlohmann::json::parse(metadata);
    } catch (const nlohmann::json::exception& error) {
      throw data::FileError(path, std::string("its rose.json is not valid JSON: ") + error.what());
    }
    if (!file.metadata.is_object()) throw data::FileError(path, "its rose.json is not an object");
    file.has_metadata = true;
  }
  for (const torch::Tensor& parameter : file.module.parameters()) {
    file.dtype = parameter.scalar_type();
    break;
  }
  file.content_hash = data::hash_to_hex(data::hash_file(path));
  return file;
}

void set_torch_threads(int threads) {
  static std::once_flag once;
  std::call_once(once, [threads] {
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    at::set_num_threads(threads > 0 ? threads : cores);
  });
}

torch::Tensor pad_to_multiple(const torch::Tensor& batch, int multiple) {
  if (multiple <= 1) return batch;
  const std::int64_t height = batch.size(2);
  const std::int64_t width = batch.size(3);
  const std::int64_t pad_bottom = (multiple - height % multiple) % multiple;
  const std::int64_t pad_right = (multiple - width % multiple) % multiple;
  if (pad_bottom == 0 && pad_right == 0) return batch;
  return at::replication_pad2d(batch, {0, pad_right, 0, pad_bottom});
}

}  // namespace rose::eval
