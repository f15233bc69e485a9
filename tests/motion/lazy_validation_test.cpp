#include "motion/lazy_validation.hpp"

#include <gtest/gtest.h>

#include <array>

#include "disc_world.hpp"

namespace asymov::motion {
namespace {

using test::xy;

// A movable disc obstacle of radius 0.5 at (cx, cy), counting its checks.
class DiscObstacle final : public ValidityChecker {
 public:
  DiscObstacle(double cx, double cy) : cx_(cx), cy_(cy) {}
  bool isValid(const Config& q) override {
    ++calls;
    return std::hypot(q[0] - cx_, q[1] - cy_) > 0.5;
  }
  long calls = 0;

 private:
  double cx_, cy_;
};

// A ring of 8 nodes around (5, 5), radius 3, plus a chord through the middle.
struct Ring {
  Roadmap map{std::make_shared<const ConfigurationSpace>(
      std::vector<JointSpec>{JointSpec::real("x", 0, 10), JointSpec::real("y", 0, 10)})};
  std::vector<NodeId> n;
  Ring() {
    for (int i = 0; i < 8; ++i) {
      const double a = i * std::numbers::pi / 4;
      n.push_back(map.addNode(xy(5 + 3 * std::cos(a), 5 + 3 * std::sin(a))));
    }
    for (int i = 0; i < 8; ++i) map.addEdge(n[i], n[(i + 1) % 8]);
  }
};

TEST(MotionLazyValidator, CachesVerdictsPerEdgeAndObstacle) {
  Ring r;
  DiscObstacle far(0.5, 9.5);
  LazyValidator lazy(r.map, 0.05);
  const Obstacle o{42, &far, "far"};
  const EdgeId e = r.map.findEdge(r.n[0], r.n[1]);
  EXPECT_TRUE(lazy.edgeValid(e, o));
  const long first = far.calls;
  EXPECT_GT(first, 2);
  EXPECT_EQ(lazy.knownEdge(e, 42), true);
  EXPECT_FALSE(lazy.knownEdge(e, 43).has_value());
  // Asking again costs nothing.
  EXPECT_TRUE(lazy.edgeValid(e, o));
  EXPECT_EQ(far.calls, first);
  EXPECT_GE(lazy.stats().cacheHits, 1u);
  // The neighbouring edge shares a node: only that node's verdict is re-used.
  const EdgeId e2 = r.map.findEdge(r.n[1], r.n[2]);
  EXPECT_TRUE(lazy.edgeValid(e2, o));
  EXPECT_EQ(lazy.stats().nodeChecks, 3u);
  // The same body under another key (it moved) is checked afresh.
  EXPECT_TRUE(lazy.edgeValid(e, Obstacle{43, &far, "far, moved"}));
  EXPECT_GT(far.calls, first + 2);
  lazy.forget(42);
  EXPECT_FALSE(lazy.knownEdge(e, 42).has_value());
}

// A strip 2 cm wide across x = 5.25: between the checks of a 2 m edge at resolution 0.5.
class Strip final : public ValidityChecker {
 public:
  bool isValid(const Config& q) override { return std::abs(q[0] - 5.25) > 0.01; }
};

TEST(MotionLazyValidator, AnObstacleMayAskForAFinerResolution) {
  Roadmap map{std::make_shared<const ConfigurationSpace>(
      std::vector<JointSpec>{JointSpec::real("x", 0, 10), JointSpec::real("y", 0, 10)})};
  const NodeId a = map.addNode(xy(4, 5)), b = map.addNode(xy(6, 5));
  const EdgeId e = map.addEdge(a, b);
  Strip strip;
  LazyValidator lazy(map, 0.5);
  EXPECT_TRUE(lazy.edgeValid(e, Obstacle{7, &strip, "strip"}));  // 4.5, 5.0, 5.5: all clear
  const Obstacle fine{8, &strip, "strip, finely", 0.005};
  EXPECT_FALSE(lazy.edgeValid(e, fine));
  const std::array from{a}, to{b};
  const std::array obstacles{fine};
  EXPECT_FALSE(lazy.findPath(from, to, obstacles).path);
  // A path of waypoints too.
  Path p({xy(4, 5), xy(6, 5)});
  EXPECT_TRUE(lazy.checkPath(p, obstacles).has_value());
}

TEST(MotionLazyValidator, ACondemnedEdgeIsNotUsedAgain) {
  Ring r;
  DiscObstacle far(0.5, 9.5);
  LazyValidator lazy(r.map, 0.05);
  const std::array obstacles{Obstacle{5, &far, "far"}};
  const std::array from{r.n[0]}, to{r.n[1]};
  auto first = lazy.findPath(from, to, obstacles);
  ASSERT_TRUE(first.path);
  EXPECT_EQ(first.path->edges.size(), 1u);  // the direct edge
  const EdgeId direct = r.map.findEdge(r.n[0], r.n[1]);
  ASSERT_EQ(lazy.knownEdge(direct, 5), true);
  lazy.condemn(direct, 5);
  EXPECT_EQ(lazy.knownEdge(direct, 5), false);
  auto second = lazy.findPath(from, to, obstacles);
  ASSERT_TRUE(second.path);
  EXPECT_EQ(second.path->edges.size(), 7u);  // the long way round the ring
}

// The verdicts of one key, handed to another validator of the same roadmap (what a roadmap kept
// across problems carries): known there without a check, blocked ones avoided.
TEST(MotionLazyValidator, VerdictsHandedOverAreKnownWithoutACheck) {
  Ring r;
  DiscObstacle onEdge(5 + 3 * std::cos(std::numbers::pi / 8), 5 + 3 * std::sin(std::numbers::pi / 8));
  LazyValidator first(r.map, 0.05);
  const Obstacle o{9, &onEdge, "on edge 0-1"};
  const EdgeId blocked = r.map.findEdge(r.n[0], r.n[1]), free = r.map.findEdge(r.n[4], r.n[5]);
  EXPECT_FALSE(first.edgeValid(blocked, o));
  EXPECT_TRUE(first.edgeValid(free, o));
  EXPECT_EQ(first.keys(), std::vector<std::uint64_t>{9});
  const KnownVerdicts known = first.verdicts(9);
  EXPECT_EQ(known.freeEdges, std::vector<EdgeId>{free});
  EXPECT_EQ(known.blockedEdges, std::vector<EdgeId>{blocked});
  EXPECT_EQ(known.freeNodes, (std::vector<NodeId>{r.n[0], r.n[1], r.n[4], r.n[5]}));
  EXPECT_TRUE(first.verdicts(10).empty());

  LazyValidator second(r.map, 0.05);
  second.restore(9, known);
  const long calls = onEdge.calls;
  EXPECT_EQ(second.knownEdge(blocked, 9), false);
  EXPECT_FALSE(second.edgeValid(blocked, o));
  EXPECT_TRUE(second.edgeValid(free, o));
  EXPECT_EQ(onEdge.calls, calls);  // no check: both verdicts were handed over
  const std::array from{r.n[0]}, to{r.n[1]};
  const std::array obstacles{o};
  auto path = second.findPath(from, to, obstacles);
  ASSERT_TRUE(path.path);
  EXPECT_EQ(path.path->edges.size(), 7u);  // around the blocked edge
  // A verdict about an edge the roadmap does not have is refused.
  KnownVerdicts stray;
  stray.freeEdges.push_back(EdgeId(99));
  EXPECT_THROW(second.restore(9, stray), std::invalid_argument);
}

TEST(MotionLazyValidator, PathCheckReusesEveryEarlierVerdict) {
  Ring r;
  DiscObstacle a(0.5, 9.5), b(9.5, 0.5);
  LazyValidator lazy(r.map, 0.05);
  const std::array obstacles{Obstacle{1, &a, "a"}, Obstacle{2, &b, "b"}};
  const std::array from{r.n[0]}, to{r.n[4]};
  auto path = shortestPath(r.map, from, to);
  ASSERT_TRUE(path);
  EXPECT_FALSE(lazy.checkPath(*path, obstacles));
  const long callsA = a.calls, callsB = b.calls;
  const std::uint64_t checks = lazy.stats().stateChecks;
  EXPECT_EQ(static_cast<long>(checks), callsA + callsB);
  // Validating the same path again (another search step at the same state): zero checks.
  EXPECT_FALSE(lazy.checkPath(*path, obstacles));
  EXPECT_EQ(a.calls, callsA);
  EXPECT_EQ(b.calls, callsB);
  EXPECT_EQ(lazy.stats().stateChecks, checks);
  // With one more obstacle, only the new one is checked.
  DiscObstacle c(0.2, 0.2);
  const std::array more{obstacles[0], obstacles[1], Obstacle{3, &c, "c"}};
  EXPECT_FALSE(lazy.checkPath(*path, more));
  EXPECT_EQ(a.calls, callsA);
  EXPECT_EQ(b.calls, callsB);
  EXPECT_GT(c.calls, 0);
}

TEST(MotionLazyValidator, FindsTheDetourAroundABlockedEdge) {
  Ring r;
  // An obstacle on the short way from n0 to n2 (via n1, at angle 45 degrees).
  const Config n1 = r.map.config(r.n[1]);
  DiscObstacle blocker(n1[0], n1[1]);
  LazyValidator lazy(r.map, 0.05);
  const std::array obstacles{Obstacle{7, &blocker, "box-1"}};
  const std::array from{r.n[0]}, to{r.n[2]};
  LazyPathResult result = lazy.findPath(from, to, obstacles);
  ASSERT_TRUE(result.path);
  EXPECT_EQ(result.path->nodes.size(), 7u);  // the long way round
  EXPECT_EQ(result.searches, 2u);
  ASSERT_EQ(result.blockages.size(), 1u);
  EXPECT_EQ(result.blockages[0].node, r.n[1]);
  EXPECT_NE(result.blockages[0].describe(r.map, obstacles).find("box-1"), std::string::npos);
  // Asked again: the blocked node is known, one search, no new check.
  const long calls = blocker.calls;
  LazyPathResult again = lazy.findPath(from, to, obstacles);
  ASSERT_TRUE(again.path);
  EXPECT_EQ(again.searches, 1u);
  EXPECT_EQ(blocker.calls, calls);
}

TEST(MotionLazyValidator, EdgeBlockedBetweenFreeNodes) {
  Ring r;
  // On the chord n0-n4 through the centre, not near any node.
  r.map.addEdge(r.n[0], r.n[4]);
  DiscObstacle centre(5, 5);
  LazyValidator lazy(r.map, 0.05);
  const std::array obstacles{Obstacle{9, &centre, "centre"}};
  const std::array from{r.n[0]}, to{r.n[4]};
  LazyPathResult result = lazy.findPath(from, to, obstacles);
  ASSERT_TRUE(result.path);
  EXPECT_NEAR(result.path->cost, 4 * r.map.edge(r.map.findEdge(r.n[0], r.n[1])).cost, 1e-9);
  ASSERT_EQ(result.blockages.size(), 1u);
  EXPECT_TRUE(result.blockages[0].edge.valid());
  EXPECT_EQ(lazy.knownEdge(r.map.findEdge(r.n[0], r.n[4]), 9), false);
}

TEST(MotionLazyValidator, ReportsWhenEverythingIsBlocked) {
  Ring r;
  class Everywhere final : public ValidityChecker {
   public:
    bool isValid(const Config& q) override { return q[0] > 7.9; }  // only n0 (x = 8) is free
  } everywhere;
  LazyValidator lazy(r.map, 0.05);
  const std::array obstacles{Obstacle{5, &everywhere, "flood"}};
  const std::array from{r.n[0]}, to{r.n[4]};
  LazyPathResult result = lazy.findPath(from, to, obstacles);
  EXPECT_FALSE(result.path);
  EXPECT_FALSE(result.stopped);
  EXPECT_NE(result.failure.find("blocked"), std::string::npos) << result.failure;
  // A bounded search stops on its condition.
  LazyValidator fresh(r.map, 0.05);
  LazyPathResult bounded = fresh.findPath(from, to, obstacles, StopCondition::stepLimit(1));
  EXPECT_FALSE(bounded.path);
  EXPECT_EQ(bounded.searches, 1u);
  EXPECT_TRUE(bounded.stopped);
  EXPECT_NE(bounded.failure.find("step limit"), std::string::npos) << bounded.failure;
}

// A search that finds no path only because earlier searches found edges blocked still names
// the obstacle whose verdicts cut the way (without it, nothing would say what blocks).
TEST(MotionLazyValidator, NamesTheObstacleWhoseEarlierVerdictsCutTheWay) {
  Ring r;
  // Blockers on both ways from n0 to n4: at n2 and at n6.
  const Config n2 = r.map.config(r.n[2]), n6 = r.map.config(r.n[6]);
  DiscObstacle up(n2[0], n2[1]), down(n6[0], n6[1]);
  DiscObstacle far(0.5, 9.5);
  LazyValidator lazy(r.map, 0.05);
  const std::array obstacles{Obstacle{1, &up, "up"}, Obstacle{2, &far, "far"}};
  const std::array from{r.n[0]}, to{r.n[4]};
  // First search: n2 is found blocked, the way round through n6 is free.
  LazyPathResult first = lazy.findPath(from, to, obstacles);
  ASSERT_TRUE(first.path);
  // Now `down` closes the other way; `up`'s cached verdict closes the first at once.
  const std::array both{Obstacle{1, &up, "up"}, Obstacle{2, &far, "far"}, Obstacle{3, &down, "down"}};
  LazyPathResult second = lazy.findPath(from, to, both);
  ASSERT_FALSE(second.path);
  bool upNamed = false, downNamed = false, farNamed = false;
  for (const Blockage& b : second.blockages) {
    upNamed = upNamed || b.obstacle == 0;
    farNamed = farNamed || b.obstacle == 1;
    downNamed = downNamed || b.obstacle == 2;
  }
  EXPECT_TRUE(downNamed);
  // Asked once more, every verdict is cached: the search fails at once and still names both.
  LazyPathResult third = lazy.findPath(from, to, both);
  ASSERT_FALSE(third.path);
  EXPECT_EQ(third.searches, 1u);
  upNamed = downNamed = farNamed = false;
  for (const Blockage& b : third.blockages) {
    upNamed = upNamed || b.obstacle == 0;
    farNamed = farNamed || b.obstacle == 1;
    downNamed = downNamed || b.obstacle == 2;
    EXPECT_TRUE(b.node.valid() || b.edge.valid());
  }
  EXPECT_TRUE(upNamed);
  EXPECT_TRUE(downNamed);
  EXPECT_FALSE(farNamed);
  EXPECT_NE(third.failure.find("blocked"), std::string::npos) << third.failure;
  // A fourth time, nothing it depends on has changed: the naming is re-used, the same, and the
  // first search, known to fail, is not made again.
  const auto hits = lazy.stats().namingHits;
  const auto skipped = lazy.stats().knownFailures;
  LazyPathResult fourth = lazy.findPath(from, to, both);
  EXPECT_EQ(lazy.stats().namingHits, hits + 1);
  EXPECT_EQ(lazy.stats().knownFailures, skipped + 1);
  EXPECT_EQ(fourth.searches, 1u);
  EXPECT_EQ(fourth.failure, third.failure);
  ASSERT_EQ(fourth.blockages.size(), third.blockages.size());
  for (std::size_t i = 0; i < third.blockages.size(); ++i) {
    EXPECT_EQ(fourth.blockages[i].obstacle, third.blockages[i].obstacle);
    EXPECT_EQ(fourth.blockages[i].node, third.blockages[i].node);
    EXPECT_EQ(fourth.blockages[i].edge, third.blockages[i].edge);
  }
  // Other obstacles (here one fewer) are another query.
  const std::array two{Obstacle{1, &up, "up"}, Obstacle{3, &down, "down"}};
  lazy.findPath(from, to, two);
  EXPECT_EQ(lazy.stats().namingHits, hits + 1);
  EXPECT_EQ(lazy.stats().knownFailures, skipped + 1);
  // Without `down` the way through n6 is free again: a query that found a path is searched.
  LazyPathResult open = lazy.findPath(from, to, obstacles);
  EXPECT_TRUE(open.path);
  EXPECT_EQ(lazy.stats().knownFailures, skipped + 1);
}

TEST(MotionLazyValidator, ChecksFreeFormPaths) {
  Ring r;
  DiscObstacle centre(5, 5);
  LazyValidator lazy(r.map, 0.05);
  const std::array obstacles{Obstacle{9, &centre, "centre"}};
  Path clear({xy(1, 1), xy(9, 1)}), through({xy(1, 1), xy(1, 5), xy(9, 5)});
  EXPECT_FALSE(lazy.checkPath(clear, obstacles));
  auto hit = lazy.checkPath(through, obstacles);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->first, 1u);
  EXPECT_EQ(hit->second, 0u);
}

}  // namespace
}  // namespace asymov::motion
