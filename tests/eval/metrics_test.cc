#include "rose/eval/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rose::eval {
namespace {

ErrorCounts uniform_error(std::int64_t pixels, double error) {
  ErrorCounts counts;
  counts.valid = pixels;
  counts.abs_error_sum = static_cast<double>(pixels) * error;
  for (std::size_t i = 0; i < kErrorThresholds.size(); ++i)
    counts.over[i] = error > kErrorThresholds[i] ? pixels : 0;
  counts.d1 = error > 3 ? pixels : 0;
  return counts;
}

TEST(Metrics, FromCounts) {
  const Metrics metrics = metrics_of(uniform_error(50, 2.5));
  EXPECT_DOUBLE_EQ(metrics.epe, 2.5);
  EXPECT_DOUBLE_EQ(metrics.value("bad2"), 100.0);
  EXPECT_DOUBLE_EQ(metrics.value("bad3"), 0.0);
  EXPECT_DOUBLE_EQ(metrics.value("d1"), 0.0);
  EXPECT_EQ(metrics.valid, 50);
  EXPECT_TRUE(std::isnan(metrics_of(ErrorCounts{}).epe));
  EXPECT_THROW(metrics.value("bad7"), std::out_of_range);
}

TEST(Metrics, TheTwoAggregationsDifferWhenImagesDifferInSize) {
  // A large image with small errors and a small image with large ones.
  const std::vector<ErrorCounts> images = {uniform_error(100, 1.0), uniform_error(10, 10.0)};
  const Metrics mean = aggregate(images, Aggregation::kImageMean);
  const Metrics weighted = aggregate(images, Aggregation::kPixelWeighted);
  EXPECT_DOUBLE_EQ(mean.epe, (1.0 + 10.0) / 2);
  EXPECT_DOUBLE_EQ(weighted.epe, (100.0 + 100.0) / 110);
  EXPECT_DOUBLE_EQ(mean.value("bad3"), 50.0);
  EXPECT_DOUBLE_EQ(weighted.value("bad3"), 100.0 * 10 / 110);
}

TEST(Metrics, AnImageWithoutScoredPixelsIsLeftOutOfTheImageMean) {
  const std::vector<ErrorCounts> images = {uniform_error(10, 2.0), ErrorCounts{}};
  EXPECT_DOUBLE_EQ(aggregate(images, Aggregation::kImageMean).epe, 2.0);
}

TEST(Metrics, DensityAggregatesBothWays) {
  const std::vector<Coverage> images = {{100, 50}, {10, 10}};
  EXPECT_DOUBLE_EQ(aggregate_density(images, Aggregation::kImageMean), 75.0);
  EXPECT_DOUBLE_EQ(aggregate_density(images, Aggregation::kPixelWeighted), 100.0 * 60 / 110);
}

}  // namespace
}  // namespace rose::eval
