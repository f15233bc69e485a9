#include "motion/motion_query.hpp"

#include <fmt/core.h>

#include <array>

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

std::unique_ptr<RoadmapGrower> makeGrower(Roadmap& roadmap, MotionValidator& validator,
                                          const QueryOptions& options) {
  GrowerOptions g = options.growerOptions;
  g.seed = derivedSeed(options.seed, 0);
  std::unique_ptr<Sampler> sampler;
  if (options.sampler == SamplerKind::kBridgeTest)
    sampler = std::make_unique<BridgeTestSampler>(roadmap.space(), validator, options.bridgeSigma,
                                                  options.bridgeUniformFraction);
  if (options.grower == GrowerKind::kKNearest)
    return std::make_unique<KNearestPrm>(roadmap, validator, std::move(sampler), std::move(g), options.knn);
  return std::make_unique<VisibilityPrm>(roadmap, validator, std::move(sampler), std::move(g));
}

QueryResult solveQuery(Roadmap& roadmap, MotionValidator& validator, const Config& from,
                       const Config& to, const StopCondition& stop, const QueryOptions& options) {
  const Timer timer;
  QueryResult result;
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
  const StopCondition connected =
      StopCondition::when([&] { return roadmap.sameComponent(s, g); }, "solved");
  const GrowthStats growth = grower->grow(connected | stop);
  if (!roadmap.sameComponent(s, g)) {
    result.failure = fmt::format("{}: start and goal still in different components after {} steps "
                                 "({} nodes, {} components, sampling success {:.1f}%)",
                                 growth.stopReason, growth.steps, roadmap.nodeCount(),
                                 roadmap.componentCount(), 100.0 * growth.samplingSuccessRate());
    return finish();
  }
  const std::array<NodeId, 1> fromSet{s}, toSet{g};
  std::optional<RoadmapPath> rp = shortestPath(roadmap, fromSet, toSet);
  if (!rp) throw std::logic_error("solveQuery: start and goal share a component but no path was found");
  result.roadmapPath = *rp;
  Path path = rp->toPath(roadmap);
  result.roadmapPathLength = path.length(roadmap.space());
  if (options.shortcut) {
    Rng rng(derivedSeed(options.seed, 1));
    path = shortcutPath(path, validator, rng, options.shortcutOptions, {}, &result.shortcut);
  }
  result.path = std::move(path);
  result.pathLength = result.path.length(roadmap.space());
  result.solved = true;
  return finish();
}

}  // namespace asymov::motion
