// KITTI-style 16-bit disparity PNGs: the header checks, then decoding through OpenImageIO.

#include "fuzz_input.h"
#include "rose/core/error.h"
#include "rose/data/disparity_png.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = rose::fuzz::write_input("disparity.png", data, size);
  ROSE_FUZZ_EXPECTING_FILE_ERRORS({
    const cv::Mat1f disparity = rose::data::read_disparity_png(path, 256.0);
    if (disparity.empty()) std::abort();
  });
  return 0;
}
