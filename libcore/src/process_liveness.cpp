#include "rose/core/process_liveness.h"

#include <signal.h>

#include <cerrno>

namespace rose::core {

bool process_exists(std::int64_t pid) {
  if (pid <= 0) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace rose::core
