#include "rose/torchscript/compute_device.h"

#include <ATen/autocast_mode.h>
#include <ATen/detail/CUDAHooksInterface.h>
#include <torch/cuda.h>

#include <cstdlib>

#include "rose/core/error.h"
#include "rose/core/limits.h"

namespace rose::torchscript {

namespace {

// The GPU of this process among those present: PyTorch's launcher gives each local rank its own.
int local_gpu_index() {
  const char* local_rank = std::getenv("LOCAL_RANK");
  const int count = static_cast<int>(torch::cuda::device_count());
  if (!local_rank || count <= 0) return 0;
  char* end = nullptr;
  const long rank = std::strtol(local_rank, &end, 10);
  if (end == local_rank || *end != '\0' || rank < 0) return 0;
  return static_cast<int>(rank % count);
}

}  // namespace

bool build_has_cuda() {
  // The CUDA hooks of a CPU-only build answer every query with an error.
  try {
    return at::detail::getCUDAHooks().versionCUDART() > 0;
  } catch (const std::exception&) {
    return false;
  }
}

namespace {

bool is_device_request(const std::string& name) {
  for (const char* request : core::kDeviceRequests)
    if (name == request) return true;
  return false;
}

}  // namespace

std::string device_request_from_name(const std::string& name) {
  if (!is_device_request(name))
    throw std::invalid_argument("unknown device '" + name + "' (cpu, cuda, auto)");
  return name;
}

torch::Device compute_device(const std::string& request, const std::string& who) {
  if (!is_device_request(request))
    throw core::UsageError(who + ": device '" + request + "' is none of cpu, cuda, auto");
  if (request == "cpu") return torch::kCPU;
  if (torch::cuda::is_available())
    return torch::Device(torch::kCUDA, static_cast<c10::DeviceIndex>(local_gpu_index()));
  if (request == "auto") return torch::kCPU;
  throw core::UsageError(who + ": device cuda: " +
                         (build_has_cuda()
                              ? std::string("this machine has no CUDA device LibTorch can use")
                              : std::string("this LibTorch build has no CUDA (Debian's libtorch "
                                            "is CPU-only; build against a CUDA LibTorch, see "
                                            "docs/training.md)")));
}

Precision precision_from_name(const std::string& name) {
  for (const Precision precision : {Precision::kFp32, Precision::kFp16, Precision::kBf16})
    if (name == precision_name(precision)) return precision;
  throw std::invalid_argument("unknown precision '" + name + "' (fp32, fp16, bf16)");
}

std::string precision_name(Precision precision) {
  switch (precision) {
    case Precision::kFp16:
      return "fp16";
    case Precision::kBf16:
      return "bf16";
    case Precision::kFp32:
      break;
  }
  return "fp32";
}

void require_precision_runs_on(Precision precision, const torch::Device& device,
                               const std::string& who) {
  if (precision == Precision::kFp16 && !device.is_cuda())
    throw core::UsageError(who +
                           ": precision fp16 runs on CUDA only (LibTorch's CPU autocast is "
                           "bfloat16: use bf16 on the CPU)");
}

AutocastScope::AutocastScope(const torch::Device& device, Precision precision)
    : enabled_(precision != Precision::kFp32), cuda_(device.is_cuda()) {
  if (!enabled_) return;
  const at::ScalarType type = precision == Precision::kFp16 ? at::kHalf : at::kBFloat16;
  if (cuda_) {
    was_enabled_ = at::autocast::is_enabled();
    previous_type_ = at::autocast::get_autocast_gpu_dtype();
    at::autocast::set_autocast_gpu_dtype(type);
    at::autocast::set_enabled(true);
  } else {
    was_enabled_ = at::autocast::is_cpu_enabled();
    previous_type_ = at::autocast::get_autocast_cpu_dtype();
    at::autocast::set_autocast_cpu_dtype(type);
    at::autocast::set_cpu_enabled(true);
  }
  at::autocast::increment_nesting();
}

AutocastScope::~AutocastScope() {
  if (!enabled_) return;
  // Leaving the outermost scope drops the casts of weights it cached, as torch.autocast does.
  if (at::autocast::decrement_nesting() == 0) at::autocast::clear_cache();
  if (cuda_) {
    at::autocast::set_enabled(was_enabled_);
    at::autocast::set_autocast_gpu_dtype(previous_type_);
  } else {
    at::autocast::set_cpu_enabled(was_enabled_);
    at::autocast::set_autocast_cpu_dtype(previous_type_);
  }
}

}  // namespace rose::torchscript
