#pragma once
// One motion query end to end: put the start and goal into a roadmap, grow it until they are
// connected (or the stop condition fires), extract the shortest roadmap path and shortcut it.
// What `asymov motion` runs; the hybrid planner uses the pieces directly instead.
#include <cstdint>
#include <memory>
#include <string>

#include "core/stop_condition.hpp"
#include "motion/certify.hpp"
#include "motion/graph_search.hpp"
#include "motion/k_prm.hpp"
#include "motion/motion_validator.hpp"
#include "motion/roadmap.hpp"
#include "motion/roadmap_grower.hpp"
#include "motion/shortcut.hpp"
#include "motion/visibility_prm.hpp"

namespace asymov::motion {

enum class GrowerKind { kVisibility, kKNearest };
enum class SamplerKind { kUniform, kBridgeTest };
const char* toString(GrowerKind kind);

struct QueryOptions {
  std::uint64_t seed = 1;
  GrowerKind grower = GrowerKind::kVisibility;
  SamplerKind sampler = SamplerKind::kBridgeTest;
  // Bridge test: spread of the second point (metric units) and share of plain uniform samples.
  double bridgeSigma = 0.3;
  double bridgeUniformFraction = 0.2;
  GrowerOptions growerOptions;  // its seed is replaced by one derived from `seed`, its
                                // certifier by `certifier` when that is set
  KNearestOptions knn;
  VisibilityOptions visibility;
  bool shortcut = true;
  ShortcutOptions shortcutOptions;  // its certifier is replaced by `certifier`
  // When set, the answer is a certified path (certify.hpp): the grower adds certified edges
  // only, edges the roadmap already had are certified before a path uses them (growth goes on
  // until a certified path exists or `stop` fires), and shortcuts are certified. Not owned.
  SegmentCertifier* certifier = nullptr;
};

struct QueryResult {
  bool solved = false;
  Path path;  // shortcut when asked, else the roadmap path
  RoadmapPath roadmapPath;
  double roadmapPathLength = 0.0;
  double pathLength = 0.0;
  GrowthStats growth;  // everything the grower did, addConfiguration included
  ShortcutStats shortcut;
  std::size_t uncertifiedEdges = 0;  // earlier roadmap edges found not certifiable
  std::size_t nodes = 0;
  std::size_t edges = 0;
  std::size_t components = 0;
  double seconds = 0.0;      // everything
  double pathSeconds = 0.0;  // until the roadmap path was found (before shortcutting)
  std::string failure;       // when not solved: why
};

// `stop` bounds the roadmap growth (e.g. StopCondition::timeLimit(5)); growth also stops as soon
// as start and goal are connected (by a certified path, with a certifier). The roadmap may
// already hold nodes (re-used).
QueryResult solveQuery(Roadmap& roadmap, MotionValidator& validator, const Config& from, const Config& to,
                       const StopCondition& stop, const QueryOptions& options = {});

// The grower and sampler `options` ask for, on this roadmap and validator.
std::unique_ptr<RoadmapGrower> makeGrower(Roadmap& roadmap, MotionValidator& validator, const QueryOptions& options);

}  // namespace asymov::motion
