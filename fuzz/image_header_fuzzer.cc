// The PNG / JPEG header reader behind read_image_info (no pixel decoding).

#include "fuzz_input.h"
#include "rose/core/error.h"
#include "rose/data/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ROSE_FUZZ_EXPECTING_FILE_ERRORS({
    const rose::data::ImageInfo info =
        rose::data::parse_image_info("input", rose::fuzz::as_string(data, size));
    if (info.width <= 0 || info.height <= 0 || info.channels <= 0) std::abort();
  });
  return 0;
}
