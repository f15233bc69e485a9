#include "motion/shortcut.hpp"

#include <gtest/gtest.h>

#include <array>

#include "disc_world.hpp"
#include "motion/graph_search.hpp"
#include "motion/visibility_prm.hpp"

namespace asymov::motion {
namespace {

using test::DiscChecker;
using test::DiscWorld;
using test::xy;

constexpr double kResolution = 0.02;
constexpr double kPadding = 0.01;

// A roadmap path from a visibility PRM (long and jagged: a good subject for shortcuts).
Path roadmapPath(const DiscWorld& world, std::uint64_t seed) {
  auto space = world.space();
  Roadmap map(space);
  DiscChecker checker(world, kPadding);
  MotionValidator validator(*space, checker, kResolution);
  VisibilityPrm prm(map, validator, nullptr, test::growerOptions(seed));
  const NodeId s = prm.addConfiguration(xy(0.5, 0.5)).node, g = prm.addConfiguration(xy(9.5, 9.5)).node;
  prm.grow(StopCondition::when([&] { return map.sameComponent(s, g); }, "solved") | StopCondition::stepLimit(100000));
  const std::array a{s}, b{g};
  auto p = shortestPath(map, a, b);
  return p ? p->toPath(map) : Path();
}

TEST(MotionShortcut, KeepsThePathValidAndNeverLonger) {
  for (const DiscWorld& world : {test::clutteredWorld(), test::narrowPassageWorld(1.2)})
    for (std::uint64_t seed : {1, 2, 3, 4}) {
      const Path original = roadmapPath(world, seed);
      ASSERT_FALSE(original.empty()) << seed;
      ASSERT_TRUE(test::independentlyFree(world, original, kResolution / 10));
      auto space = world.space();
      DiscChecker checker(world, kPadding);
      MotionValidator validator(*space, checker, kResolution);
      Rng rng(seed);
      ShortcutStats stats;
      const Path shorter = shortcutPath(original, validator, rng, {}, {}, &stats);
      EXPECT_EQ(shorter.front(), original.front());
      EXPECT_EQ(shorter.back(), original.back());
      EXPECT_LE(shorter.length(*space), original.length(*space));
      EXPECT_DOUBLE_EQ(stats.lengthAfter, shorter.length(*space));
      EXPECT_DOUBLE_EQ(stats.lengthBefore, original.length(*space));
      EXPECT_TRUE(test::independentlyFree(world, shorter, kResolution / 10)) << seed;
      EXPECT_GT(stats.stateChecks, 0u);
    }
}

TEST(MotionShortcut, StraightensAnObviousDetour) {
  const DiscWorld world;  // empty room
  auto space = world.space();
  DiscChecker checker(world, kPadding);
  MotionValidator validator(*space, checker, kResolution);
  Rng rng(1);
  const Path zigzag({xy(1, 1), xy(5, 9), xy(9, 1), xy(9, 9)});
  ShortcutStats stats;
  const Path out = shortcutPath(zigzag, validator, rng, {}, {}, &stats);
  EXPECT_NEAR(out.length(*space), std::hypot(8, 8), 1e-6);
  EXPECT_EQ(out.size(), 2u);
  EXPECT_GT(stats.accepted, 0u);
}

TEST(MotionShortcut, SameSeedSameResultAndBoundedByStop) {
  const DiscWorld world = test::clutteredWorld();
  const Path original = roadmapPath(world, 5);
  auto space = world.space();
  DiscChecker checker(world, kPadding);
  MotionValidator validator(*space, checker, kResolution);
  Rng r1(77), r2(77);
  const ShortcutOptions noDrop{.attempts = 50, .dropWaypoints = false};
  EXPECT_EQ(shortcutPath(original, validator, r1, noDrop).waypoints(),
            shortcutPath(original, validator, r2, noDrop).waypoints());
  Rng r3(1);
  ShortcutStats stats;
  shortcutPath(original, validator, r3, {}, StopCondition::stepLimit(3), &stats);
  EXPECT_LE(stats.attempts, 3u);
}

TEST(MotionShortcut, TrivialPathsComeBackUnchanged) {
  const DiscWorld world;
  auto space = world.space();
  DiscChecker checker(world, kPadding);
  MotionValidator validator(*space, checker, kResolution);
  Rng rng(1);
  const Path one({xy(1, 1)}), two({xy(1, 1), xy(2, 2)});
  EXPECT_EQ(shortcutPath(one, validator, rng).waypoints(), one.waypoints());
  EXPECT_EQ(shortcutPath(two, validator, rng).waypoints(), two.waypoints());
}

}  // namespace
}  // namespace asymov::motion
