#pragma once
// A roadmap: collision-free configurations (nodes) joined by valid local paths (edges), for
// one robot or composed robot and one road type, built as if the robot were alone in the static
// world. It only grows: nodes and edges are never removed, so their ids stay valid.
//
// Connected components are kept incrementally (union-find). Every component has a ComponentId;
// when an edge joins two components both ids die and the merged component gets a fresh id, and
// each merge listener is called exactly once with (old a, old b, new). The hybrid planner keeps
// actions blocked on component ids and re-tries them on that signal.
//
// Nodes carry labels: small integers, interned from names ("grasp∩placement box-1") with
// label(); nodesWithLabel() is an index lookup.
//
// Not thread-safe (componentOf compresses paths): one thread per roadmap at a time.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/strong_id.hpp"
#include "motion/config_space.hpp"
#include "motion/nearest_neighbors.hpp"

namespace asymov::motion {

using NodeId = StrongId<struct RoadmapNodeTag>;
using EdgeId = StrongId<struct RoadmapEdgeTag>;
using ComponentId = StrongId<struct RoadmapComponentTag>;
using LabelId = StrongId<struct RoadmapLabelTag>;
using ListenerId = StrongId<struct RoadmapListenerTag>;

// Which growth rule made a node.
enum class NodeRole : std::uint8_t {
  kSpecific,   // added on purpose (init, goal, a grasp∩placement configuration)
  kGuard,      // visibility PRM guard
  kConnector,  // visibility PRM connector
  kSample,     // k-nearest PRM sample
  kApproach,   // on the straight way in to a grasp (hybrid): joined along that way only, never
               // by a grower (not a guard, not a neighbour for addConfiguration)
};
const char* toString(NodeRole role);

struct RoadmapNode {
  Config config;
  NodeRole role = NodeRole::kSample;
  std::vector<LabelId> labels;
};

struct RoadmapEdge {
  NodeId a;
  NodeId b;
  double cost = 0.0;
  NodeId other(NodeId n) const { return n == a ? b : a; }
};

struct Neighbor {
  NodeId node;
  EdgeId edge;
};

class Roadmap {
 public:
  using MergeListener = std::function<void(ComponentId a, ComponentId b, ComponentId merged)>;
  using NodeListener = std::function<void(NodeId node, ComponentId component)>;

  // The space is shared by every roadmap of the same robot.
  explicit Roadmap(std::shared_ptr<const ConfigurationSpace> space, std::string name = "");
  ~Roadmap();
  Roadmap(const Roadmap&) = delete;
  Roadmap& operator=(const Roadmap&) = delete;

  const std::string& name() const { return name_; }
  const ConfigurationSpace& space() const { return *space_; }
  const std::shared_ptr<const ConfigurationSpace>& spacePtr() const { return space_; }

  // ---- nodes and edges
  // A node in a new component of its own; listeners of node additions are told. Throws
  // std::invalid_argument when q does not fit the space (wrong size, not finite, out of bounds).
  NodeId addNode(const Config& q, NodeRole role = NodeRole::kSample);
  // An edge of the given cost (the caller has validated the local path). Joins the endpoints'
  // components and fires the merge listeners when they differ. Adding an edge twice between the
  // same nodes returns the existing one. Throws on a self loop, an unknown node or a negative cost.
  EdgeId addEdge(NodeId a, NodeId b, double cost);
  // addEdge with the metric distance as cost.
  EdgeId addEdge(NodeId a, NodeId b);

