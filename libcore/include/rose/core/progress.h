#pragma once

// Progress of a long job: a bar with rate and ETA when the stream is a terminal, otherwise
// "[i/N]" lines (about every 5% and at least every 10 seconds), so logs of batch jobs stay short.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <ostream>
#include <string>

namespace rose::core {

class Progress {
 public:
  // `stream` is normally std::cerr; `quiet` prints nothing at all. A resumed job starts at
  // `already_done`; its rate and ETA count only what this process does.
  Progress(std::string label, std::size_t total, std::ostream& stream, bool quiet = false,
           std::size_t already_done = 0);
  ~Progress();

  // Thread-safe.
  void advance(std::size_t count = 1);
  // Prints the final state once (also done by the destructor).
  void finish();
  // A short text shown after the rate from now on ("loss 0.53"). Thread-safe.
  void set_note(std::string note);

 private:
  void print(std::size_t done, bool final);

  std::string label_;
  std::size_t total_;
  std::ostream& stream_;
  bool quiet_;
  bool terminal_;
  std::atomic<std::size_t> done_{0};
  std::mutex print_mutex_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;  // guarded by print_mutex_
  std::size_t last_printed_ = 0;                      // guarded by print_mutex_
  std::size_t already_done_ = 0;
  std::string note_;       // guarded by print_mutex_
  bool finished_ = false;  // guarded by print_mutex_
};

}  // namespace rose::core
