#include "rose/core/freed_memory.h"

#include <unistd.h>  // environ (a GNU extension; g++ defines _GNU_SOURCE)

#include <climits>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace rose::core {

namespace {

bool allocator_tuned_by_environment() {
  for (char** entry = environ; entry && *entry; ++entry)
    if (std::strncmp(*entry, "GLIBC_TUNABLES=", 15) == 0 ||
        (std::strncmp(*entry, "MALLOC_", 7) == 0 && std::strstr(*entry, "_=") != nullptr))
      return true;
  return false;
}

}  // namespace

bool retain_freed_memory() {
#if defined(__GLIBC__)
  if (allocator_tuned_by_environment()) return false;
  return mallopt(M_MMAP_MAX, 0) == 1 && mallopt(M_TRIM_THRESHOLD, INT_MAX) == 1;
#else
  return false;
#endif
}

}  // namespace rose::core
