#include "hybrid/hybrid_heuristic.hpp"

#include <algorithm>

#include "hybrid/tuning.hpp"
#include "task/state_registry.hpp"

namespace asymov::hybrid {

using motion::NodeId;
using task::OperatorId;
using K = io::PositionSpec::Kind;
using tuning::kDeadEnd;

HybridHeuristic::HybridHeuristic(const HybridProblem& problem, const GeometricModel& model, HeuristicMode mode)
    : problem_(problem), model_(model), mode_(mode), ff_(problem.task, task::CostType::kUnit) {
  requirements_.resize(static_cast<std::size_t>(problem.task.numOperators()));
  const auto& objectIds = model.world().objectIds();
  awayFacts_.resize(objectIds.size());
  removingFact_.resize(objectIds.size());
  for (int f = 0; f < problem.task.numFacts(); ++f) {
    auto [e, p] = problem.onFacts[static_cast<std::size_t>(f)];
    if (e < 0 || problem.entity(e).kind != io::EntityKind::kObject) continue;
    const int k = model.objectIndex(problem.entity(e).robot);
    if (k >= 0 && problem.position(p).links->at.kind != K::kInitial)
      awayFacts_[static_cast<std::size_t>(k)].push_back(task::FactId(f));
  }
  for (const EffectInfo& e : problem.effects) {
    const int k = model.objectIndex(e.object);
    // Only an obstacle that a fact becoming true removes is a goal the relaxation can reach.
    if (k >= 0 && e.fact && !e.links->presentWhile) removingFact_[static_cast<std::size_t>(k)] = e.fact;
  }
}

std::vector<OperatorId> HybridHeuristic::relaxedPlan(const std::vector<std::uint64_t>& facts) {
  auto plan = ff_.relaxedPlan(task::StateView(facts));
  return plan ? *plan : std::vector<OperatorId>{};
}

// Can the motion `op` of the relaxed plan be done by the roadmaps now: from where the robot is
// when it is in that roadmap and the motion applies, else from anywhere in its roadmaps?
bool HybridHeuristic::motionPossible(task::StateView view, const GeoState& geo, OperatorId op) const {
  const ActionGeometry& a = problem_.actions[op.index()];
  const int e = problem_.entityOfObject[static_cast<std::size_t>(a.entity)];
  const int p2 = problem_.positionOfObject[static_cast<std::size_t>(a.to)];
  const int r = model_.robotIndex(problem_.entity(e).robot);
  const RobotAt& at = geo.robots[static_cast<std::size_t>(r)];
  const bool here = model_.unit(at.unit).entity == e && view.containsAll(problem_.task.preconditions(op));
  if (here) {
    auto acc = model_.accessible(at.unit, at.node, p2, geo);
    return std::any_of(acc.begin(), acc.end(), [&](NodeId n) { return n != at.node; });
  }
  bool ok = false;
  for (int u : model_.unitsOf(e)) ok = ok || model_.anyNodeSatisfies(u, p2, geo);
  return ok;
}

int HybridHeuristic::connectivityTerm(const std::vector<std::uint64_t>& facts, const GeoState& geo,
                                      const std::vector<OperatorId>& relaxed) const {
  int missing = 0;
  task::StateView view(facts);
  for (OperatorId op : relaxed) {
    const ActionGeometry& a = problem_.actions[op.index()];
    if (a.kind == ActionKind::kMotion) {
      if (!motionPossible(view, geo, op)) ++missing;
    } else if (a.kind == ActionKind::kDecomposition) {
      const int c = problem_.entityOfObject[static_cast<std::size_t>(a.composed)];
      const int po = problem_.positionOfObject[static_cast<std::size_t>(a.objectPosition)];
      bool ok = false;
      for (int u : model_.unitsOf(c))
        for (int g : model_.unit(u).graspNodes)
          ok = ok || model_.placementSatisfies(model_.grasps()[static_cast<std::size_t>(g)].placement, po);
      if (!ok) ++missing;
    }
  }
  return missing;
}

std::optional<std::vector<OperatorId>> HybridHeuristic::planWithNeeds(task::StateView view, const GeoState& geo,
                                                                      std::vector<OperatorId> plan,
                                                                      std::vector<OperatorId>& needy) {
  std::vector<task::FactId> extra;
  std::optional<std::vector<OperatorId>> withNeeds = std::move(plan);
  for (int round = 0; round < tuning::kRequirementRounds && withNeeds; ++round) {
    bool added = false;
    for (OperatorId op : *withNeeds)
      for (const Requirement& req : requirements_[op.index()]) {
        if (!unmet(req, view, geo)) continue;
        if (std::find(needy.begin(), needy.end(), op) == needy.end()) needy.push_back(op);
        task::FactId f;
        if (req.fact) {
          f = *req.fact;
        } else {
          // The cheapest position that takes the object away (costs of the last exploration).
          const auto& away = awayFacts_[static_cast<std::size_t>(req.object)];
          f = away.front();
          for (task::FactId a : away)
            if (ff_.lastFactCost(a) < ff_.lastFactCost(f)) f = a;
        }
        if (std::find(extra.begin(), extra.end(), f) != extra.end()) continue;
        extra.push_back(f);
        added = true;
      }
    if (!added) break;
    ff_.setExtraGoals(extra);
    withNeeds = ff_.relaxedPlan(view);
  }
  if (!extra.empty()) ff_.setExtraGoals({});
  return withNeeds;
}

// When the relaxed plan uses actions the geometry found blocked elsewhere by something a fact or
// a move would take away (requirements), the value is the better of two relaxed plans: one that
// also reaches what they need, one that avoids them.
int HybridHeuristic::value(const std::vector<std::uint64_t>& facts, const GeoState& geo,
                           std::span<const OperatorId> excluded) {
  if (mode_ == HeuristicMode::kNone) return 0;
  const bool hybrid = mode_ == HeuristicMode::kHybrid;
  const task::StateView view(facts);
  auto valueOf = [&](const std::vector<OperatorId>& plan) {
    int h = 0;
    for (OperatorId op : plan) h += problem_.task.isInternal(op) ? 0 : 1;
    if (hybrid) h += connectivityTerm(facts, geo, plan);
    return h;
  };
  if (!excluded.empty()) ff_.setExcludedOperators(excluded);
  auto plan = ff_.relaxedPlan(view);
  int h = plan ? valueOf(*plan) : kDeadEnd;
  if (plan && hybrid && requirementsVersion_ > 0) {
    std::vector<OperatorId> needy;
    auto withNeeds = planWithNeeds(view, geo, *plan, needy);
    if (!needy.empty()) {
      const int hNeeds = withNeeds ? valueOf(*withNeeds) : kDeadEnd;
      std::vector<OperatorId> out(excluded.begin(), excluded.end());
      out.insert(out.end(), needy.begin(), needy.end());
      ff_.setExcludedOperators(out);
      auto around = ff_.relaxedPlan(view);
      const int hAround = around ? valueOf(*around) : kDeadEnd;
      // A requirement is a guess from one blocked attempt: when neither plan exists, the state
      // is not a dead end for it, only dearer (one per action that needs something).
      const int better = std::min(hNeeds, hAround);
      h = better < kDeadEnd ? std::max(h, better) : h + static_cast<int>(needy.size());
    }
  }
  if (!excluded.empty() || requirementsVersion_ > 0) ff_.setExcludedOperators({});
  return h;
}

bool HybridHeuristic::unmet(const Requirement& req, task::StateView facts, const GeoState& geo) const {
  if (req.fact) return !facts.contains(*req.fact);
  const ObjectAt& o = geo.objects[static_cast<std::size_t>(req.object)];
  if (o.holder >= 0 || o.placement != req.placement || geo.absent[static_cast<std::size_t>(req.object)]) return false;
  // Only when a symbolic move takes it away: a position it is not at now, other than `initial`.
  for (task::FactId f : awayFacts_[static_cast<std::size_t>(req.object)])
    if (!facts.contains(f)) return true;
  return false;
}

void HybridHeuristic::learnFrom(const GeoState& geo, OperatorId op, const ActionEvaluation& eval) {
  if (mode_ != HeuristicMode::kHybrid || eval.status != ActionEvaluation::Status::kBlocked) return;
  auto& reqs = requirements_[op.index()];
  for (int k : eval.blockingObjects) {
    const auto kk = static_cast<std::size_t>(k);
    Requirement req;
    if (removingFact_[kk]) {
      req.fact = removingFact_[kk];
    } else if (!awayFacts_[kk].empty() && geo.objects[kk].holder < 0 && geo.objects[kk].placement >= 0) {
      req.object = k;
      req.placement = geo.objects[kk].placement;
    } else {
      continue;
    }
    if (std::find(reqs.begin(), reqs.end(), req) != reqs.end()) continue;
    reqs.push_back(req);
    ++requirementsVersion_;
  }
}

}  // namespace asymov::hybrid
