#pragma once

// Where and in which precision the toolkit's LibTorch work runs: the one place a device request
// ("cpu", "cuda", "auto") becomes a torch::Device, for the networks rose-bench runs, the
// translators rose-synth runs and the training of rose-train, and where mixed precision
// (autocast) is switched on. Debian's LibTorch is built for the CPU only; a CUDA LibTorch
// (docs/training.md, "GPUs") takes the same requests.

#include <torch/torch.h>

#include <string>

namespace rose::torchscript {

// "cpu": the CPU; "cuda": the GPU of this process (LOCAL_RANK's, modulo the GPUs present, under
// PyTorch's launcher; the first otherwise); "auto": that GPU when the build and the machine have
// one, else the CPU. Throws core::UsageError, with `who` ("rose", "recipe device") in front,
// for another word and for "cuda" where this LibTorch build or this machine has no CUDA device.
torch::Device compute_device(const std::string& request, const std::string& who);

// `name` when it is a request compute_device() takes (cpu, cuda, auto); throws
// std::invalid_argument naming the choices otherwise (what recipes check when they are read).
std::string device_request_from_name(const std::string& name);

// Whether this LibTorch build was compiled with CUDA (Debian's is not).
bool build_has_cuda();

enum class Precision { kFp32, kFp16, kBf16 };

// "fp32", "fp16", "bf16"; throws std::invalid_argument naming the choices.
Precision precision_from_name(const std::string& name);
std::string precision_name(Precision precision);

// Throws core::UsageError, with `who` in front, where `precision` cannot run on `device`: fp16
// autocast needs CUDA (LibTorch 1.13's CPU autocast is bfloat16 only).
void require_precision_runs_on(Precision precision, const torch::Device& device,
                               const std::string& who);

// While it lives, the forwards of this thread run under autocast to `precision` on `device`'s
// kind (nothing for fp32), as torch.autocast does in Python: convolutions and matrix products in
// the lower precision, reductions and losses in fp32. Backward passes go outside it.
class AutocastScope {
 public:
  AutocastScope(const torch::Device& device, Precision precision);
  ~AutocastScope();
  AutocastScope(const AutocastScope&) = delete;
  AutocastScope& operator=(const AutocastScope&) = delete;

 private:
  bool enabled_ = false;
  bool cuda_ = false;
  bool was_enabled_ = false;
  at::ScalarType previous_type_ = at::kFloat;
};

}  // namespace rose::torchscript
