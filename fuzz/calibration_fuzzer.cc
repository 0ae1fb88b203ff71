// One calibration reader per target, chosen by ROSE_CALIBRATION_READER (a function of
// rose::data) and ROSE_CALIBRATION_FILE (the file name the reader sees).

#include <cmath>

#include "fuzz_input.h"
#include "rose/core/error.h"
#include "rose/data/calibration_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = rose::fuzz::write_input(ROSE_CALIBRATION_FILE, data, size);
  ROSE_FUZZ_EXPECTING_FILE_ERRORS({
    const rose::data::Calibration c = rose::data::ROSE_CALIBRATION_READER(path);
    // What every reader promises: finite numbers, positive focal lengths and baseline.
    if (!c.is_valid() || !std::isfinite(c.fx) || !std::isfinite(c.fy) || !std::isfinite(c.cx) ||
        !std::isfinite(c.cy) || !std::isfinite(c.baseline_m) || !std::isfinite(c.doffs))
      std::abort();
  });
  return 0;
}
