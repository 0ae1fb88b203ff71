// Dataset manifests (manifests/datasets/*.yaml) through load_dataset_manifest.

#include "fuzz_input.h"
#include "rose/core/error.h"
#include "rose/data/dataset_manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = rose::fuzz::write_input("manifest.yaml", data, size);
  ROSE_FUZZ_EXPECTING_FILE_ERRORS(rose::data::load_dataset_manifest(path));
  return 0;
}
