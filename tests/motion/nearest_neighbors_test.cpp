#include "motion/nearest_neighbors.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

namespace asymov::motion {
namespace {

// Items on a circle space (angle wrap) to check that the index uses the space's metric.
TEST(MotionNearestNeighborIndex, AgreesWithBruteForceInAWrappingMetric) {
  const ConfigurationSpace space({JointSpec::angle("a"), JointSpec::real("z", 0, 1, 0.2)});
  std::vector<Config> points;
  Rng rng(3);
  NearestNeighborIndex index(space, [&](std::int32_t i) -> const Config& { return points[i]; });
  for (int n : {5, 40, 700}) {
    while (static_cast<int>(points.size()) < n) {
      points.push_back(space.sample(rng));
      index.add(static_cast<std::int32_t>(points.size() - 1));
    }
    EXPECT_EQ(index.size(), points.size());
    for (int t = 0; t < 30; ++t) {
      const Config q = space.sample(rng);
      std::vector<std::pair<double, std::int32_t>> all;
      for (std::size_t i = 0; i < points.size(); ++i)
        all.emplace_back(space.distance(q, points[i]), static_cast<std::int32_t>(i));
      std::sort(all.begin(), all.end());
      const auto hits = index.nearestK(q, 4);
      ASSERT_EQ(hits.size(), std::min<std::size_t>(4, points.size()));
      for (std::size_t k = 0; k < hits.size(); ++k) EXPECT_EQ(hits[k].item, all[k].second);
      const auto near = index.withinRadius(q, 0.5);
      std::size_t expected = 0;
      for (const auto& [d, i] : all) expected += d <= 0.5;
      EXPECT_EQ(near.size(), expected);
      for (std::size_t k = 1; k < near.size(); ++k) EXPECT_LE(near[k - 1].distance, near[k].distance);
    }
  }
}

TEST(MotionNearestNeighborIndex, EmptyIndexAndZeroK) {
  const ConfigurationSpace space({JointSpec::real("x", 0, 1)});
  std::vector<Config> points;
  NearestNeighborIndex index(space, [&](std::int32_t i) -> const Config& { return points[i]; });
  Config q(1);
  q << 0.5;
  EXPECT_TRUE(index.nearestK(q, 3).empty());
  EXPECT_TRUE(index.withinRadius(q, 1.0).empty());
  points.push_back(q);
  index.add(0);
  EXPECT_TRUE(index.nearestK(q, 0).empty());
  ASSERT_EQ(index.nearestK(q, 3).size(), 1u);
}

}  // namespace
}  // namespace asymov::motion
