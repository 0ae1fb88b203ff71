#pragma once

// The command lines of the rose-train tests: the tool and the recipes of manifests/train.

#include <string>

#include "rose/data/dataset_manifest.h"

namespace rose::testing {

inline std::string train(const std::string& arguments) {
  return std::string(ROSE_TRAIN_EXECUTABLE) + " " + arguments;
}

inline std::string recipe(const std::string& name) {
  return (data::default_manifest_folder() / "train" / (name + ".yaml")).string();
}

}  // namespace rose::testing
