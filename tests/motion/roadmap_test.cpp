#include "motion/roadmap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <tuple>

#include "disc_world.hpp"

namespace asymov::motion {
namespace {

using test::xy;

std::shared_ptr<const ConfigurationSpace> plane() {
  return std::make_shared<const ConfigurationSpace>(
      std::vector<JointSpec>{JointSpec::real("x", 0, 10), JointSpec::real("y", 0, 10)});
}

TEST(MotionRoadmap, NodesAndEdges) {
  Roadmap map(plane(), "test");
  const NodeId a = map.addNode(xy(0, 0)), b = map.addNode(xy(3, 4), NodeRole::kGuard);
  EXPECT_EQ(map.nodeCount(), 2u);
  EXPECT_EQ(map.node(b).role, NodeRole::kGuard);
  const EdgeId e = map.addEdge(a, b);
  EXPECT_DOUBLE_EQ(map.edge(e).cost, 5.0);
  EXPECT_EQ(map.edge(e).other(a), b);
  EXPECT_EQ(map.findEdge(b, a), e);
  EXPECT_EQ(map.addEdge(b, a, 7.0), e);  // no duplicate
  EXPECT_EQ(map.edgeCount(), 1u);
  ASSERT_EQ(map.neighbors(a).size(), 1u);
  EXPECT_EQ(map.neighbors(a)[0].node, b);
  EXPECT_THROW(map.addEdge(a, a, 1.0), std::invalid_argument);
  EXPECT_THROW(map.addEdge(a, NodeId(7), 1.0), std::out_of_range);
  EXPECT_THROW(map.addEdge(a, b, -1.0), std::invalid_argument);
  EXPECT_THROW(map.addNode(xy(11, 0)), std::invalid_argument);
  EXPECT_THROW(map.node(NodeId::invalid()), std::out_of_range);
}

TEST(MotionRoadmap, ComponentsMergeAndListenersFireOncePerMerge) {
  Roadmap map(plane());
  std::vector<std::tuple<ComponentId, ComponentId, ComponentId>> merges;
  map.addMergeListener([&](ComponentId a, ComponentId b, ComponentId m) { merges.emplace_back(a, b, m); });
  std::vector<NodeId> n;
  for (int i = 0; i < 6; ++i) n.push_back(map.addNode(xy(i, 0)));
  EXPECT_EQ(map.componentCount(), 6u);
  std::set<ComponentId> ids;
  for (NodeId v : n) ids.insert(map.componentOf(v));
  EXPECT_EQ(ids.size(), 6u);

  const ComponentId c0 = map.componentOf(n[0]), c1 = map.componentOf(n[1]);
  map.addEdge(n[0], n[1]);
  ASSERT_EQ(merges.size(), 1u);
  const auto [a, b, m] = merges[0];
  EXPECT_EQ(std::set<ComponentId>({a, b}), std::set<ComponentId>({c0, c1}));
  EXPECT_NE(m, c0);
  EXPECT_NE(m, c1);
  EXPECT_EQ(map.componentOf(n[0]), m);
  EXPECT_EQ(map.componentOf(n[1]), m);
  EXPECT_FALSE(map.isComponentAlive(c0));
  EXPECT_FALSE(map.isComponentAlive(c1));
  EXPECT_TRUE(map.isComponentAlive(m));
  EXPECT_THROW(map.componentNodes(c0), std::out_of_range);
  EXPECT_EQ(map.componentCount(), 5u);

  // An edge inside a component: no merge.
  map.addNode(xy(0, 1));
  const NodeId extra(6);
  map.addEdge(n[0], extra);
  ASSERT_EQ(merges.size(), 2u);
  map.addEdge(n[1], extra);
  EXPECT_EQ(merges.size(), 2u);

  // Chain the rest: one merge per joining edge, members accumulate.
  map.addEdge(n[2], n[3]);
  map.addEdge(n[4], n[5]);
  map.addEdge(n[3], n[4]);
  map.addEdge(n[5], n[0]);
  EXPECT_EQ(merges.size(), 6u);
  EXPECT_EQ(map.mergeCount(), 6u);
  EXPECT_EQ(map.componentCount(), 1u);
  const ComponentId all = map.componentOf(n[0]);
  EXPECT_EQ(std::get<2>(merges.back()), all);
  auto members = map.componentNodes(all);
  EXPECT_EQ(std::set<NodeId>(members.begin(), members.end()).size(), 7u);
  EXPECT_EQ(map.components(), std::vector<ComponentId>{all});
  // Every merge names two ids alive just before it and a new one never seen before.
  std::set<ComponentId> created;
  for (const auto& [x, y, z] : merges) {
    EXPECT_NE(x, y);
    EXPECT_TRUE(created.insert(z).second);
  }
}

TEST(MotionRoadmap, ListenersCanBeRemovedEvenWhileBeingCalled) {
  Roadmap map(plane());
  int first = 0, second = 0, added = 0;
  ListenerId l1;
  l1 = map.addMergeListener([&](ComponentId, ComponentId, ComponentId) {
    ++first;
    map.removeListener(l1);
  });
  map.addMergeListener([&](ComponentId, ComponentId, ComponentId) { ++second; });
  const ListenerId ln = map.addNodeListener([&](NodeId, ComponentId) { ++added; });
  const NodeId a = map.addNode(xy(0, 0)), b = map.addNode(xy(1, 0)), c = map.addNode(xy(2, 0));
  EXPECT_EQ(added, 3);
  map.removeListener(ln);
  map.addNode(xy(3, 0));
  EXPECT_EQ(added, 3);
  map.addEdge(a, b);
  map.addEdge(b, c);
  EXPECT_EQ(first, 1);
  EXPECT_EQ(second, 2);
}

TEST(MotionRoadmap, LabelsAreInternedAndIndexed) {
  Roadmap map(plane());
  const LabelId gp = map.label("grasp∩placement box-1");
  const LabelId goal = map.label("goal");
  EXPECT_EQ(map.label("goal"), goal);
  EXPECT_EQ(map.findLabel("goal"), goal);
  EXPECT_FALSE(map.findLabel("nothing").valid());
  EXPECT_EQ(map.labelName(gp), "grasp∩placement box-1");
  const NodeId a = map.addNode(xy(1, 1)), b = map.addNode(xy(2, 2)), c = map.addNode(xy(3, 3));
  map.addLabel(a, gp);
  map.addLabel(c, gp);
  map.addLabel(c, goal);
  map.addLabel(c, goal);
  EXPECT_TRUE(map.hasLabel(a, gp));
  EXPECT_FALSE(map.hasLabel(b, gp));
  EXPECT_EQ(map.labelsOf(c).size(), 2u);
  auto withGp = map.nodesWithLabel(gp);
  EXPECT_EQ(std::vector<NodeId>(withGp.begin(), withGp.end()), (std::vector<NodeId>{a, c}));
  EXPECT_EQ(map.nodesWithLabel(goal).size(), 1u);
  EXPECT_THROW(map.addLabel(a, LabelId(99)), std::out_of_range);
}

TEST(MotionRoadmap, NearestNodesMatchABruteForceScan) {
  auto space = plane();
  Roadmap map(space);
  Rng rng(9);
  for (int i = 0; i < 500; ++i) map.addNode(space->sample(rng));
  for (int t = 0; t < 50; ++t) {
    const Config q = space->sample(rng);
    std::vector<std::pair<double, NodeId>> all;
    for (std::size_t i = 0; i < map.nodeCount(); ++i) {
      const NodeId n(static_cast<std::int32_t>(i));
      all.emplace_back(space->distance(q, map.config(n)), n);
    }
    std::sort(all.begin(), all.end());
    const auto near = map.nearestNodes(q, 7);
    ASSERT_EQ(near.size(), 7u);
    for (int k = 0; k < 7; ++k) {
      EXPECT_EQ(near[k].node, all[k].second);
      EXPECT_DOUBLE_EQ(near[k].distance, all[k].first);
    }
    const auto within = map.nodesWithin(q, 1.0);
    const auto expected = std::count_if(all.begin(), all.end(), [](const auto& p) { return p.first <= 1.0; });
    EXPECT_EQ(static_cast<long>(within.size()), expected);
  }
}

TEST(MotionRoadmap, NearestInAComponent) {
  Roadmap map(plane());
  const NodeId a = map.addNode(xy(0, 0)), b = map.addNode(xy(5, 0)), c = map.addNode(xy(9, 0));
  map.addNode(xy(1, 0));  // another component, nearer
  map.addEdge(a, b);
  map.addEdge(b, c);
  const auto near = map.nearestInComponent(xy(6, 0), map.componentOf(a), 2);
  ASSERT_EQ(near.size(), 2u);
  EXPECT_EQ(near[0].node, b);
  EXPECT_EQ(near[1].node, c);
}

TEST(MotionRoadmap, StoresAnglesWrapped) {
  auto space = std::make_shared<const ConfigurationSpace>(std::vector<JointSpec>{JointSpec::angle("a")});
  Roadmap map(space);
  Config q(1);
  q << 4.0;
  const NodeId n = map.addNode(q);
  EXPECT_NEAR(map.config(n)[0], 4.0 - 2 * std::numbers::pi, 1e-12);
}

}  // namespace
}  // namespace asymov::motion
