#include "network_timing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bench_support.h"
#include "rose/core/freed_memory.h"

namespace rose::bench {

Timing best_of(const std::function<void()>& run, int rounds) {
  run();  // warm-up
  Timing timing;
  timing.seconds = INFINITY;
  for (int i = 0; i < rounds; ++i) {
    const auto start = std::chrono::steady_clock::now();
    run();
    timing.seconds = std::min(timing.seconds, seconds_since(start));
  }
  timing.peak_mb = peak_resident_mb();
  return timing;
}

double peak_resident_mb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return NAN;
}

void print_timing(const Timing& timing) {
  std::printf("timing: seconds=%.4f peak_mb=%.1f\n", timing.seconds, timing.peak_mb);
}

std::optional<Timing> measure(const std::string& what, const std::string& command) {
  std::fprintf(stderr, "  measuring %s ...", what.c_str());
  const auto start = std::chrono::steady_clock::now();
  std::FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
  if (!pipe) {
    std::fprintf(stderr, " cannot start it\n");
    return std::nullopt;
  }
  std::optional<Timing> timing;
  char line[512];
  while (std::fgets(line, sizeof line, pipe)) {
    Timing parsed;
    if (std::sscanf(line, "timing: seconds=%lf peak_mb=%lf", &parsed.seconds, &parsed.peak_mb) == 2)
      timing = parsed;
  }
  const int status = pclose(pipe);
  std::fprintf(stderr, " %s after %.0f s\n", status == 0 && timing ? "done" : "FAILED",
               seconds_since(start));
  if (status != 0) return std::nullopt;
  return timing;
}

void write_random_pair(const std::filesystem::path& folder, int height, int width) {
  cv::Mat image(height, width, CV_8UC3);
  cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(255));
  cv::GaussianBlur(image, image, cv::Size(0, 0), 3.0);
  cv::imwrite((folder / "left.ppm").string(), image);
  cv::Mat shifted;
  cv::warpAffine(image, shifted, cv::Mat1d({2, 3}, {1, 0, -6, 0, 1, 0}), image.size(),
                 cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  cv::imwrite((folder / "right.ppm").string(), shifted);
}

const char* allocator_flag(Allocator allocator) {
  return allocator == Allocator::kGlibcDefault ? "default" : "retained";
}

void use_allocator(const std::string& flag) {
  if (flag != "default") rose::core::retain_freed_memory();
}

std::string with_allocator(Allocator allocator, const std::string& command) {
  // What retain_freed_memory() sets, in glibc's own variables.
  return allocator == Allocator::kRetained
             ? "MALLOC_MMAP_MAX_=0 MALLOC_TRIM_THRESHOLD_=2147483647 " + command
             : command;
}

void print_side_by_side_header(const char* first_column, int width) {
  std::printf("%-*s %8s %8s %8s %8s %7s %7s %7s %7s\n", width, first_column, "C++ s", "C++ dflt",
              "Py s", "Py ret", "ratio", "same", "C++ MB", "Py MB");
  std::printf("%-*s %8s %8s %8s %8s %7s %7s %7s %7s\n", width, "", "(tool)", "(glibc)", "(glibc)",
              "(tool)", "as run", "alloc", "", "");
}

void print_side_by_side_row(const std::string& first_column, int width, const SideBySide& row) {
  const auto seconds = [](const std::optional<Timing>& t) { return t ? t->seconds : NAN; };
  const auto megabytes = [](const std::optional<Timing>& t) { return t ? t->peak_mb : NAN; };
  std::printf(
      "%-*s %8s %8s %8s %8s %7s %7s %7s %7s\n", width, first_column.c_str(),
      format_number(seconds(row.cpp), "%.3f").c_str(),
      format_number(seconds(row.cpp_default), "%.3f").c_str(),
      format_number(seconds(row.python), "%.3f").c_str(),
      format_number(seconds(row.python_retained), "%.3f").c_str(),
      format_number(seconds(row.cpp) / seconds(row.python), "%.2f").c_str(),
      format_number(seconds(row.cpp) / seconds(row.python_retained), "%.2f").c_str(),
      format_number(megabytes(row.cpp), "%.0f").c_str(),
      // A row timed under one allocator only shows that run's peak.
      format_number(megabytes(row.python ? row.python : row.python_retained), "%.0f").c_str());
}

std::string format_number(double value, const char* pattern) {
  if (!std::isfinite(value)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

}  // namespace rose::bench
