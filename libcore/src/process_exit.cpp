#include "rose/core/process_exit.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace rose::core {

namespace {

std::atomic<bool>& abandoned() {
  static std::atomic<bool> flag{false};
  return flag;
}

}  // namespace

void note_abandoned_thread() { abandoned().store(true); }

bool has_abandoned_threads() { return abandoned().load(); }

int finish_process(int exit_code) {
  if (!has_abandoned_threads()) return exit_code;
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(exit_code);
}

}  // namespace rose::core
