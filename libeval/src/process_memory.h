#pragma once

// The process's peak resident memory (Linux VmHWM), what a run reports as a CPU predictor's
// memory. Resetting it at the start of a run makes the figure that run's own.

#include <cstdint>

namespace rose::eval {

void reset_peak_resident_memory();
std::int64_t peak_resident_memory_bytes();  // 0 when unknown

}  // namespace rose::eval
