#include "motion/motion_query.hpp"

#include <fmt/core.h>

#include <array>
#include <optional>
#include <span>
#include <stdexcept>
#include <unordered_map>

#include "core/timer.hpp"
#include "motion/k_prm.hpp"
#include "motion/visibility_prm.hpp"

namespace asymov::motion {

namespace {
// The index-th seed of the stream of `seed`: the grower uses the first, shortcutting the second.
std::uint64_t derivedSeed(std::uint64_t seed, int index) {
  Rng rng(seed);
  std::uint64_t s = rng.next();
  for (int i = 0; i < index; ++i) s = rng.next();
  return s;
}

// The roadmap's and the grower's figures, and the time, into `result`, which is then returned.
QueryResult& finish(QueryResult& result, const RoadmapGrower& grower, const Roadmap& roadmap, const Timer& timer) {
  result.growth = grower.totalStats();
  result.nodes = roadmap.nodeCount();
  result.edges = roadmap.edgeCount();
  result.components = roadmap.componentCount();
  result.seconds = timer.seconds();
  return result;
}

// Start and goal as roadmap nodes, or why the query cannot be answered from them.
struct Endpoints {
  NodeId start, goal;
  std::string failure;
};

Endpoints addEndpoints(RoadmapGrower& grower, const Config& from, const Config& to, SegmentCertifier* certifier) {
  Endpoints out;
  const AddResult start = grower.addConfiguration(from);
  if (!start.ok()) {
    out.failure = fmt::format("start configuration rejected: {}", start.failure);
    return out;
  }
  const AddResult goal = grower.addConfiguration(to);
  if (!goal.ok()) {
    out.failure = fmt::format("goal configuration rejected: {}", goal.failure);
    return out;
  }
  out.start = start.node;
  out.goal = goal.node;
  if (certifier) {
    // A configuration alone is certified when its clearance is at least the minimum.
    for (const auto& [what, q] : {std::pair{"start", &from}, std::pair{"goal", &to}})
      if (!certifier->certify(*q, *q)) {
        out.failure = fmt::format(
            "{} configuration is closer than {} m to an obstacle: no path from it can be "
            "certified",
            what, certifier->options().minClearance);
        return out;
      }
  }
  return out;
}

// Shortest roadmap paths made of certified edges. The grower certifies every edge it adds; edges
// the roadmap had before the query are certified when a path would use them (once each).
class CertifiedPaths {
 public:
  CertifiedPaths(const Roadmap& roadmap, SegmentCertifier& certifier, std::size_t& uncertifiedEdges)
      : roadmap_(roadmap), certifier_(certifier), uncertified_(uncertifiedEdges), edgesBefore_(roadmap.edgeCount()) {
    search_.edgeAllowed = [this](EdgeId e) {
      if (e.index() >= edgesBefore_) return true;
      auto it = certified_.find(e.value());
      return it == certified_.end() || it->second;
    };
  }
  CertifiedPaths(const CertifiedPaths&) = delete;  // search_ refers to this object
  CertifiedPaths& operator=(const CertifiedPaths&) = delete;

  std::optional<RoadmapPath> shortest(std::span<const NodeId> from, std::span<const NodeId> to) {
    while (true) {
      std::optional<RoadmapPath> p = shortestPath(roadmap_, from, to, search_);
      if (!p) return std::nullopt;
      if (allCertified(*p)) return p;
    }
  }

 private:
  // Certifies the earlier edges of p not seen yet; false at the first that fails (the next
  // search avoids it).
  bool allCertified(const RoadmapPath& p) {
    for (EdgeId e : p.edges) {
      if (e.index() >= edgesBefore_) continue;
      auto it = certified_.find(e.value());
      if (it == certified_.end()) {
        const RoadmapEdge& edge = roadmap_.edge(e);
        it = certified_.emplace(e.value(), certifier_.certify(roadmap_.config(edge.a), roadmap_.config(edge.b))).first;
        if (!it->second) ++uncertified_;
      }
      if (!it->second) return false;
    }
    return true;
  }

