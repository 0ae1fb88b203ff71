// The depth cache of rose-synth run --depth: what is written reads back (small negative values of a
// network's estimate included); a file edited, cut, of another size or poisoned with values no
// pair of that width can have reads as absent.

#include "rose/translate/depth_cache.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rose/core/hashing.h"
#include "rose/data/disparity_io.h"
#include "test_support.h"

namespace rose::translate {
namespace {

namespace fs = std::filesystem;

cv::Mat1f estimate() {
  cv::Mat1f map(6, 20);
  for (int y = 0; y < map.rows; ++y)
    for (int x = 0; x < map.cols; ++x) map(y, x) = 0.75f * static_cast<float>(x) - 0.5f;
  map(2, 3) = std::nanf("");
  return map;
}

bool same(const cv::Mat1f& a, const cv::Mat1f& b) {
  if (a.size() != b.size()) return false;
  for (int y = 0; y < a.rows; ++y)
    for (int x = 0; x < a.cols; ++x)
      if (!(a(y, x) == b(y, x) || (std::isnan(a(y, x)) && std::isnan(b(y, x))))) return false;
  return true;
}

TEST(DepthCache, WhatIsWrittenReadsBackAndNothingElse) {
  testing::TemporaryFolder folder;
  const fs::path cache = folder / ".depth/s/d/left.png.0.pfm";
  fs::create_directories(cache.parent_path());
  write_depth_cache(cache, estimate());
  const auto read = read_depth_cache(cache, {20, 6});
  ASSERT_TRUE(read);
  EXPECT_TRUE(same(*read, estimate()));
  EXPECT_FALSE(read_depth_cache(cache, {21, 6}));  // another pair's size
  EXPECT_FALSE(read_depth_cache(folder / "absent.pfm", {20, 6}));

  // A map with its hash made to match, but values no 20-pixel-wide pair can have.
  cv::Mat1f poisoned = estimate();
  poisoned(1, 1) = 1e30f;
  data::write_disparity(cache, poisoned);
  testing::write_text(cache.string() + ".xxh3", core::hash_to_hex(core::hash_file(cache)) + "\n");
  EXPECT_FALSE(read_depth_cache(cache, {20, 6}));
  poisoned(1, 1) = -25.0f;
  data::write_disparity(cache, poisoned);
  testing::write_text(cache.string() + ".xxh3", core::hash_to_hex(core::hash_file(cache)) + "\n");
  EXPECT_FALSE(read_depth_cache(cache, {20, 6}));

  // The file edited or cut after it was written, or its hash gone.
  write_depth_cache(cache, estimate());
  const std::string bytes = testing::read_bytes(cache);
  testing::write_bytes(cache, bytes.substr(0, bytes.size() - 8));
  EXPECT_FALSE(read_depth_cache(cache, {20, 6}));
  write_depth_cache(cache, estimate());
  fs::remove(cache.string() + ".xxh3");
  EXPECT_FALSE(read_depth_cache(cache, {20, 6}));
  testing::write_text(cache.string() + ".xxh3", std::string(100, 'f'));
  EXPECT_FALSE(read_depth_cache(cache, {20, 6}));
}

}  // namespace
}  // namespace rose::translate
