#pragma once

// The inputs and expected outputs of the reference tests, as tensors: the street-scene pair of
// data/ and the .npy files made by scripts/reference/ from the official Python code.

#include <torch/torch.h>

#include <filesystem>

namespace rose::testing {

const std::filesystem::path kModelData = ROSE_MODEL_TEST_DATA;

// An 8-bit RGB image as [1, 3, H, W] float values 0..255.
torch::Tensor image_tensor(const std::filesystem::path& path);
// A float32 .npy file of any shape.
torch::Tensor npy_tensor(const std::filesystem::path& path);

}  // namespace rose::testing
