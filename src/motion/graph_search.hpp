#pragma once
// Shortest paths on a roadmap between two sets of nodes: Dijkstra, or A* guided by the metric
// distance to the nearest goal node (admissible when edge costs are metric lengths, as the
// growers make them). Edges can be excluded by a filter (edges known to be blocked by movable
// obstacles, see lazy_validation.hpp).
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "motion/path.hpp"
#include "motion/roadmap.hpp"

namespace asymov::motion {

struct RoadmapPath {
  std::vector<NodeId> nodes;  // from a start node to a goal node
  std::vector<EdgeId> edges;  // edges[i] joins nodes[i] and nodes[i + 1]
  double cost = 0.0;

  Path toPath(const Roadmap& roadmap) const;
};

struct SearchOptions {
  // A*: use the metric distance to the goal set as heuristic (Dijkstra when false, or when
  // there are more than 16 goal nodes: scanning them per node costs more than A* saves).
  bool useHeuristic = true;
  // Edges for which this returns false are not used.
  std::function<bool(EdgeId)> edgeAllowed;
  // Nodes for which this returns false are not entered (nor started from).
  std::function<bool(NodeId)> nodeAllowed;
};

struct SearchStats {
  std::size_t expanded = 0;
};

// The cheapest path from any node of `from` to any node of `to`, or nullopt when none exists
// (with the filters). A node in both sets gives a path of one node and cost 0.
std::optional<RoadmapPath> shortestPath(const Roadmap& roadmap, std::span<const NodeId> from,
                                        std::span<const NodeId> to, const SearchOptions& options = {},
                                        SearchStats* stats = nullptr);

// The cost of the cheapest path between a and b when it is at most `bound`, nullopt otherwise
// (none, or dearer): a Dijkstra that stops at the bound, cheap on a sparse roadmap when the bound
// is a few local paths long. For the growers' useful-cycle rule.
std::optional<double> pathCostWithin(const Roadmap& roadmap, NodeId a, NodeId b, double bound);

}  // namespace asymov::motion
