# rose::torchscript: loading and feeding TorchScript files, and the one place LibTorch's headers
# (<torch/script.h> and <torch/torch.h>) are precompiled; every other LibTorch target reuses them.
rose_add_torch_library(torchscript
  SOURCES src/torchscript_file.cpp src/compute_device.cpp
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/include
  DEPS rose::data nlohmann_json::nlohmann_json opencv_core)
target_include_directories(rose_torchscript PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
add_library(rose::torchscript ALIAS rose_torchscript)
target_precompile_headers(rose_torchscript PRIVATE <torch/script.h> <torch/torch.h>)
