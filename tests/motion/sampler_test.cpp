#include "motion/sampler.hpp"

#include <gtest/gtest.h>

#include "disc_world.hpp"

namespace asymov::motion {
namespace {

using test::DiscChecker;

TEST(MotionUniformSampler, CoversTheSpace) {
  const test::DiscWorld world;
  auto space = world.space();
  UniformSampler sampler(*space);
  Rng rng(1);
  Config q;
  double minX = 1e9, maxX = -1e9;
  for (int i = 0; i < 2000; ++i) {
    ASSERT_TRUE(sampler.sample(rng, q));
    ASSERT_TRUE(space->satisfiesBounds(q));
    minX = std::min(minX, q[0]);
    maxX = std::max(maxX, q[0]);
  }
  EXPECT_LT(minX, 0.4);
  EXPECT_GT(maxX, 9.6);
}

TEST(MotionBridgeTestSampler, ConcentratesFreeSamplesInTheNarrowPassage) {
  const test::DiscWorld world = test::narrowPassageWorld(1.2);
  auto space = world.space();
  DiscChecker checker(world, 0.01);
  MotionValidator validator(*space, checker, 0.02);
  // Bridges only, no uniform share.
  BridgeTestSampler bridge(*space, validator, 0.3, 0.0);
  UniformSampler uniform(*space);
  auto inPassage = [](const Config& q) { return std::abs(q[0] - 5.0) < 0.25 && std::abs(q[1] - 5.0) < 0.3; };
  Rng r1(2), r2(2);
  Config q;
  int bridgeFree = 0, bridgeIn = 0, uniformFree = 0, uniformIn = 0;
  for (int i = 0; i < 200000; ++i) {
    if (bridge.sample(r1, q) && checker.isValid(q)) {
      ++bridgeFree;
      bridgeIn += inPassage(q);
    }
    if (uniform.sample(r2, q) && checker.isValid(q)) {
      ++uniformFree;
      uniformIn += inPassage(q);
    }
  }
  ASSERT_GT(bridgeFree, 0);
  const double bridgeShare = double(bridgeIn) / bridgeFree, uniformShare = double(uniformIn) / uniformFree;
  EXPECT_GT(bridgeShare, 20 * uniformShare) << bridgeShare << " vs " << uniformShare;
  EXPECT_GT(validator.stateChecks(), 0u);
}

TEST(MotionBridgeTestSampler, RejectsBadParameters) {
  const test::DiscWorld world;
  auto space = world.space();
  DiscChecker checker(world, 0.0);
  MotionValidator validator(*space, checker, 0.02);
  EXPECT_THROW(BridgeTestSampler(*space, validator, 0.0), std::invalid_argument);
  EXPECT_THROW(BridgeTestSampler(*space, validator, 0.1, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace asymov::motion
