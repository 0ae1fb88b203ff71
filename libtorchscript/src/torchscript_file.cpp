#include "rose/torchscript/torchscript_file.h"

#include <ATen/Parallel.h>
#include <torch/cuda.h>

#include <chrono>
#include <cstring>
#include <future>
#include <mutex>
#include <sstream>
#include <thread>

#include "rose/core/error.h"
#include "rose/core/hashing.h"
#include "rose/core/json_text.h"
#include "rose/core/process_exit.h"
#include "rose/torchscript/compute_device.h"

namespace rose::torchscript {

namespace fs = std::filesystem;

TorchScriptFile load_torchscript_file(const fs::path& path, const std::string& device) {
  if (!fs::is_regular_file(path)) throw core::FileError(path, "no such TorchScript file");
  TorchScriptFile file;
  file.device = compute_device(device, "--device");
  torch::jit::ExtraFilesMap extra_files{{"rose.json", ""}};
  try {
    file.module = torch::jit::load(path.string(), file.device, extra_files);
  } catch (const std::exception& error) {
    std::string message = error.what();
    message = message.substr(0, message.find('\n'));
    throw core::FileError(path, "is not a loadable TorchScript module: " + message);
  }
  file.module.eval();
  const std::string& metadata = extra_files["rose.json"];
  if (!metadata.empty()) {
    file.metadata = core::parse_json(metadata, path, "its rose.json");
    if (!file.metadata.is_object()) throw core::FileError(path, "its rose.json is not an object");
    file.has_metadata = true;
  }
  for (const torch::Tensor& parameter : file.module.parameters()) {
    file.dtype = parameter.scalar_type();
    break;
  }
  file.content_hash = core::hash_to_hex(core::hash_file(path));
  return file;
}

namespace {

// The program's own words in an interpreter error: TorchScript prints "The following operation
// failed in the TorchScript interpreter", a traceback, and last the exception the code raised.
std::string program_message(const std::string& what) {
  std::vector<std::string> lines;
  std::istringstream stream(what);
  for (std::string line; std::getline(stream, line);)
    if (!line.empty()) lines.push_back(line);
  for (auto it = lines.rbegin(); it != lines.rend(); ++it)
    if (it->find("Error: ") != std::string::npos || it->find("Exception: ") != std::string::npos)
      return *it;
  return lines.empty() ? what : lines.front();
}

}  // namespace

c10::IValue run_forward(TorchScriptFile& file, const fs::path& path,
                        std::vector<c10::IValue> inputs) {
  if (file.abandoned->load())
    throw core::FileError(path, "an earlier forward did not return within " +
                                    std::to_string(static_cast<long>(file.forward_limit_s)) +
                                    " s; the program is not run again");
  auto result = std::make_shared<std::promise<c10::IValue>>();
  std::future<c10::IValue> done = result->get_future();
  // A thread of its own, so that a program that never returns can be left behind.
  std::thread([module = file.module, inputs = std::move(inputs), result]() mutable {
    try {
      torch::NoGradGuard no_grad;
      result->set_value(module.forward(std::move(inputs)));
    } catch (...) {
      result->set_exception(std::current_exception());
    }
  }).detach();
  if (file.forward_limit_s > 0 && done.wait_for(std::chrono::duration<double>(
                                      file.forward_limit_s)) != std::future_status::ready) {
    file.abandoned->store(true);
    core::note_abandoned_thread();
    throw core::FileError(path, "forward did not return within " +
                                    std::to_string(static_cast<long>(file.forward_limit_s)) +
                                    " s (--timeout sets the limit)");
  }
  try {
    return done.get();
  } catch (const core::FileError&) {
    throw;
  } catch (const std::exception& error) {
    throw core::FileError(path, "forward failed: " + program_message(error.what()));
  }
}

void set_torch_threads(int threads) {
  static std::once_flag once;
  std::call_once(once, [threads] {
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    at::set_num_threads(threads > 0 ? threads : cores);
  });
}

torch::Tensor pad_to_multiple(const torch::Tensor& batch, int multiple, PadMode mode) {
  if (multiple <= 1) return batch;
  const std::int64_t height = batch.size(2);
  const std::int64_t width = batch.size(3);
  const std::int64_t pad_bottom = (multiple - height % multiple) % multiple;
  const std::int64_t pad_right = (multiple - width % multiple) % multiple;
  if (pad_bottom == 0 && pad_right == 0) return batch;
  if (mode == PadMode::kReflect) return at::reflection_pad2d(batch, {0, pad_right, 0, pad_bottom});
  return at::replication_pad2d(batch, {0, pad_right, 0, pad_bottom});
}

torch::Tensor images_to_tensor(const std::vector<cv::Mat>& images) {
  std::vector<torch::Tensor> tensors;
  for (const cv::Mat& image : images) {
    const cv::Mat contiguous = image.isContinuous() ? image : image.clone();
    tensors.push_back(
        torch::from_blob(contiguous.data, {contiguous.rows, contiguous.cols, 3}, torch::kUInt8)
            .permute({2, 0, 1})
            .to(torch::kFloat));  // copies, so `contiguous` may go
  }
  return torch::stack(tensors);
}

cv::Mat tensor_to_image(const torch::Tensor& image) {
  const torch::Tensor bytes = image.detach()
                                  .to(torch::kCPU, torch::kFloat)
                                  .round()
                                  .clamp(0, 255)
                                  .to(torch::kUInt8)
                                  .permute({1, 2, 0})
                                  .contiguous();
  cv::Mat result(static_cast<int>(bytes.size(0)), static_cast<int>(bytes.size(1)), CV_8UC3);
  std::memcpy(result.data, bytes.data_ptr<std::uint8_t>(), result.total() * 3);
  return result;
}

std::string shape_of(const torch::Tensor& tensor) {
  std::string text = "[";
  for (std::int64_t i = 0; i < tensor.dim(); ++i)
    text += (i ? "," : "") + std::to_string(tensor.size(i));
  return text + "]";
}

}  // namespace rose::torchscript
