#pragma once
// Lazy validation of roadmap paths against movable bodies (aSyMov §5.4). Roadmaps are built as
// if the robot were alone in the static world; before a path is used, its nodes and edges are
// checked against the other robots and objects at their current poses. Each movable body at a
// pose is an Obstacle with a key: the verdict for (node or edge, key) is cached, so a body that
// has not moved is never checked twice against the same edge, and a search that finds a blocked
// edge searches again around it (findPath) re-using every verdict so far.
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/stop_condition.hpp"
#include "motion/graph_search.hpp"
#include "motion/motion_validator.hpp"
#include "motion/roadmap.hpp"

namespace asymov::motion {

// One movable body at one pose, as seen by the roadmap's robot.
struct Obstacle {
  // Identifies the body and its pose: two obstacles with equal keys must block the same
  // configurations (robot_adapter.hpp's obstacleKey hashes body id and pose).
  std::uint64_t key = 0;
  // Checks the robot at a configuration against this body alone. Not owned.
  ValidityChecker* checker = nullptr;
  std::string name;  // for reports ("box-1 at (2.0, 3.0)")
  // Edges are checked at this resolution (metric units); 0: the validator's.
  double resolution = 0.0;
};

// The first thing found blocked on a path.
struct Blockage {
  std::size_t obstacle = 0;  // index into the obstacle list given
  NodeId node;               // the blocked node, or invalid
  EdgeId edge;               // the blocked edge, or invalid
  std::string describe(const Roadmap& roadmap, std::span<const Obstacle> obstacles) const;
};

struct LazyStats {
  std::uint64_t stateChecks = 0;    // configurations checked against obstacles
  std::uint64_t nodeChecks = 0;     // (node, obstacle) verdicts computed
  std::uint64_t edgeChecks = 0;     // (edge, obstacle) verdicts computed
  std::uint64_t cacheHits = 0;      // verdicts re-used
  std::uint64_t namingHits = 0;     // blocked-path namings re-used (same query, same verdicts)
  std::uint64_t knownFailures = 0;  // first searches skipped: the same query failed before
};

// The verdicts known for one obstacle key, sorted by id (what a roadmap kept across problems
// carries: hybrid/kept_roadmaps.hpp).
struct KnownVerdicts {
  std::vector<NodeId> freeNodes, blockedNodes;
  std::vector<EdgeId> freeEdges, blockedEdges;
  bool empty() const { return freeNodes.empty() && blockedNodes.empty() && freeEdges.empty() && blockedEdges.empty(); }
};

struct LazyPathResult {
  std::optional<RoadmapPath> path;  // valid against every obstacle
  std::size_t searches = 0;         // graph searches made
  std::vector<Blockage> blockages;  // what was found blocked on the way
  std::string failure;              // when no path: why
  bool stopped = false;             // no path because the stop condition ended the search
};

class LazyValidator {
 public:
  // Throws std::invalid_argument unless resolution > 0.
  LazyValidator(const Roadmap& roadmap, double resolution);

  const Roadmap& roadmap() const { return *roadmap_; }

  bool nodeValid(NodeId n, const Obstacle& obstacle);
  bool edgeValid(EdgeId e, const Obstacle& obstacle);
  // Verdict known already (without checking): nullopt when not yet checked.
  std::optional<bool> knownNode(NodeId n, std::uint64_t key) const;
  std::optional<bool> knownEdge(EdgeId e, std::uint64_t key) const;

  // Every node, then every edge of the path against every obstacle; nullopt when all free.
  std::optional<Blockage> checkPath(const RoadmapPath& path, std::span<const Obstacle> obstacles);
  // A path of any waypoints (a shortcut path), not cached: index of the first blocked segment
  // (waypoint i to i + 1, or the waypoint itself) and the obstacle, or nullopt.
  std::optional<std::pair<std::size_t, std::size_t>> checkPath(const Path& path, std::span<const Obstacle> obstacles);

  // The cheapest roadmap path from `from` to `to` that is free of the obstacles: search, check
  // lazily, exclude what is blocked, search again, until a path checks free, the sets are
  // disconnected, or `stop` says so (polled with the number of searches).
  LazyPathResult findPath(std::span<const NodeId> from, std::span<const NodeId> to, std::span<const Obstacle> obstacles,
                          const StopCondition& stop = {});

