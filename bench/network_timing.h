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
// Says on stderr what it runs (`what`) and how long that took: a table of such runs takes minutes.
std::optional<Timing> measure(const std::string& what, const std::string& command);

// A smooth random RGB pair (the right view shifted by 6 px) as folder/left.ppm and right.ppm, the
// one format the reference scripts read.
void write_random_pair(const std::filesystem::path& folder, int height, int width);

// Each side runs under two allocator settings: glibc's defaults, and the toolkit's
// (rose::core::retain_freed_memory(), which every rose-* tool applies at start). A C++ child is
// told with `--allocator default|retained`; a Python child gets the same setting through glibc's
// environment variables.
enum class Allocator { kGlibcDefault, kRetained };
const char* allocator_flag(Allocator allocator);
// Applies the allocator named by a child's --allocator value (retained unless "default").
void use_allocator(const std::string& flag);
// `command` prefixed with the environment that gives a process `allocator`.
std::string with_allocator(Allocator allocator, const std::string& command);

// The four measurements of one row: the C++ and the Python side under both allocators.
struct SideBySide {
  std::optional<Timing> cpp, cpp_default, python, python_retained;
};
// Header and row of the table both network benchmarks print: seconds for each of the four, the
// ratio C++ / Python as each is run by default (the toolkit retains, PyTorch does not) and the
// ratio under the same allocator, and the peak memory of each side as it is run (under the
// toolkit's allocator where a row has no glibc default run).
void print_side_by_side_header(const char* first_column, int width);
void print_side_by_side_row(const std::string& first_column, int width, const SideBySide& row);

// printf of a value, "-" when it is not finite.
std::string format_number(double value, const char* pattern);

}  // namespace rose::bench