  const Roadmap& roadmap_;
  SegmentCertifier& certifier_;
  std::size_t& uncertified_;
  const std::size_t edgesBefore_;
  std::unordered_map<std::int32_t, bool> certified_;
  SearchOptions search_;
};

// Grows the roadmap until start and goal are connected (with `certified`: by a certified path,
// left in `path`) or `stop` fires.
GrowthStats growUntilConnected(RoadmapGrower& grower, const Roadmap& roadmap, NodeId s, NodeId g,
                               CertifiedPaths* certified, std::optional<RoadmapPath>& path, const StopCondition& stop) {
  const std::array<NodeId, 1> fromSet{s}, toSet{g};
  std::size_t edgesSeen = static_cast<std::size_t>(-1);
  // Polled before every growth step: re-searches only when the roadmap got new edges.
  const StopCondition found = StopCondition::when(
      [&] {
        if (!roadmap.sameComponent(s, g)) return false;
        if (!certified) return true;
        if (roadmap.edgeCount() == edgesSeen) return false;
        edgesSeen = roadmap.edgeCount();
        path = certified->shortest(fromSet, toSet);
        return path.has_value();
      },
      "solved");
  return grower.grow(found | stop);
}

// The answer from the roadmap path found: the path, shortcut when asked, and its lengths.
void setPath(QueryResult& result, const RoadmapPath& rp, const Roadmap& roadmap, MotionValidator& validator,
             const QueryOptions& options, const Timer& timer) {
  result.roadmapPath = rp;
  result.pathSeconds = timer.seconds();
  Path path = rp.toPath(roadmap);
  result.roadmapPathLength = path.length(roadmap.space());
  if (options.shortcut) {
    Rng rng(derivedSeed(options.seed, 1));
    ShortcutOptions shortcut = options.shortcutOptions;
    shortcut.certifier = options.certifier;
    path = shortcutPath(path, validator, rng, shortcut, {}, &result.shortcut);
  }
  result.path = std::move(path);
  result.pathLength = result.path.length(roadmap.space());
  result.solved = true;
}
}  // namespace

const char* toString(GrowerKind kind) {
  switch (kind) {
    case GrowerKind::kVisibility: return "visibility-prm";
    case GrowerKind::kKNearest: return "k-nearest-prm";
  }
  return "?";
}

std::unique_ptr<RoadmapGrower> makeGrower(Roadmap& roadmap, MotionValidator& validator, const QueryOptions& options) {
  GrowerOptions g = options.growerOptions;
  g.seed = derivedSeed(options.seed, 0);
  if (options.certifier) g.certifier = options.certifier;
  std::unique_ptr<Sampler> sampler;
  if (options.sampler == SamplerKind::kBridgeTest)
    sampler = std::make_unique<BridgeTestSampler>(roadmap.space(), validator, options.bridgeSigma,
                                                  options.bridgeUniformFraction);
  if (options.grower == GrowerKind::kKNearest)
    return std::make_unique<KNearestPrm>(roadmap, validator, std::move(sampler), std::move(g), options.knn);
  return std::make_unique<VisibilityPrm>(roadmap, validator, std::move(sampler), std::move(g), options.visibility);
}

QueryResult solveQuery(Roadmap& roadmap, MotionValidator& validator, const Config& from, const Config& to,
                       const StopCondition& stop, const QueryOptions& options) {
  const Timer timer;
  QueryResult result;
  std::optional<CertifiedPaths> certified;
  if (options.certifier) certified.emplace(roadmap, *options.certifier, result.uncertifiedEdges);
  std::unique_ptr<RoadmapGrower> grower = makeGrower(roadmap, validator, options);
  const Endpoints ends = addEndpoints(*grower, from, to, options.certifier);
  if (!ends.failure.empty()) {
    result.failure = ends.failure;
    return finish(result, *grower, roadmap, timer);
  }
  std::optional<RoadmapPath> rp;
  const GrowthStats growth =
      growUntilConnected(*grower, roadmap, ends.start, ends.goal, certified ? &*certified : nullptr, rp, stop);
  if (!roadmap.sameComponent(ends.start, ends.goal)) {
    result.failure = fmt::format(
        "{}: start and goal still in different components after {} steps "
        "({} nodes, {} components, sampling success {:.1f}%)",
        growth.stopReason, growth.steps, roadmap.nodeCount(), roadmap.componentCount(),
        100.0 * growth.samplingSuccessRate());
    return finish(result, *grower, roadmap, timer);
  }
  if (!options.certifier) {
    const std::array<NodeId, 1> fromSet{ends.start}, toSet{ends.goal};
    rp = shortestPath(roadmap, fromSet, toSet);
    if (!rp) throw std::logic_error("solveQuery: start and goal share a component but no path was found");
  } else if (!rp) {
    result.failure = fmt::format(
        "{}: start and goal are connected but no certified path was found after {} "
        "steps ({} roadmap edges could not be certified)",
        growth.stopReason, growth.steps, result.uncertifiedEdges);
    return finish(result, *grower, roadmap, timer);
  }
  setPath(result, *rp, roadmap, validator, options, timer);
  return finish(result, *grower, roadmap, timer);
}

}  // namespace asymov::motion
