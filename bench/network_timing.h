#pragma once

// What the network benchmarks (model_forward, train_step) share: a random stereo pair both sides
// read, measurements in child processes that print one "timing:" line, and the table's number
// format.

#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace rose::bench {

struct Timing {
  double seconds = NAN;
  double peak_mb = NAN;
};

// The best wall time of `rounds` calls of `run` after one warm-up call, and the peak memory.
Timing best_of(const std::function<void()>& run, int rounds);

// This process's peak resident memory (VmHWM).
double peak_resident_mb();

// The line a child prints and measure() reads.
void print_timing(const Timing& timing);

// Runs `command` and reads the "timing: seconds=S peak_mb=M" line it prints; none when it fails.
std::optional<Timing> measure(const std::string& command);

// A smooth random RGB pair (the right view shifted by 6 px) as folder/left.ppm and right.ppm, the
// one format the reference scripts read.
void write_random_pair(const std::filesystem::path& folder, int height, int width);

// printf of a value, "-" when it is not finite.
std::string format_number(double value, const char* pattern);

}  // namespace rose::bench
