#include "motion/motion_query.hpp"

#include <fmt/core.h>

#include <array>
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
  const std::size_t initialEdges = roadmap.edgeCount();
  std::unique_ptr<RoadmapGrower> grower = makeGrower(roadmap, validator, options);
  auto finish = [&]() -> QueryResult& {
    result.growth = grower->totalStats();
    result.nodes = roadmap.nodeCount();
    result.edges = roadmap.edgeCount();
    result.components = roadmap.componentCount();
    result.seconds = timer.seconds();
    return result;
  };

  const AddResult start = grower->addConfiguration(from);
  if (!start.ok()) {
    result.failure = fmt::format("start configuration rejected: {}", start.failure);
    return finish();
  }
  const AddResult goal = grower->addConfiguration(to);
  if (!goal.ok()) {
    result.failure = fmt::format("goal configuration rejected: {}", goal.failure);
    return finish();
  }
  const NodeId s = start.node, g = goal.node;
  const std::array<NodeId, 1> fromSet{s}, toSet{g};
  if (options.certifier) {
    // A configuration alone is certified when its clearance is at least the minimum.
    for (const auto& [what, q] : {std::pair{"start", &from}, std::pair{"goal", &to}})
      if (!options.certifier->certify(*q, *q)) {
        result.failure = fmt::format(
            "{} configuration is closer than {} m to an obstacle: no path from it can be "
            "certified",
            what, options.certifier->options().minClearance);
        return finish();
      }
  }

  // With a certifier the grower certifies every edge it adds; edges the roadmap had before this
  // query are certified when a path would use them (once each).
  std::unordered_map<std::int32_t, bool> certified;
  const std::size_t edgesBefore = initialEdges;
  SearchOptions search;
  search.edgeAllowed = [&](EdgeId e) {
    if (e.index() >= edgesBefore) return true;
    auto it = certified.find(e.value());
    return it == certified.end() || it->second;
  };
  auto certifiedPath = [&]() -> std::optional<RoadmapPath> {
    while (true) {
      std::optional<RoadmapPath> p = shortestPath(roadmap, fromSet, toSet, search);
      if (!p) return std::nullopt;
      bool ok = true;
      for (EdgeId e : p->edges) {
        if (e.index() >= edgesBefore) continue;
        auto it = certified.find(e.value());
        if (it == certified.end()) {
          const RoadmapEdge& edge = roadmap.edge(e);
          it = certified.emplace(e.value(), options.certifier->certify(roadmap.config(edge.a), roadmap.config(edge.b)))
                   .first;
          if (!it->second) ++result.uncertifiedEdges;
        }
        if (!it->second) {
          ok = false;
          break;
        }
      }
      if (ok) return p;
    }
  };
  std::optional<RoadmapPath> rp;
  std::size_t edgesSeen = static_cast<std::size_t>(-1);
  // Polled before every growth step: re-searches only when the roadmap got new edges.
  const StopCondition found = StopCondition::when(
      [&] {
        if (!roadmap.sameComponent(s, g)) return false;
        if (!options.certifier) return true;
        if (roadmap.edgeCount() == edgesSeen) return false;
        edgesSeen = roadmap.edgeCount();
        rp = certifiedPath();
        return rp.has_value();
      },
      "solved");
  const GrowthStats growth = grower->grow(found | stop);
  if (!roadmap.sameComponent(s, g)) {
    result.failure = fmt::format(
        "{}: start and goal still in different components after {} steps "
        "({} nodes, {} components, sampling success {:.1f}%)",
        growth.stopReason, growth.steps, roadmap.nodeCount(), roadmap.componentCount(),
        100.0 * growth.samplingSuccessRate());
    return finish();
  }
  if (!options.certifier) {
    rp = shortestPath(roadmap, fromSet, toSet);
    if (!rp) throw std::logic_error("solveQuery: start and goal share a component but no path was found");
  } else if (!rp) {
    result.failure = fmt::format(
        "{}: start and goal are connected but no certified path was found after {} "
        "steps ({} roadmap edges could not be certified)",
        growth.stopReason, growth.steps, result.uncertifiedEdges);
    return finish();
  }
  result.roadmapPath = *rp;
  result.pathSeconds = timer.seconds();
  Path path = rp->toPath(roadmap);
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
  return finish();
}

}  // namespace asymov::motion
