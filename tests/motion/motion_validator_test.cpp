#include "motion/motion_validator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "disc_world.hpp"

namespace asymov::motion {
namespace {

using test::xy;

TEST(MotionBisectionOrder, IsAPermutationOfTheInteriorMidpointFirst) {
  for (int n : {2, 3, 7, 8, 16, 33}) {
    const std::vector<int> order = bisectionOrder(n);
    ASSERT_EQ(order.size(), static_cast<std::size_t>(n - 1)) << n;
    EXPECT_EQ(order.front(), n / 2);
    std::set<int> seen(order.begin(), order.end());
    EXPECT_EQ(seen.size(), order.size());
    EXPECT_EQ(*seen.begin(), 1);
    EXPECT_EQ(*seen.rbegin(), n - 1);
  }
  EXPECT_TRUE(bisectionOrder(1).empty());
  EXPECT_EQ(bisectionOrder(4), (std::vector<int>{2, 1, 3}));
}

struct Fixture {
  ConfigurationSpace space{{JointSpec::real("x", 0, 10), JointSpec::real("y", 0, 10)}};
};

TEST(MotionValidator, ResolutionIsAbsoluteInMetricUnits) {
  Fixture f;
  long calls = 0;
  FunctionChecker free([&](const Config&) {
    ++calls;
    return true;
  });
  MotionValidator v(f.space, free, 0.1);
  EXPECT_EQ(v.stepCount(xy(0, 0), xy(1, 0)), 10);
  EXPECT_TRUE(v.checkMotion(xy(0, 0), xy(1, 0)));
  EXPECT_EQ(calls, 9);  // interior points only
  EXPECT_EQ(v.stateChecks(), 9u);
  // Same resolution in a bigger move: more checks (not a fraction of the extent).
  EXPECT_TRUE(v.checkMotion(xy(0, 0), xy(3, 4)));
  EXPECT_EQ(calls, 9 + 49);
  // Shorter than one step: nothing to check.
  EXPECT_TRUE(v.checkMotion(xy(0, 0), xy(0.05, 0)));
  EXPECT_EQ(calls, 58);
  EXPECT_EQ(v.motionChecks(), 3u);
}

TEST(MotionValidator, MidpointFirstGivesEarlyExit) {
  Fixture f;
  long calls = 0;
  // A thin wall at x = 5 (the segment's midpoint).
  FunctionChecker wall([&](const Config& q) {
    ++calls;
    return std::abs(q[0] - 5.0) > 0.01;
  });
  MotionValidator v(f.space, wall, 0.01);
  EXPECT_FALSE(v.checkMotion(xy(0, 1), xy(10, 1)));
  EXPECT_EQ(calls, 1);
}

TEST(MotionValidator, FindsAThinWallAnywhereOnTheSegment) {
  Fixture f;
  for (double wx : {0.37, 2.5, 7.77, 9.91}) {
    FunctionChecker wall([&](const Config& q) { return std::abs(q[0] - wx) > 0.012; });
    MotionValidator v(f.space, wall, 0.02);
    EXPECT_FALSE(v.checkMotion(xy(0, 1), xy(10, 1))) << wx;
    EXPECT_TRUE(v.checkMotion(xy(wx + 0.02, 1), xy(10, 1))) << wx;
  }
}

TEST(MotionValidator, ChecksAgainstAnotherCheckerAtTheSameResolution) {
  Fixture f;
  FunctionChecker free([](const Config&) { return true; });
  FunctionChecker blocked([](const Config& q) { return q[1] < 5.0; });
  MotionValidator v(f.space, free, 0.1);
  EXPECT_TRUE(v.checkMotion(xy(1, 1), xy(1, 9)));
  EXPECT_FALSE(v.checkMotionWith(blocked, xy(1, 1), xy(1, 9)));
}

TEST(MotionValidator, RejectsNonPositiveResolution) {
  Fixture f;
  FunctionChecker free([](const Config&) { return true; });
  EXPECT_THROW(MotionValidator(f.space, free, 0.0), std::invalid_argument);
  EXPECT_THROW(MotionValidator(f.space, free, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace asymov::motion
