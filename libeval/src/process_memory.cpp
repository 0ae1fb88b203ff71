#include "process_memory.h"

#include <fstream>
#include <sstream>
#include <string>

namespace rose::eval {

void reset_peak_resident_memory() {
  // "5" resets VmHWM to the current resident size (Linux 4.0+); harmless where unsupported.
  std::ofstream clear_refs("/proc/self/clear_refs");
  if (clear_refs) clear_refs << "5";
}

std::int64_t peak_resident_memory_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) != 0) continue;
    std::istringstream fields(line.substr(6));
    std::int64_t kilobytes = 0;
    fields >> kilobytes;
    return kilobytes * 1024;
  }
  return 0;
}

}  // namespace rose::eval
