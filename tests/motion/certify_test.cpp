#include "motion/certify.hpp"

#include <gtest/gtest.h>

#include "disc_world.hpp"
#include "motion/motion_query.hpp"

namespace asymov::motion {
namespace {

using test::DiscChecker;
using test::DiscClearance;
using test::xy;

CertifierOptions translating() {
  CertifierOptions o;
  o.displacementBound = 1.0;  // a translating disc moves exactly as far as the metric says
  return o;
}

TEST(MotionCertifier, OpenSpaceIsCheapAndObstaclesAreRefused) {
  const test::DiscWorld world = test::clutteredWorld();
  auto space = world.space();
  DiscClearance clearance(world);
  SegmentCertifier certifier(*space, clearance, translating());
  // Along the bottom wall, 0.25 m of clearance everywhere.
  EXPECT_TRUE(certifier.certify(xy(0.5, 1.5), xy(4.5, 1.5)));
  EXPECT_LT(certifier.queries(), 40u);
  // Through the box {2, 2, 3, 6}.
  EXPECT_FALSE(certifier.certify(xy(1, 4), xy(4, 4)));
  // An end in collision.
  EXPECT_FALSE(certifier.certify(xy(2.5, 4), xy(0.5, 0.5)));
  // A single configuration: its clearance against the minimum.
  EXPECT_TRUE(certifier.certify(xy(0.5, 0.5), xy(0.5, 0.5)));
  EXPECT_FALSE(certifier.certify(xy(0.25, 0.5), xy(0.25, 0.5)));  // touching the wall
}

TEST(MotionCertifier, CatchesTheCornerCutThatDiscretisedCheckingMisses) {
  const test::DiscWorld world = test::clutteredWorld();
  auto space = world.space();
  // Box {2, 2, 3, 6}: cut its corner (3, 6) by 0.1 mm along a segment whose closest point lies
  // half-way between two checked points (steps of L / 142 = 0.0199 m).
  const Eigen::Vector2d dir(1 / std::sqrt(2.0), -1 / std::sqrt(2.0));
  const Eigen::Vector2d closest =
      Eigen::Vector2d(3, 6) + (world.radius - 0.0001) * Eigen::Vector2d(1, 1) / std::sqrt(2.0);
  const double half = std::sqrt(2.0), step = 2 * half / 142;
  const Eigen::Vector2d pa = closest - (half + step / 2) * dir, pb = closest + (half - step / 2) * dir;
  const Config a = xy(pa.x(), pa.y()), b = xy(pb.x(), pb.y());
  ASSERT_FALSE(world.free(closest.x(), closest.y()));
  DiscChecker exact(world, 0.0);
  MotionValidator validator(*space, exact, 0.02);
  EXPECT_TRUE(validator.checkMotion(a, b));  // every checked point is free...
  DiscClearance clearance(world);
  SegmentCertifier certifier(*space, clearance, translating());
  EXPECT_FALSE(certifier.certify(a, b));  // ...but the segment is not
  // 5 mm away instead: certified.
  const double e = (world.radius + 0.005) / std::sqrt(2.0);
  EXPECT_TRUE(certifier.certify(xy(3 + e - 1, 6 + e + 1), xy(3 + e + 1, 6 + e - 1)));
}

TEST(MotionCertifier, QueryLimitAndBadOptions) {
  const test::DiscWorld world = test::clutteredWorld();
  auto space = world.space();
  DiscClearance clearance(world);
  CertifierOptions o = translating();
  o.maxQueriesPerSegment = 3;
  SegmentCertifier stingy(*space, clearance, o);
  // Needs more than three queries near the box: given up, not certified.
  EXPECT_FALSE(stingy.certify(xy(1.7, 1.5), xy(1.7, 6.5)));
  SegmentCertifier generous(*space, clearance, translating());
  EXPECT_TRUE(generous.certify(xy(1.7, 1.5), xy(1.7, 6.5)));
  CertifierOptions bad = translating();
  bad.displacementBound = 0.0;
  EXPECT_THROW(SegmentCertifier(*space, clearance, bad), std::invalid_argument);
  bad = translating();
  bad.minClearance = 0.0;
  EXPECT_THROW(SegmentCertifier(*space, clearance, bad), std::invalid_argument);
}

TEST(MotionCertifier, CertifiedQueriesNeedNoPadding) {
  // Plan with the exact checker (no padding): certification alone makes the roadmap and the
  // shortcuts survive a ten times finer independent re-check.
  for (const test::DiscWorld& world : {test::clutteredWorld(), test::narrowPassageWorld(1.2)})
    for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
      auto space = world.space();
      Roadmap map(space);
      DiscChecker exact(world, 0.0);
      MotionValidator validator(*space, exact, 0.02);
      DiscClearance clearance(world);
      SegmentCertifier certifier(*space, clearance, translating());
      QueryOptions options;
      options.seed = seed;
      options.certifier = &certifier;
      const QueryResult r =
          solveQuery(map, validator, xy(0.5, 0.5), xy(9.5, 9.5), StopCondition::timeLimit(5), options);
      ASSERT_TRUE(r.solved) << r.failure;
      EXPECT_TRUE(certifier.certify(r.path));
      EXPECT_TRUE(test::independentlyFree(world, r.path, 0.002)) << seed;
      // Every edge the grower made is certified.
      for (std::size_t i = 0; i < map.edgeCount(); ++i) {
        const RoadmapEdge& e = map.edge(EdgeId(static_cast<std::int32_t>(i)));
        EXPECT_TRUE(certifier.certify(map.config(e.a), map.config(e.b)));
      }
      EXPECT_GT(r.growth.clearanceQueries, 0u);
    }
}

TEST(MotionCertifier, QueryFromAConfigurationTooCloseToCertify) {
  const test::DiscWorld world = test::clutteredWorld();
  auto space = world.space();
  Roadmap map(space);
  DiscChecker exact(world, 0.0);
  MotionValidator validator(*space, exact, 0.02);
  DiscClearance clearance(world);
  SegmentCertifier certifier(*space, clearance, translating());
  QueryOptions options;
  options.certifier = &certifier;
  // 0.05 mm from the box {2, 2, 3, 6}: free, but closer than the 0.1 mm minimum.
  const QueryResult r = solveQuery(map, validator, xy(1.74995, 4), xy(9.5, 9.5), StopCondition::timeLimit(1), options);
  EXPECT_FALSE(r.solved);
  EXPECT_NE(r.failure.find("closer than"), std::string::npos) << r.failure;
}

}  // namespace
}  // namespace asymov::motion
