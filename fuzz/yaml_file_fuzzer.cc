// Every YAML file of the toolkit (manifests, presets, suites, recipes) through load_yaml_file:
// aliases that expand without bound and keys given twice are refused by name.

#include "fuzz_input.h"
#include "rose/core/error.h"
#include "rose/data/yaml_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = rose::fuzz::write_input("input.yaml", data, size);
  ROSE_FUZZ_EXPECTING_FILE_ERRORS(rose::data::load_yaml_file(path));
  return 0;
}
