// Weather presets (manifests/weather/*.yaml) and override files through libtranslate's loaders.

#include "fuzz_input.h"
#include "rose/core/error.h"
#include "rose/translate/weather_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = rose::fuzz::write_input("preset.yaml", data, size);
  ROSE_FUZZ_EXPECTING_FILE_ERRORS(rose::translate::load_weather_preset(path));
  ROSE_FUZZ_EXPECTING_FILE_ERRORS(rose::translate::load_overrides(path));
  return 0;
}
