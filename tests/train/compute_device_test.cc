// The one place device requests and precisions are read (rose/torchscript/compute_device.h):
// cpu, auto and cuda as a CPU build answers them, fp16 refused off CUDA, and autocast switched
// on inside a scope only, as torch.autocast does.

#include "rose/torchscript/compute_device.h"

#include <ATen/autocast_mode.h>
#include <gtest/gtest.h>
#include <torch/cuda.h>

#include "rose/core/error.h"

namespace rose::torchscript {
namespace {

void expect_usage_error(const std::function<void()>& call, const std::string& words) {
  try {
    call();
    ADD_FAILURE() << "no usage error: " << words;
  } catch (const core::UsageError& error) {
    EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
  }
}

TEST(ComputeDevice, RequestsResolveAsTheBuildAndMachineAllow) {
  EXPECT_TRUE(compute_device("cpu", "rose").is_cpu());
  EXPECT_EQ(compute_device("auto", "rose").is_cuda(), torch::cuda::is_available());
  expect_usage_error([] { compute_device("gpu", "rose"); }, "rose: device 'gpu' is none of");
  if (torch::cuda::is_available()) {
    EXPECT_TRUE(compute_device("cuda", "rose").is_cuda());
  } else {
    expect_usage_error([] { compute_device("cuda", "recipe"); },
                       build_has_cuda() ? "recipe: device cuda: this machine has no CUDA device"
                                        : "recipe: device cuda: this LibTorch build has no CUDA");
  }
}

TEST(ComputeDevice, PrecisionsByNameAndWhereTheyRun) {
  for (const std::string name : {"fp32", "fp16", "bf16"})
    EXPECT_EQ(precision_name(precision_from_name(name)), name);
  EXPECT_THROW(precision_from_name("fp8"), std::invalid_argument);
  expect_usage_error([] { require_precision_runs_on(Precision::kFp16, torch::kCPU, "precision"); },
                     "precision: precision fp16 runs on CUDA only");
  require_precision_runs_on(Precision::kBf16, torch::kCPU, "precision");
  require_precision_runs_on(Precision::kFp32, torch::kCPU, "precision");
}

TEST(ComputeDevice, AutocastRunsConvolutionsInBfloat16InsideItsScopeOnly) {
  torch::nn::Conv2d conv(torch::nn::Conv2dOptions(3, 4, 3));
  const torch::Tensor x = torch::randn({1, 3, 8, 8});
  {
    const AutocastScope autocast(torch::kCPU, Precision::kBf16);
    EXPECT_TRUE(at::autocast::is_cpu_enabled());
    EXPECT_EQ(conv->forward(x).scalar_type(), torch::kBFloat16);
    {
      const AutocastScope nested(torch::kCPU, Precision::kBf16);
      EXPECT_EQ(conv->forward(x).scalar_type(), torch::kBFloat16);
    }
    EXPECT_TRUE(at::autocast::is_cpu_enabled());  // the outer scope is still on
  }
  EXPECT_FALSE(at::autocast::is_cpu_enabled());
  EXPECT_EQ(conv->forward(x).scalar_type(), torch::kFloat);
  {
    const AutocastScope fp32(torch::kCPU, Precision::kFp32);
    EXPECT_FALSE(at::autocast::is_cpu_enabled());
    EXPECT_EQ(conv->forward(x).scalar_type(), torch::kFloat);
  }
  EXPECT_EQ(conv->weight.scalar_type(), torch::kFloat);  // the weights themselves stay fp32
}

}  // namespace
}  // namespace rose::torchscript
