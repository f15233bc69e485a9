#include "core/statistics.hpp"

#include <gtest/gtest.h>

namespace asymov {
namespace {

TEST(Statistics, MedianOfOddAndEvenCountsInAnyOrder) {
  EXPECT_EQ(median({}), 0.0);
  EXPECT_EQ(median({3.0}), 3.0);
  EXPECT_EQ(median({5.0, 1.0, 3.0}), 3.0);
  EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
}

TEST(Statistics, QuantilesInterpolateBetweenRanks) {
  const std::vector<double> v{40.0, 10.0, 30.0, 20.0, 50.0};
  EXPECT_EQ(quantile({}, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 10.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 20.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 30.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.6), 34.0);  // 40% of the way from rank 2 (30) to rank 3 (40)
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 50.0);
  EXPECT_DOUBLE_EQ(quantile({1.0, 2.0}, 0.5), median({1.0, 2.0}));
}

}  // namespace
}  // namespace asymov