  std::size_t nodeCount() const { return nodes_.size(); }
  std::size_t edgeCount() const { return edges_.size(); }
  bool contains(NodeId n) const { return n.valid() && n.index() < nodes_.size(); }
  bool contains(EdgeId e) const { return e.valid() && e.index() < edges_.size(); }
  // Checked (std::out_of_range), inline: the graph searches call these per node and edge.
  const RoadmapNode& node(NodeId n) const {
    if (!contains(n)) [[unlikely]]
      failNoNode(n, "node");
    return nodes_[n.index()];
  }
  const Config& config(NodeId n) const { return node(n).config; }
  const RoadmapEdge& edge(EdgeId e) const {
    if (!contains(e)) [[unlikely]]
      failNoEdge(e);
    return edges_[e.index()];
  }
  std::span<const Neighbor> neighbors(NodeId n) const {
    if (!contains(n)) [[unlikely]]
      failNoNode(n, "neighbors");
    return adjacency_[n.index()];
  }
  // The edge between a and b, or invalid.
  EdgeId findEdge(NodeId a, NodeId b) const;

  // ---- connected components
  ComponentId componentOf(NodeId n) const;
  bool sameComponent(NodeId a, NodeId b) const { return componentOf(a) == componentOf(b); }
  // True while the component exists (false once merged into another).
  bool isComponentAlive(ComponentId c) const;
  std::size_t componentCount() const { return aliveComponents_; }
  // Live components, in creation order.
  std::vector<ComponentId> components() const;
  // Members of a live component, in no particular order. Throws on a dead or unknown id.
  std::span<const NodeId> componentNodes(ComponentId c) const;
  // Number of merges so far: any change of connectivity bumps it.
  std::uint64_t mergeCount() const { return mergeCount_; }

  ListenerId addMergeListener(MergeListener listener);
  ListenerId addNodeListener(NodeListener listener);
  void removeListener(ListenerId id);

  // ---- labels
  // The id of a label name, created on first use.
  LabelId label(std::string_view name);
  // The id of an existing label name, or invalid.
  LabelId findLabel(std::string_view name) const;
  const std::string& labelName(LabelId l) const;
  // Adding a label a node already has does nothing.
  void addLabel(NodeId n, LabelId l);
  bool hasLabel(NodeId n, LabelId l) const;
  std::span<const LabelId> labelsOf(NodeId n) const { return node(n).labels; }
  // Nodes with the label, in the order they received it.
  std::span<const NodeId> nodesWithLabel(LabelId l) const;

  // ---- proximity (the space's metric)
  struct NearNode {
    NodeId node;
    double distance;
  };
  // The k nearest nodes, nearest first.
  std::vector<NearNode> nearestNodes(const Config& q, std::size_t k) const;
  std::vector<NearNode> nodesWithin(const Config& q, double radius) const;
  // Among the nodes of component c, the `count` nearest to q (linear in the component's size).
  std::vector<NearNode> nearestInComponent(const Config& q, ComponentId c, std::size_t count) const;

 private:
  NodeId findRoot(NodeId n) const;
  void checkNode(NodeId n, const char* what) const;
  [[noreturn]] void failNoNode(NodeId n, const char* what) const;
  [[noreturn]] void failNoEdge(EdgeId e) const;

  std::string name_;
  std::shared_ptr<const ConfigurationSpace> space_;
  std::vector<RoadmapNode> nodes_;
  std::vector<RoadmapEdge> edges_;
  std::vector<std::vector<Neighbor>> adjacency_;

  // Union-find over nodes; a root names its component through rootComponent_.
  mutable std::vector<NodeId> parent_;
  std::vector<std::int32_t> rank_;
  std::vector<ComponentId> rootComponent_;  // indexed by node; meaningful at roots
  struct ComponentInfo {
    NodeId root;  // invalid once merged
    std::vector<NodeId> members;
  };
  std::vector<ComponentInfo> components_;  // indexed by ComponentId
  std::size_t aliveComponents_ = 0;
  std::uint64_t mergeCount_ = 0;

  std::vector<std::pair<ListenerId, MergeListener>> mergeListeners_;
  std::vector<std::pair<ListenerId, NodeListener>> nodeListeners_;
  std::int32_t nextListener_ = 0;

  std::vector<std::string> labelNames_;
  std::unordered_map<std::string, LabelId> labelIds_;
  std::vector<std::vector<NodeId>> labelNodes_;

  std::unique_ptr<NearestNeighborIndex> index_;
};

}  // namespace asymov::motion
