#pragma once
// What a hybrid planner returns (plain data, no search state): its status, the plan and its
// geometry (hybrid/solution.hpp), the search's statistics, the roadmaps' sizes and, when it
// failed, what stood in the way. Post-processing and the result writer read it without linking
// the search.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hybrid/solution.hpp"

namespace asymov::hybrid {

// The outcome of a solve, as OMPL's PlannerStatus: solved with the plan certified (every motion
// proven free of the static world by GeometricModel::certifyStatic), solved but not certified
// (the final fine check of post-processing judges it), no plan within the limit, or proven
// impossible (the goal is unreachable even without geometry).
enum class PlannerStatus { kSolved, kSolvedUncertified, kLimit, kUnsolvable };

constexpr const char* toString(PlannerStatus status) {
  switch (status) {
    case PlannerStatus::kSolved: return "solved";
    case PlannerStatus::kSolvedUncertified: return "solved-uncertified";
    case PlannerStatus::kLimit: return "limit";
    case PlannerStatus::kUnsolvable: return "unsolvable";
  }
  return "?";
}
constexpr bool hasPlan(PlannerStatus status) {
  return status == PlannerStatus::kSolved || status == PlannerStatus::kSolvedUncertified;
}

struct PlannerStats {
  std::uint64_t steps = 0;  // search steps (one selection and one choice each)
  std::size_t states = 0;   // hybrid states created
  std::uint64_t learningActions = 0;
  std::uint64_t usefulLearning = 0;  // learning actions that added a node, a merge or a placement
  std::uint64_t actionsApplied = 0;
  std::uint64_t evaluations = 0;       // (state, action) evaluations
  std::uint64_t pendingWoken = 0;      // pending actions put back by a component merge
  std::uint64_t blockedMotions = 0;    // motions blocked by other robots or objects
  std::uint64_t adaptations = 0;       // motions made possible by re-instantiating another's position
  std::uint64_t reinstantiations = 0;  // progressive instantiations (place or pick)
  std::uint64_t duplicates = 0;
  std::uint64_t collisionChecks = 0;
  double setupSeconds = 0.0;
  double staticSeconds = 0.0;  // growing static roadmaps
  double searchSeconds = 0.0;
  double learningSeconds = 0.0;  // within the search
  int initialHeuristic = 0;
  std::size_t planLengthFound = 0;  // before the plan reduction (internal actions not counted)
  // Replays of the plan after an edge of one of its motions could not be certified free of the
  // static world (GeometricModel::certifyStatic).
  std::size_t certificationReplays = 0;
  std::size_t rejectedGoals = 0;  // goal states left because their plan could not be certified
  std::size_t leftStates = 0;     // states left because their histories cross a condemned edge
  bool planCertified = false;     // every motion of the plan returned proven free of the static world
  double reduceSeconds = 0.0;
};

struct RoadmapSummary {
  std::string name;
  std::size_t nodes = 0, edges = 0, components = 0;
};

// A roadmap to draw (the viewer's toggles): nodes are configurations of `robot`
// (Robot::variables()), edges pairs of node indices.
struct RoadmapDrawing {
  std::string name;
  geometry::RobotId robot;
  std::vector<std::vector<double>> nodes;
  std::vector<std::pair<int, int>> edges;
};

struct PlannerResult {
  using Status = PlannerStatus;
  Status status = Status::kLimit;
  std::optional<Solution> solution;
  std::vector<std::string> plan;  // the grounded actions, "(goto forklift-1 a b transit)"; no internal one
  PlannerStats stats;
  std::vector<RoadmapSummary> roadmaps;
  std::vector<std::string> explanation;  // when not solved: what stood in the way
  std::string stopReason;
};

}  // namespace asymov::hybrid
