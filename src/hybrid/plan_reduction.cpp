#include "hybrid/plan_reduction.hpp"

#include "core/log.hpp"
#include "hybrid/tuning.hpp"
#include "task/state_registry.hpp"

namespace asymov::hybrid {

using task::OperatorId;

PlanReducer::PlanReducer(const HybridProblem& problem, GeometricModel& model, ActionApplier& applier,
                         PlannerStats& stats)
    : problem_(problem), model_(model), applier_(applier), stats_(stats) {}

std::optional<Reached> PlanReducer::replayWithout(const History& history, std::optional<std::size_t> drop,
                                                  std::optional<Replacement> replace) {
  Reached cur;
  cur.facts = applier_.initialFacts();
  cur.geo = applier_.initialGeo();
  for (std::size_t i = 0; i < history.size(); ++i) {
    if (drop && i == *drop) continue;
    if (replace && i == replace->step) {
      if (!task::isApplicable(problem_.task, replace->with, task::StateView(cur.facts))) return std::nullopt;
      ActionEvaluation ev;
      auto next = applier_.apply(cur.history, cur.geo, cur.facts, replace->with, ev, false);
      if (!next) return std::nullopt;
      cur = std::move(*next);
      continue;
    }
    const Step& st = *history[i];
    // A later step that no longer applies (symbolically or geometrically) goes too.
    if (!task::isApplicable(problem_.task, st.op, task::StateView(cur.facts))) continue;
    applier_.reapply(cur, st);
  }
  if (!task::StateView(cur.facts).containsAll(problem_.task.goal())) return std::nullopt;
  return cur;
}

// Drops a step (and what then no longer applies) whenever the rest, replayed and validated
// again, still reaches the goal.
bool PlanReducer::eliminateSteps(Reached& plan) {
  bool changed = false;
  for (std::size_t i = 0; i < plan.history.size();) {
    auto shorter = replayWithout(plan.history, i);
    if (shorter && shorter->history.size() < plan.history.size()) {
      plan = std::move(*shorter);
      changed = true;
      continue;
    }
    ++i;
  }
  return changed;
}

// Two motions of one entity in a row (other robots' steps between them allowed), A to B then B
// to C, become the motion A to C when the domain has it and the plan, replayed, still reaches
// the goal: a detour through B that nothing needed (the elimination alone cannot drop either
// motion, the other then no longer applies).
bool PlanReducer::mergeDetour(Reached& plan) {
  for (std::size_t i = 0; i < plan.history.size(); ++i) {
    const ActionGeometry& a = problem_.actions[plan.history[i]->op.index()];
    if (a.kind != ActionKind::kMotion) continue;
    for (std::size_t j = i + 1; j < plan.history.size(); ++j) {
      const ActionGeometry& b = problem_.actions[plan.history[j]->op.index()];
      if (b.kind != ActionKind::kMotion || b.entity != a.entity) continue;
      if (b.from == a.to && b.to != a.from)
        for (OperatorId m : motionsBetween(a.entity, a.from, b.to))
          // Where the first motion was, or where the second was (the entity waits at A
          // meanwhile: out of the others' way, or in it).
          for (auto [drop, replace] : {std::pair{j, i}, std::pair{i, j}}) {
            auto merged = replayWithout(plan.history, drop, Replacement{replace, m});
            if (merged && merged->history.size() < plan.history.size()) {
              plan = std::move(*merged);
              return true;
            }
          }
      break;  // only the entity's next motion
    }
  }
  return false;
}

Reached PlanReducer::reduce(Reached plan) {
  eliminateSteps(plan);
  while (mergeDetour(plan)) eliminateSteps(plan);
  return plan;
}

std::vector<OperatorId> PlanReducer::motionsBetween(int entity, int from, int to) const {
  std::vector<OperatorId> out;
  for (std::size_t k = 0; k < problem_.actions.size(); ++k) {
    const ActionGeometry& a = problem_.actions[k];
    if (a.kind == ActionKind::kMotion && a.entity == entity && a.from == from && a.to == to)
      out.push_back(OperatorId(static_cast<std::int32_t>(k)));
  }
  return out;
}

bool PlanReducer::certify(Reached& plan) {
  for (int round = 0;; ++round) {
    bool all = true;
    for (const auto& st : plan.history)
      if (st->kind == ActionKind::kMotion && st->path.nodes.size() >= 2) all = model_.certifyStatic(st->path) && all;
    if (all) return true;
    if (round == tuning::kCertificationReplays) return false;
    auto again = replayWithout(plan.history, std::nullopt);
    log::debug("an edge of the plan is not proven free of the static world: replay {}",
               again ? "reaches the goal" : "fails, the search goes on");
    if (!again) return false;
    ++stats_.certificationReplays;
    plan = std::move(*again);
  }
}

}  // namespace asymov::hybrid
