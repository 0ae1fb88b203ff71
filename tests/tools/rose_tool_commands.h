#pragma once

// The command lines of the rose-synth and rose-bench tests: each tool, as the build made it, with
// its arguments.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "test_support.h"

namespace rose::testing {

// Each where its test target names the executable.
#ifdef ROSE_SYNTH_EXECUTABLE
inline std::string synth(const std::string& arguments) {
  return std::string(ROSE_SYNTH_EXECUTABLE) + " " + arguments;
}

// The built-in sample (`frames` frames of `size`, "WxH") rendered into `sample` and indexed as
// kitti2015 into `db`: where most tool tests start. Call it under ASSERT_NO_FATAL_FAILURE.
inline void make_indexed_sample(const std::filesystem::path& sample,
                                const std::filesystem::path& db, int frames,
                                const std::string& size) {
  const CommandResult made = run_command(synth("sample --out " + sample.string() + " --frames " +
                                               std::to_string(frames) + " --size " + size));
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const CommandResult indexed = run_command(synth(
      "index --quiet --db " + db.string() + " --dataset kitti2015 --root " + sample.string()));
  ASSERT_EQ(indexed.exit_code, 0) << indexed.err;
}
#endif

#ifdef ROSE_BENCH_EXECUTABLE
inline std::string bench(const std::string& arguments) {
  return std::string(ROSE_BENCH_EXECUTABLE) + " " + arguments;
}
#endif

}  // namespace rose::testing
