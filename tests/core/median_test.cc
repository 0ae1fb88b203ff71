// The median the tools report: the middle value, the mean of the two middle ones of an even count.

#include "rose/core/median.h"

#include <gtest/gtest.h>

namespace rose::core {
namespace {

TEST(Median, OddAndEvenCountsAndNone) {
  EXPECT_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_EQ(median({7.0, 7.0, 1.0, 9.0}), 7.0);
  EXPECT_EQ(median({-1.0}), -1.0);
  EXPECT_FALSE(median({}));
}

}  // namespace
}  // namespace rose::core
