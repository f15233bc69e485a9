#include "motion/graph_search.hpp"

#include <gtest/gtest.h>

#include <array>

#include "disc_world.hpp"

namespace asymov::motion {
namespace {

using test::xy;

// A 6 x 6 grid graph with unit edges, node (i, j) = 6 i + j.
struct Grid {
  Roadmap map{std::make_shared<const ConfigurationSpace>(
      std::vector<JointSpec>{JointSpec::real("x", 0, 10), JointSpec::real("y", 0, 10)})};
  NodeId at(int i, int j) const { return NodeId(6 * i + j); }
  Grid() {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) map.addNode(xy(i, j));
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        if (i + 1 < 6) map.addEdge(at(i, j), at(i + 1, j));
        if (j + 1 < 6) map.addEdge(at(i, j), at(i, j + 1));
      }
  }
};

TEST(MotionShortestPath, ManhattanOnAGrid) {
  Grid g;
  const std::array from{g.at(0, 0)}, to{g.at(5, 3)};
  for (bool astar : {false, true}) {
    SearchOptions o;
    o.useHeuristic = astar;
    SearchStats stats;
    auto p = shortestPath(g.map, from, to, o, &stats);
    ASSERT_TRUE(p);
    EXPECT_DOUBLE_EQ(p->cost, 8.0);
    ASSERT_EQ(p->nodes.size(), 9u);
    EXPECT_EQ(p->edges.size(), 8u);
    EXPECT_EQ(p->nodes.front(), from[0]);
    EXPECT_EQ(p->nodes.back(), to[0]);
    for (std::size_t i = 0; i < p->edges.size(); ++i) {
      const RoadmapEdge& e = g.map.edge(p->edges[i]);
      EXPECT_TRUE((e.a == p->nodes[i] && e.b == p->nodes[i + 1]) || (e.b == p->nodes[i] && e.a == p->nodes[i + 1]));
    }
    EXPECT_GT(stats.expanded, 0u);
  }
}

TEST(MotionPathCostWithin, TheCheapestCostUpToTheBoundAndNothingBeyond) {
  Grid g;
  EXPECT_DOUBLE_EQ(*pathCostWithin(g.map, g.at(0, 0), g.at(0, 0), 0.0), 0.0);
  EXPECT_DOUBLE_EQ(*pathCostWithin(g.map, g.at(0, 0), g.at(2, 3), 5.0), 5.0);  // exactly at the bound
  EXPECT_DOUBLE_EQ(*pathCostWithin(g.map, g.at(2, 3), g.at(0, 0), 100.0), 5.0);
  EXPECT_FALSE(pathCostWithin(g.map, g.at(0, 0), g.at(2, 3), 4.99));
  // Another component: nothing, whatever the bound.
  const NodeId alone = g.map.addNode(xy(9, 9));
  EXPECT_FALSE(pathCostWithin(g.map, g.at(0, 0), alone, 1e9));
  // A shortcut edge is found when it is cheaper.
  g.map.addEdge(g.at(0, 0), g.at(2, 3), 1.5);
  EXPECT_DOUBLE_EQ(*pathCostWithin(g.map, g.at(0, 0), g.at(2, 4), 10.0), 2.5);
}

TEST(MotionShortestPath, AStarExpandsFewerNodesThanDijkstra) {
  Grid g;
  const std::array from{g.at(0, 0)}, to{g.at(0, 5)};
  SearchOptions dijkstra;
  dijkstra.useHeuristic = false;
  SearchStats sd, sa;
  auto pd = shortestPath(g.map, from, to, dijkstra, &sd);
  auto pa = shortestPath(g.map, from, to, {}, &sa);
  ASSERT_TRUE(pd && pa);
  EXPECT_DOUBLE_EQ(pd->cost, pa->cost);
  EXPECT_LT(sa.expanded, sd.expanded);
}

TEST(MotionShortestPath, BetweenNodeSets) {
  Grid g;
  const std::array from{g.at(0, 0), g.at(5, 5)};
  const std::array to{g.at(4, 4), g.at(0, 3)};
  auto p = shortestPath(g.map, from, to);
  ASSERT_TRUE(p);
  EXPECT_DOUBLE_EQ(p->cost, 2.0);  // (5,5) -> (4,4)
  const std::array both{g.at(2, 2)};
  auto zero = shortestPath(g.map, both, both);
  ASSERT_TRUE(zero);
  EXPECT_EQ(zero->nodes.size(), 1u);
  EXPECT_DOUBLE_EQ(zero->cost, 0.0);
}

TEST(MotionShortestPath, FiltersExcludeEdgesAndNodes) {
  Grid g;
  const std::array from{g.at(0, 0)}, to{g.at(0, 2)};
  // Forbid the direct edge (0,0)-(0,1): the detour costs 4.
  const EdgeId direct = g.map.findEdge(g.at(0, 0), g.at(0, 1));
  SearchOptions o;
  o.edgeAllowed = [&](EdgeId e) { return e != direct; };
  auto p = shortestPath(g.map, from, to, o);
  ASSERT_TRUE(p);
  EXPECT_DOUBLE_EQ(p->cost, 4.0);
  // Cut the column j = 1 entirely: no path.
  SearchOptions cut;
  cut.nodeAllowed = [&](NodeId n) { return n.value() % 6 != 1; };
  EXPECT_FALSE(shortestPath(g.map, from, to, cut));
}

TEST(MotionShortestPath, NoneBetweenComponents) {
  Grid g;
  const NodeId lone = g.map.addNode(xy(9, 9));
  const std::array from{g.at(0, 0)}, to{lone};
  EXPECT_FALSE(shortestPath(g.map, from, to));
  EXPECT_FALSE(shortestPath(g.map, from, std::span<const NodeId>{}));
}

TEST(MotionRoadmapPath, ConvertsToAConfigurationPath) {
  Grid g;
  const std::array from{g.at(0, 0)}, to{g.at(2, 0)};
  auto p = shortestPath(g.map, from, to);
  ASSERT_TRUE(p);
  const Path path = p->toPath(g.map);
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path.back(), xy(2, 0));
  EXPECT_DOUBLE_EQ(path.length(g.map.space()), p->cost);
}

}  // namespace
}  // namespace asymov::motion
