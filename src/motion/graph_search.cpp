#include "motion/graph_search.hpp"

#include <algorithm>
#include <limits>
#include <queue>
#include <unordered_map>

namespace asymov::motion {

namespace {
constexpr std::size_t kMaxHeuristicGoals = 16;
}  // namespace

Path RoadmapPath::toPath(const Roadmap& roadmap) const {
  Path p;
  for (NodeId n : nodes) p.append(roadmap.config(n));
  return p;
}

std::optional<RoadmapPath> shortestPath(const Roadmap& roadmap, std::span<const NodeId> from,
                                        std::span<const NodeId> to, const SearchOptions& options, SearchStats* stats) {
  const std::size_t n = roadmap.nodeCount();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<char> isGoal(n, 0);
  std::vector<NodeId> goals;
  for (NodeId g : to) {
    roadmap.node(g);  // checks the id
    if (options.nodeAllowed && !options.nodeAllowed(g)) continue;
    if (!isGoal[g.index()]) goals.push_back(g);
    isGoal[g.index()] = 1;
  }
  if (goals.empty()) return std::nullopt;

  const ConfigurationSpace& space = roadmap.space();
  // The heuristic scans the goal set: worth it for small sets only. Computed once per node (a
  // node is pushed again each time its cost drops).
  const bool useHeuristic = options.useHeuristic && goals.size() <= kMaxHeuristicGoals;
  std::vector<double> hOf(useHeuristic ? n : 0, -1.0);
  auto heuristic = [&](NodeId v) {
    if (!useHeuristic) return 0.0;
    double& h = hOf[v.index()];
    if (h >= 0.0) return h;
    h = kInf;
    for (NodeId g : goals) h = std::min(h, space.distance(roadmap.config(v), roadmap.config(g)));
    return h;
  };

  std::vector<double> g(n, kInf);
  std::vector<NodeId> parent(n);
  std::vector<EdgeId> parentEdge(n);
  std::vector<char> closed(n, 0);
  struct Entry {
    double f;
    double g;
    NodeId node;
    // Min-heap on f, ties on node id for a deterministic order.
    bool operator<(const Entry& o) const { return f != o.f ? f > o.f : node > o.node; }
  };
  std::priority_queue<Entry> open;
  for (NodeId s : from) {
    roadmap.node(s);
    if (options.nodeAllowed && !options.nodeAllowed(s)) continue;
    if (g[s.index()] == 0.0) continue;
    g[s.index()] = 0.0;
    open.push({heuristic(s), 0.0, s});
  }
  while (!open.empty()) {
    const Entry top = open.top();
    open.pop();
    const NodeId u = top.node;
    if (closed[u.index()] || top.g > g[u.index()]) continue;
    closed[u.index()] = 1;
    if (stats) ++stats->expanded;
    if (isGoal[u.index()]) {
      RoadmapPath path;
      path.cost = g[u.index()];
      for (NodeId v = u;; v = parent[v.index()]) {
        path.nodes.push_back(v);
        if (!parent[v.index()].valid()) break;
        path.edges.push_back(parentEdge[v.index()]);
      }
      std::reverse(path.nodes.begin(), path.nodes.end());
      std::reverse(path.edges.begin(), path.edges.end());
      return path;
    }
    for (const Neighbor& nb : roadmap.neighbors(u)) {
      if (closed[nb.node.index()]) continue;
      if (options.edgeAllowed && !options.edgeAllowed(nb.edge)) continue;
      if (options.nodeAllowed && !options.nodeAllowed(nb.node)) continue;
      const double cand = g[u.index()] + roadmap.edge(nb.edge).cost;
      if (cand < g[nb.node.index()]) {
        g[nb.node.index()] = cand;
        parent[nb.node.index()] = u;
        parentEdge[nb.node.index()] = nb.edge;
        open.push({cand + heuristic(nb.node), cand, nb.node});
      }
    }
  }
  return std::nullopt;
}

std::optional<double> pathCostWithin(const Roadmap& roadmap, NodeId a, NodeId b, double bound) {
  if (a == b) return 0.0;
  if (!roadmap.sameComponent(a, b)) return std::nullopt;
  // Few nodes lie within the bound: a small map of tentative costs, not a vector per node.
  std::unordered_map<std::uint32_t, double> cost;
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  cost[static_cast<std::uint32_t>(a.index())] = 0.0;
  open.push({0.0, static_cast<std::uint32_t>(a.index())});
  while (!open.empty()) {
    const auto [c, i] = open.top();
    open.pop();
    if (c > cost[i]) continue;
    if (i == b.index()) return c;
    for (const Neighbor& nb : roadmap.neighbors(NodeId(i))) {
      const double next = c + roadmap.edge(nb.edge).cost;
      if (next > bound) continue;
      const auto j = static_cast<std::uint32_t>(nb.node.index());
      auto it = cost.find(j);
      if (it != cost.end() && it->second <= next) continue;
      cost[j] = next;
      open.push({next, j});
    }
  }
  return std::nullopt;
}

}  // namespace asymov::motion
