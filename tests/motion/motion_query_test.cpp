#include "motion/motion_query.hpp"

#include <gtest/gtest.h>

#include "disc_world.hpp"

namespace asymov::motion {
namespace {

using test::DiscChecker;
using test::xy;

constexpr double kResolution = 0.02;

QueryResult query(const test::DiscWorld& world, const Config& from, const Config& to, QueryOptions options,
                  StopCondition stop = StopCondition::timeLimit(5)) {
  auto space = world.space();
  Roadmap map(space);
  DiscChecker checker(world, 0.01);
  MotionValidator validator(*space, checker, kResolution);
  return solveQuery(map, validator, from, to, stop, options);
}

TEST(MotionSolveQuery, BothGrowersSolveTheNarrowPassage) {
  const test::DiscWorld world = test::narrowPassageWorld(1.2);
  for (GrowerKind kind : {GrowerKind::kVisibility, GrowerKind::kKNearest})
    for (SamplerKind sampler : {SamplerKind::kUniform, SamplerKind::kBridgeTest}) {
      QueryOptions o;
      o.grower = kind;
      o.sampler = sampler;
      o.seed = 3;
      const QueryResult r = query(world, xy(1, 2), xy(9, 8), o);
      ASSERT_TRUE(r.solved) << toString(kind) << ": " << r.failure;
      EXPECT_TRUE(test::independentlyFree(world, r.path, kResolution / 10));
      EXPECT_LE(r.pathLength, r.roadmapPathLength);
      EXPECT_EQ(r.path.front(), xy(1, 2));
      EXPECT_EQ(r.path.back(), xy(9, 8));
      EXPECT_EQ(r.growth.stopReason, "solved");
      EXPECT_GT(r.nodes, 2u);
    }
}

TEST(MotionSolveQuery, SameSeedSamePath) {
  const test::DiscWorld world = test::clutteredWorld();
  QueryOptions o;
  o.seed = 12;
  const QueryResult a = query(world, xy(0.5, 0.5), xy(9.5, 9.5), o);
  const QueryResult b = query(world, xy(0.5, 0.5), xy(9.5, 9.5), o);
  ASSERT_TRUE(a.solved && b.solved);
  EXPECT_EQ(a.path.waypoints(), b.path.waypoints());
  EXPECT_EQ(a.nodes, b.nodes);
}

TEST(MotionSolveQuery, FailuresSayWhy) {
  const test::DiscWorld closed = test::closedWallWorld();
  const QueryResult blocked = query(closed, xy(1, 5), xy(9, 5), {}, StopCondition::stepLimit(2000));
  EXPECT_FALSE(blocked.solved);
  EXPECT_NE(blocked.failure.find("step limit"), std::string::npos) << blocked.failure;
  EXPECT_NE(blocked.failure.find("different components"), std::string::npos) << blocked.failure;
  const QueryResult inWall = query(closed, xy(5, 5), xy(9, 5), {});
  EXPECT_FALSE(inWall.solved);
  EXPECT_EQ(inWall.failure, "start configuration rejected: in collision");
  const QueryResult outside = query(closed, xy(1, 5), xy(19, 5), {});
  EXPECT_FALSE(outside.solved);
  EXPECT_NE(outside.failure.find("goal configuration rejected: out of bounds"), std::string::npos) << outside.failure;
}

}  // namespace
}  // namespace asymov::motion
