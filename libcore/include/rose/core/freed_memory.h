#pragma once

// How the process's allocator treats large freed blocks. Networks and image pipelines allocate
// and free buffers of tens of megabytes many times per second. By default glibc maps each of
// them from the kernel and unmaps it when freed, so every reuse starts with page faults that
// zero the memory again; on the virtual machines measured here that was more than half of a
// RAFT-Stereo forward (bench/model_forward prints the difference). Keeping freed blocks in the
// heap makes the next allocation of that size free of faults, at the price of a resident size
// that stays at its high-water mark until the process ends: the right trade for batch tools.

namespace rose::core {

// Serves every allocation from the heap and never returns freed memory to the kernel (glibc's
// M_MMAP_MAX = 0 and a 2 GiB M_TRIM_THRESHOLD). Call it first thing in main(). Does nothing,
// and returns false, when the user has tuned the allocator through the environment
// (GLIBC_TUNABLES or any MALLOC_*_ variable) or when the C library is not glibc.
bool retain_freed_memory();

}  // namespace rose::core
