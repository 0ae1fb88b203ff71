// NumPy .npy files: the header dictionary and 2-D numeric arrays.

#include "fuzz_input.h"
#include "rose/core/error.h"
#include "rose/data/npy.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes = rose::fuzz::as_string(data, size);
  ROSE_FUZZ_EXPECTING_FILE_ERRORS(rose::data::parse_npy_header("input.npy", bytes));
  ROSE_FUZZ_EXPECTING_FILE_ERRORS({
    const cv::Mat1f matrix = rose::data::decode_npy_matrix("input.npy", bytes);
    if (matrix.empty()) std::abort();
  });
  return 0;
}
