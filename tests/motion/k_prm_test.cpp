#include "motion/k_prm.hpp"

#include <gtest/gtest.h>

#include <array>

#include "disc_world.hpp"
#include "motion/graph_search.hpp"

namespace asymov::motion {
namespace {

using test::DiscChecker;
using test::DiscWorld;
using test::xy;

constexpr double kResolution = 0.02;
constexpr double kPadding = 0.01;

struct Built {
  std::unique_ptr<Roadmap> map;
  NodeId start, goal;
  GrowthStats stats;
  std::optional<RoadmapPath> path;
};

Built build(const DiscWorld& world, std::uint64_t seed, StopCondition extra, KNearestOptions knn = {}) {
  auto space = world.space();
  Built b;
  b.map = std::make_unique<Roadmap>(space);
  DiscChecker checker(world, kPadding);
  MotionValidator validator(*space, checker, kResolution);
  KNearestPrm prm(*b.map, validator, nullptr, test::growerOptions(seed), knn);
  b.start = prm.addConfiguration(xy(1, 5)).node;
  b.goal = prm.addConfiguration(xy(9, 5)).node;
  Roadmap& map = *b.map;
  const NodeId s = b.start, g = b.goal;
  b.stats = prm.grow(StopCondition::when([&] { return map.sameComponent(s, g); }, "solved") | extra);
  const std::array from{s}, to{g};
  b.path = shortestPath(map, from, to);
  return b;
}

TEST(MotionKNearestPrm, SolvesANarrowPassageAndTheClutteredRoom) {
  for (const DiscWorld& world : {test::narrowPassageWorld(1.2), test::clutteredWorld()})
    for (std::uint64_t seed : {1, 2, 3}) {
      Built b = build(world, seed, StopCondition::stepLimit(100000));
      ASSERT_TRUE(b.path) << seed;
      const Path path = b.path->toPath(*b.map);
      EXPECT_TRUE(test::independentlyFree(world, path, kResolution / 10)) << seed;
      EXPECT_EQ(path.front(), xy(1, 5));
      EXPECT_EQ(path.back(), xy(9, 5));
    }
}

TEST(MotionKNearestPrm, EveryNodeTriesItsKNearest) {
  const DiscWorld world;  // empty room: every local path is free
  KNearestOptions knn;
  knn.k = 5;
  Built b = build(world, 4, StopCondition::stepLimit(200), knn);
  // The first connection already solves the query in an empty room; grow on regardless.
  auto space = world.space();
  DiscChecker checker(world, kPadding);
  MotionValidator validator(*space, checker, kResolution);
  KNearestPrm prm(*b.map, validator, nullptr, test::growerOptions(4), knn);
  const std::size_t before = b.map->edgeCount();
  // Each new node tries min(k, nodes so far) neighbours.
  std::uint64_t expected = 0;
  for (std::size_t i = 0; i < 200; ++i) expected += std::min<std::size_t>(5, b.map->nodeCount() + i);
  const GrowthStats s = prm.grow(StopCondition::stepLimit(200));
  EXPECT_EQ(s.nodesAdded, 200u);
  EXPECT_EQ(s.connectionAttempts, expected);
  EXPECT_EQ(s.edgesAdded, b.map->edgeCount() - before);
  EXPECT_EQ(b.map->componentCount(), 1u);
  EXPECT_DOUBLE_EQ(s.samplingSuccessRate(), 1.0);
}

TEST(MotionKNearestPrm, ConnectingOnlyAcrossComponentsMakesATree) {
  const DiscWorld world;
  KNearestOptions knn;
  knn.connectWithinComponent = false;
  auto space = world.space();
  Roadmap map(space);
  DiscChecker checker(world, kPadding);
  MotionValidator validator(*space, checker, kResolution);
  KNearestPrm prm(map, validator, nullptr, test::growerOptions(2), knn);
  prm.grow(StopCondition::stepLimit(300));
  EXPECT_EQ(map.componentCount(), 1u);
  EXPECT_EQ(map.edgeCount(), map.nodeCount() - 1);
}

TEST(MotionKNearestPrm, MaxConnectionDistanceLimitsEdges) {
  const DiscWorld world;
  auto space = world.space();
  Roadmap map(space);
  DiscChecker checker(world, kPadding);
  MotionValidator validator(*space, checker, kResolution);
  KNearestPrm prm(map, validator, nullptr, test::growerOptions(2, 0.5));
  prm.grow(StopCondition::stepLimit(300));
  for (std::size_t i = 0; i < map.edgeCount(); ++i) EXPECT_LE(map.edge(EdgeId(static_cast<std::int32_t>(i))).cost, 0.5);
  EXPECT_GT(map.edgeCount(), 0u);
}

TEST(MotionKNearestPrm, SameSeedSameRoadmap) {
  const DiscWorld world = test::clutteredWorld();
  Built a = build(world, 9, StopCondition::stepLimit(500));
  Built b = build(world, 9, StopCondition::stepLimit(500));
  ASSERT_EQ(a.map->nodeCount(), b.map->nodeCount());
  ASSERT_EQ(a.map->edgeCount(), b.map->edgeCount());
  for (std::size_t i = 0; i < a.map->nodeCount(); ++i)
    EXPECT_EQ(a.map->config(NodeId(static_cast<std::int32_t>(i))), b.map->config(NodeId(static_cast<std::int32_t>(i))));
  ASSERT_TRUE(a.path && b.path);
  EXPECT_EQ(a.path->nodes, b.path->nodes);
}

}  // namespace
}  // namespace asymov::motion
