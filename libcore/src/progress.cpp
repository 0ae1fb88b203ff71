#include "rose/core/progress.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace rose::core {

namespace {

std::string format_duration(double seconds) {
  const long total = static_cast<long>(seconds + 0.5);
  char text[32];
  if (total >= 3600)
    std::snprintf(text, sizeof text, "%ldh%02ldm", total / 3600, (total / 60) % 60);
  else
    std::snprintf(text, sizeof text, "%ldm%02lds", total / 60, total % 60);
  return text;
}

}  // namespace

Progress::Progress(std::string label, std::size_t total, std::ostream& stream, bool quiet,
                   std::size_t already_done)
    : label_(std::move(label)),
      total_(total),
      stream_(stream),
      quiet_(quiet),
      terminal_(&stream == &std::cerr && ::isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_),
      last_printed_(already_done),
      already_done_(already_done) {
  done_ = already_done;
}

void Progress::set_note(std::string note) {
  std::lock_guard lock(print_mutex_);
  note_ = std::move(note);
}

Progress::~Progress() { finish(); }

void Progress::advance(std::size_t count) {
  const std::size_t done = done_ += count;
  if (quiet_ || done >= total_) return;  // finish() prints the final line
  // Only the thread that holds the lock reads or writes the last print's time and count; the
  // others go on without waiting.
  std::unique_lock lock(print_mutex_, std::try_to_lock);
  if (!lock.owns_lock() || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since_print = std::chrono::duration<double>(now - last_print_).count();
  const std::size_t step =
      terminal_ ? std::max<std::size_t>(1, total_ / 200) : std::max<std::size_t>(1, total_ / 20);
  if (done - std::min(done, last_printed_) < step && since_print < (terminal_ ? 0.2 : 10.0)) return;
  print(done, false);
}

void Progress::finish() {
  std::lock_guard lock(print_mutex_);
  if (finished_ || quiet_) {
    finished_ = true;
    return;
  }
  finished_ = true;
  print(done_, true);
}

void Progress::print(std::size_t done, bool final) {
  const auto now = std::chrono::steady_clock::now();
  last_print_ = now;
  last_printed_ = done;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::size_t done_here = done - std::min(done, already_done_);
  const double rate = elapsed > 0 ? static_cast<double>(done_here) / elapsed : 0.0;
  const double eta = rate > 0 && total_ > done ? static_cast<double>(total_ - done) / rate : 0.0;
  char timing[96];
  std::snprintf(timing, sizeof timing, "%.1f/s, %s %s", rate, final ? "took" : "ETA",
                format_duration(final ? elapsed : eta).c_str());
  const std::string tail = note_.empty() ? std::string(timing) : std::string(timing) + ", " + note_;
  if (terminal_) {
    const int width = 30;
    const int filled = total_ ? static_cast<int>(width * done / total_) : width;
    stream_ << '\r' << label_ << " [" << std::string(filled, '#')
            << std::string(width - filled, '.') << "] " << done << '/' << total_ << ' ' << tail
            << (final ? "\n" : "") << std::flush;
  } else {
    stream_ << label_ << " [" << done << '/' << total_ << "] " << tail << '\n' << std::flush;
  }
}

}  // namespace rose::core
