#pragma once
// The hybrid heuristic (paper §5.2): the length of the task's relaxed plan (FF) from a state,
// plus, in `hybrid` mode, the geometric steps of that plan that the roadmaps cannot do now (a
// motion with no node of its target position connected to the robot, a place with no node where
// the load can be left). It also learns from blocked actions what they need first
// (requirements: a door open, a box away from where it blocked), and then takes the better of a
// relaxed plan that reaches those needs and one that avoids the actions that have them.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "hybrid/evaluation.hpp"
#include "hybrid/geometric_model.hpp"
#include "hybrid/options.hpp"
#include "hybrid/problem.hpp"
#include "task/heuristics.hpp"

namespace asymov::hybrid {

class HybridHeuristic {
 public:
  HybridHeuristic(const HybridProblem& problem, const GeometricModel& model, HeuristicMode mode);

  HeuristicMode mode() const { return mode_; }
  // The value of a state (facts and geometry), the operators in `excluded` left out of the
  // relaxation; tuning::kDeadEnd when no relaxed plan reaches the goal. 0 in `none` mode.
  int value(const std::vector<std::uint64_t>& facts, const GeoState& geo,
            std::span<const task::OperatorId> excluded = {});
  // The relaxed plan from `facts` (empty when there is none).
  std::vector<task::OperatorId> relaxedPlan(const std::vector<std::uint64_t>& facts);
  // A blocked action `op` of a state whose geometry is `geo` teaches what it needs first: for
  // each object named in its way, the fact that removes it (a door: its fact in the links
  // effects) or, for an object resting where it can be moved from, the object away from that
  // placement. Hybrid mode only.
  void learnFrom(const GeoState& geo, task::OperatorId op, const ActionEvaluation& eval);
  // The number of requirements learnt so far: values computed before a change are stale.
  std::uint64_t version() const { return requirementsVersion_; }

 private:
  struct Requirement {
    std::optional<task::FactId> fact;
    int object = -1, placement = -1;
    bool operator==(const Requirement&) const = default;
  };
  bool unmet(const Requirement& req, task::StateView facts, const GeoState& geo) const;
  int connectivityTerm(const std::vector<std::uint64_t>& facts, const GeoState& geo,
                       const std::vector<task::OperatorId>& relaxed) const;
  bool motionPossible(task::StateView view, const GeoState& geo, task::OperatorId op) const;
  // The needs of the actions of `plan` (extra goals), added in rounds; the needy actions.
  std::optional<std::vector<task::OperatorId>> planWithNeeds(task::StateView view, const GeoState& geo,
                                                             std::vector<task::OperatorId> plan,
                                                             std::vector<task::OperatorId>& needy);

  const HybridProblem& problem_;
  const GeometricModel& model_;
  HeuristicMode mode_;
  task::FFHeuristic ff_;
  // Per operator: what the geometry found it needs first.
  std::vector<std::vector<Requirement>> requirements_;
  std::uint64_t requirementsVersion_ = 0;
  // Per World::objectIds() index: the `on` facts that take it away from where it rests (its
  // positions other than `initial` ones), and the fact that removes it (links effects).
  std::vector<std::vector<task::FactId>> awayFacts_;
  std::vector<std::optional<task::FactId>> removingFact_;
};

}  // namespace asymov::hybrid
