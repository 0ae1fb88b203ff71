#pragma once

// The depth estimates `rose-synth run --depth PREDICTOR` keeps under OUT/.depth, one PFM per
// sample and estimate, so that a rerun does not estimate again. A cache file is an input like any
// other: read back only when it is the file written (the hash of its bytes is kept beside it,
// FILE.xxh3), of the pair's size, and holds disparities a pair of that width can have (unknown,
// or finite and at most the width in magnitude: networks estimate small negative ones). Anything
// else (edited, cut short, left by another program, poisoned with huge values) reads as absent, and
// the estimate is made again and replaces it.

#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>

namespace rose::translate {

// The estimate cached at `cache` for a pair of `size`, or none (see above). Never throws for a
// bad file: a cache is only ever a shortcut.
std::optional<cv::Mat1f> read_depth_cache(const std::filesystem::path& cache, const cv::Size& size);

// Writes `disparity` (NaN: unknown) to `cache` and its hash beside it, each atomically. Throws
// FileError naming the file it cannot write.
void write_depth_cache(const std::filesystem::path& cache, const cv::Mat1f& disparity);

}  // namespace rose::translate
