#pragma once

// For the tests of TorchScript consumers: define a module from TorchScript source, script it and
// save it with an optional rose.json, as an exporter would. Header-only, so the support library
// itself needs no LibTorch.

#include <torch/script.h>

#include <filesystem>
#include <string>

namespace rose::testing {

inline std::filesystem::path save_scripted_module(const std::filesystem::path& path,
                                                  const std::string& source,
                                                  const std::string& rose_json) {
  torch::jit::Module module("Scripted");
  module.define(source);
  torch::jit::ExtraFilesMap extra;
  if (!rose_json.empty()) extra["rose.json"] = rose_json;
  module.save(path.string(), extra);
  return path;
}

}  // namespace rose::testing
