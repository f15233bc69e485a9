#pragma once
// After the search, the plan of a goal state is made shorter and proven (docs/hybrid.md, "plan
// reduction"): every step whose removal (with the later steps that then no longer apply) keeps
// the plan valid, symbolically and geometrically, is dropped; two motions of one robot in a row
// (a detour A to B to C) become one (A to C) where the domain has it; then every motion's edges
// are certified free of the static world (GeometricModel::certifyStatic), the plan replayed
// around an edge that cannot be.
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "hybrid/action_applier.hpp"
#include "hybrid/search_types.hpp"

namespace asymov::hybrid {

class PlanReducer {
 public:
  PlanReducer(const HybridProblem& problem, GeometricModel& model, ActionApplier& applier, PlannerStats& stats);

  // Greedy action elimination and detour merging of a plan that reaches the goal.
  Reached reduce(Reached plan);
  // Certifies every motion's edges free of the static world; while one cannot be (it is then
  // condemned), replays the plan (each motion re-planned to its target node), at most
  // tuning::kCertificationReplays times. False when the plan still has an edge not proven free.
  bool certify(Reached& plan);

  // A step replaced by another operator in a replay.
  struct Replacement {
    std::size_t step;
    task::OperatorId with;
  };
  // `history` replayed from the initial state without its step `drop` (and without the later
  // steps that then no longer apply), and with step `replace` done by another operator;
  // nullopt unless it still reaches the goal.
  std::optional<Reached> replayWithout(const History& history, std::optional<std::size_t> drop,
                                       std::optional<Replacement> replace = std::nullopt);

 private:
  bool eliminateSteps(Reached& plan);
  bool mergeDetour(Reached& plan);
  // The motion operators that take `entity` from position `from` to `to` (task object indices).
  std::vector<task::OperatorId> motionsBetween(int entity, int from, int to) const;

  const HybridProblem& problem_;
  GeometricModel& model_;
  ActionApplier& applier_;
  PlannerStats& stats_;
};

}  // namespace asymov::hybrid
