#include "rose/core/freed_memory.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

namespace rose::core {
namespace {

// Sanitizers replace malloc, and their mallopt() accepts nothing.
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer)
#define ROSE_SANITIZED_MALLOC 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define ROSE_SANITIZED_MALLOC 1
#endif
#if defined(__GLIBC__) && !defined(ROSE_SANITIZED_MALLOC)
constexpr bool kGlibcMalloc = true;
#else
constexpr bool kGlibcMalloc = false;
#endif

TEST(FreedMemory, AppliesWhenTheEnvironmentLeavesTheAllocatorAlone) {
  ::unsetenv("GLIBC_TUNABLES");
  EXPECT_EQ(retain_freed_memory(), kGlibcMalloc);
  // Large blocks are still served and reused after the change.
  for (int round = 0; round < 3; ++round) {
    std::vector<float> block(std::size_t{16} << 20, 1.0f);
    EXPECT_EQ(block.back(), 1.0f);
  }
}

TEST(FreedMemory, LeavesAnAllocatorTunedThroughTheEnvironment) {
  ASSERT_EQ(::setenv("MALLOC_TOP_PAD_", "131072", 1), 0);
  EXPECT_FALSE(retain_freed_memory());
  ::unsetenv("MALLOC_TOP_PAD_");
  ASSERT_EQ(::setenv("GLIBC_TUNABLES", "glibc.malloc.mmap_max=8", 1), 0);
  EXPECT_FALSE(retain_freed_memory());
  ::unsetenv("GLIBC_TUNABLES");
}

}  // namespace
}  // namespace rose::core
