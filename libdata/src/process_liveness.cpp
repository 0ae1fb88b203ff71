#include "rose/data/process_liveness.h"

#include <signal.h>

#include <cerrno>

namespace rose::data {

bool process_exists(std::int64_t pid) {
  if (pid <= 0) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace rose::data