  const LazyStats& stats() const { return stats_; }
  // Edge e is blocked for `key` from now on, whatever was found before (a finer test than this
  // validator's refuted it).
  void condemn(EdgeId e, std::uint64_t key);
  // The keys with verdicts, sorted, and the verdicts of one of them.
  std::vector<std::uint64_t> keys() const;
  KnownVerdicts verdicts(std::uint64_t key) const;
  // Takes verdicts found earlier for `key` (the same body at the same pose, checked at the same
  // resolution, against the same roadmap's nodes and edges) as known. Throws
  // std::invalid_argument for a node or edge the roadmap does not have.
  void restore(std::uint64_t key, const KnownVerdicts& known);
  // Forgets every verdict about this key (the body's geometry changed under the same key).
  void forget(std::uint64_t key) {
    cache_.erase(key);
    namings_.clear();  // their keys count this body's verdicts, which start again from none
  }

 private:
  double resolutionFor(const Obstacle& o) const { return o.resolution > 0.0 ? o.resolution : validator_.resolution(); }
  static std::uint32_t nodeSlot(NodeId n) { return static_cast<std::uint32_t>(n.value()); }
  static std::uint32_t edgeSlot(EdgeId e) { return static_cast<std::uint32_t>(e.value()) | kEdgeBit; }
  static constexpr std::uint32_t kEdgeBit = 0x80000000u;
  static bool isEdgeSlot(std::uint32_t slot) { return (slot & kEdgeBit) != 0; }
  static std::uint32_t slotIndex(std::uint32_t slot) { return slot & ~kEdgeBit; }
  std::optional<bool> known(std::uint64_t key, std::uint32_t slot) const;
  // One obstacle's verdicts: slot -> free?, and the blocked slots again as bits (the search
  // filters ask "blocked?" for every node and edge they reach).
  struct SlotVerdicts {
    std::unordered_map<std::uint32_t, bool> slots;
    std::vector<std::uint64_t> blockedNodes, blockedEdges;
    std::size_t size() const { return slots.size(); }
    std::optional<bool> get(std::uint32_t slot) const {
      auto it = slots.find(slot);
      if (it == slots.end()) return std::nullopt;
      return it->second;
    }
    void put(std::uint32_t slot, bool free);
    void block(std::uint32_t slot);
    bool blocked(std::uint32_t slot) const {
      const std::vector<std::uint64_t>& bits = isEdgeSlot(slot) ? blockedEdges : blockedNodes;
      const std::uint32_t i = slotIndex(slot);
      return i / 64 < bits.size() && ((bits[i / 64] >> (i % 64)) & 1u);
    }
  };
  static bool isBlocked(const SlotVerdicts* v, std::uint32_t slot) { return v && v->blocked(slot); }
  // Search filters that refuse what the verdicts know blocked (all but verdicts[skip]).
  static SearchOptions avoiding(const std::vector<const SlotVerdicts*>& verdicts,
                                std::size_t skip = static_cast<std::size_t>(-1));
  // The start and goal nodes, the obstacles' keys with the number of verdicts known for each,
  // and the roadmap's size: what a search avoiding the known verdicts depends on.
  std::vector<std::uint64_t> queryKey(std::span<const NodeId> from, std::span<const NodeId> to,
                                      std::span<const Obstacle> obstacles,
                                      const std::vector<const SlotVerdicts*>& verdicts) const;
  void nameKnownBlockages(std::vector<std::uint64_t> query, std::span<const NodeId> from, std::span<const NodeId> to,
                          std::span<const Obstacle> obstacles, const std::vector<const SlotVerdicts*>& verdicts,
                          LazyPathResult& result);

  const Roadmap* roadmap_;
  FunctionChecker unused_;  // the validator's own checker; only checkMotionWith is used
  MotionValidator validator_;
  // key -> (slot -> free?)
  std::unordered_map<std::uint64_t, SlotVerdicts> cache_;
  // nameKnownBlockages by query: the start and goal nodes, the obstacles' keys with the number
  // of verdicts known for each, and the roadmap's size. Verdicts never change once known and
  // the roadmap only grows, so the same key gives the same answer.
  std::map<std::vector<std::uint64_t>, std::vector<Blockage>> namings_;
  static constexpr std::size_t kMaxNamings = 2048;
  LazyStats stats_;
};

}  // namespace asymov::motion
