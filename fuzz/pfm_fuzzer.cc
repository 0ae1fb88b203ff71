// Portable Float Maps, from memory and through the file reader (which sizes data from the file).

#include "fuzz_input.h"
#include "rose/core/error.h"
#include "rose/data/pfm.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ROSE_FUZZ_EXPECTING_FILE_ERRORS({
    const cv::Mat image = rose::data::decode_pfm("input.pfm", rose::fuzz::as_string(data, size));
    if (image.empty()) std::abort();
  });
  const auto path = rose::fuzz::write_input("input.pfm", data, size);
  ROSE_FUZZ_EXPECTING_FILE_ERRORS(rose::data::read_pfm_size(path));
  ROSE_FUZZ_EXPECTING_FILE_ERRORS(rose::data::read_pfm(path));
  return 0;
}
