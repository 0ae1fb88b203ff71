#pragma once

// What each predictor takes by --param key=value: one table per predictor
// (rose/core/option_table.h), which the predictor reads and docs/benchmark.md lists. A key no row
// reads is refused, but for rose: and raft-stereo: on released .pth files, which take their
// network's configuration keys beside these (rose_config.h, raft_stereo_config.h).

#include <optional>
#include <string>

#include "rose/core/limits.h"
#include "rose/core/option_table.h"

namespace rose::eval {

// OpenCV's StereoSGBM.
struct SgbmParameters {
  int num_disparities = 192;  // --max-disp rounded up to 16 where it is given
  int block_size = 5;
  std::optional<int> p1, p2;  // none: 8·3·block_size², 32·3·block_size² (OpenCV's advice)
  int disp12_max_diff = 1;
  int pre_filter_cap = 63;
  int uniqueness_ratio = 10;
  int speckle_window = 100;
  int speckle_range = 2;
  std::string mode = "3way";

  int smoothness_p1() const { return p1.value_or(8 * 3 * block_size * block_size); }
  int smoothness_p2() const { return p2.value_or(32 * 3 * block_size * block_size); }
  // Throws core::UsageError naming the parameter: num_disparities not a multiple of 16, an even
  // block_size, p2 not above p1.
  void validate() const;
};
const core::OptionTable<SgbmParameters>& sgbm_parameter_options();

// dir:PATH, precomputed maps.
struct DirectoryParameters {
  double scale = 256.0;  // a 16-bit PNG's value / disparity
};
const core::OptionTable<DirectoryParameters>& directory_parameter_options();

// The keys of NetworkParameters that a suite's evaluation protocol sets for every network
// predictor it scores (evaluation_protocol.h), and reads back from a benchmark's record.
inline constexpr const char* kIterationsParameter = "iters";
inline constexpr const char* kPaddingParameter = "pad";

// The network predictors: rose:, raft-stereo: (and torchscript:, which takes threads only).
struct NetworkParameters {
  int iterations = core::kDefaultIterations;
  int threads = 0;      // LibTorch's intra-op threads; 0: every core
  int padding = 32;     // the pair is padded to a multiple of it, as the official code pads
  std::string variant;  // rose: only; empty keeps the file's (paper or released)

  // Throws core::UsageError: a padding that is not a multiple of 32 (the networks' stride).
  void validate() const;
};
const core::OptionTable<NetworkParameters>& raft_stereo_parameter_options();
const core::OptionTable<NetworkParameters>& rose_parameter_options();
const core::OptionTable<NetworkParameters>& torchscript_parameter_options();

}  // namespace rose::eval
