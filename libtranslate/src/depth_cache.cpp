#include "rose/translate/depth_cache.h"

#include <cmath>
#include <fstream>
#include <string>

#include "rose/core/atomic_file.h"
#include "rose/core/error.h"
#include "rose/core/hashing.h"
#include "rose/core/regular_file.h"
#include "rose/data/disparity_io.h"

namespace rose::translate {

namespace fs = std::filesystem;

namespace {

fs::path hash_path(const fs::path& cache) { return cache.string() + ".xxh3"; }

// 16 hex digits and a newline; anything much longer is not a hash this toolkit wrote.
constexpr std::uint64_t kLargestHashFile = 64;

// Networks estimate slightly negative disparities at times; none is larger than the image.
bool holds_possible_disparities(const cv::Mat1f& disparity, int width) {
  for (int y = 0; y < disparity.rows; ++y)
    for (const float* value = disparity[y]; value != disparity[y] + disparity.cols; ++value)
      if (!std::isnan(*value) && !(std::abs(*value) <= static_cast<float>(width))) return false;
  return true;
}

}  // namespace

std::optional<cv::Mat1f> read_depth_cache(const fs::path& cache, const cv::Size& size) {
  try {
    std::error_code ec;
    if (!fs::is_regular_file(cache, ec) || !fs::is_regular_file(hash_path(cache), ec) ||
        core::regular_file_size(hash_path(cache)) > kLargestHashFile)
      return std::nullopt;
    std::ifstream in(hash_path(cache));
    std::string recorded;
    in >> recorded;
    if (recorded != core::hash_to_hex(core::hash_file(cache))) return std::nullopt;
    cv::Mat1f cached = data::read_disparity(cache);
    if (cached.size() != size || !holds_possible_disparities(cached, size.width))
      return std::nullopt;
    return cached;
  } catch (const core::FileError&) {
    return std::nullopt;
  }
}

void write_depth_cache(const fs::path& cache, const cv::Mat1f& disparity) {
  data::write_disparity(cache, disparity);
  core::write_file_atomically(hash_path(cache), core::hash_to_hex(core::hash_file(cache)) + "\n");
}

}  // namespace rose::translate
