// What the hybrid search returns: the plan's steps with their geometry resolved (Solution), the
// statistics and roadmap sizes, and, when no plan was found, what stood in the way.
#include <algorithm>

#include "hybrid/planner.hpp"
#include "hybrid/planner_state.hpp"

namespace asymov::hybrid {

namespace {

Snapshot snapshotOf(const GeometricModel& model, const GeoState& g) {
  Snapshot s;
  const geometry::World& w = model.world();
  for (std::size_t i = 0; i < g.robots.size(); ++i) {
    const Unit& un = model.unit(g.robots[i].unit);
    s.robots.push_back({un.robot, model.toVector(un.roadmap->config(g.robots[i].node))});
  }
  for (std::size_t k = 0; k < g.objects.size(); ++k) {
    ObjectWhere o;
    o.object = w.objectIds()[k];
    o.present = !g.absent[k];
    if (g.objects[k].holder >= 0) {
      o.held = true;
      o.holder = w.robotIds()[static_cast<std::size_t>(g.objects[k].holder)];
      o.grasp = g.objects[k].grasp;
    } else if (g.objects[k].placement >= 0) {
      o.pose = model.placements()[static_cast<std::size_t>(g.objects[k].placement)].pose;
    }
    s.objects.push_back(o);
  }
  return s;
}

}  // namespace

Solution HybridPlanner::solutionOf(std::size_t s) const {
  const State& st = *states_.at(s);
  return solutionOf(st.history, st.geo);
}

Solution HybridPlanner::solutionOf(const History& history, const GeoState& finalGeo) const {
  const task::Task& task = problem_->task;
  const geometry::World& w = model_->world();
  Solution out;
  for (const auto& stepPtr : history) {
    const Step& step = *stepPtr;
    // An internal action (the grounder's reaching of a disjunctive goal) is no step of the plan:
    // it changes no geometry and no domain action has its name (validate-plan would reject it).
    if (task.isInternal(step.op)) continue;
    SolutionStep o;
    o.op = step.op.value();
    o.label = task.operatorName(step.op);
    o.kind = step.kind;
    if (step.robotIndex >= 0) o.robot = w.robotIds()[static_cast<std::size_t>(step.robotIndex)];
    o.before = snapshotOf(*model_, step.before);
    if (step.kind == ActionKind::kMotion) {
      const Unit& un = model_->unit(step.path.unit);
      o.mover = un.robot;
      for (motion::NodeId n : step.path.nodes) o.path.push_back(model_->toVector(un.roadmap->config(n)));
      // The approach nodes at either end, and the node where each approach ends.
      auto onApproach = [&](motion::NodeId n) { return un.roadmap->node(n).role == motion::NodeRole::kApproach; };
      const std::vector<motion::NodeId>& nodes = step.path.nodes;
      while (o.keepStart + 1 < nodes.size() && onApproach(nodes[o.keepStart])) ++o.keepStart;
      while (o.keepEnd + 1 < nodes.size() && onApproach(nodes[nodes.size() - 1 - o.keepEnd])) ++o.keepEnd;
    } else if (step.robotIndex >= 0) {
      const RobotAt& at = step.before.robots[static_cast<std::size_t>(step.robotIndex)];
      o.mover = model_->unit(at.unit).robot;
    }
    if (step.kind == ActionKind::kComposition || step.kind == ActionKind::kDecomposition) {
      const PlacementRecord& p = model_->placements()[static_cast<std::size_t>(step.placement)];
      o.object = p.object;
      o.grasp = step.grasp;
      o.objectPose = p.pose;
    }
    for (task::FactId f : task.preconditions(step.op)) o.preconditions.push_back(static_cast<std::uint32_t>(f.value()));
    for (int e = 0; e < task.numEffects(step.op); ++e) {
      task::EffectView ev = task.effect(step.op, e);
      (ev.isAdd ? o.adds : o.deletes).push_back(static_cast<std::uint32_t>(ev.fact.value()));
    }
    out.steps.push_back(std::move(o));
  }
  out.final = snapshotOf(*model_, finalGeo);
  return out;
}

void HybridPlanner::fillResult(PlannerResult& result, const std::optional<Reached>& plan) const {
  result.stats = stats_;
  result.stats.collisionChecks = model_->collisionChecks();
  for (std::size_t u = 0; u < model_->unitCount(); ++u) {
    const Unit& un = model_->unit(static_cast<int>(u));
    result.roadmaps.push_back(
        {un.name, un.roadmap->nodeCount(), un.roadmap->edgeCount(), un.roadmap->componentCount()});
  }
  if (!plan) {
    result.status = PlannerStatus::kLimit;
    result.explanation = explain();
    return;
  }
  result.status = stats_.planCertified ? PlannerStatus::kSolved : PlannerStatus::kSolvedUncertified;
  result.solution = solutionOf(plan->history, plan->geo);
  for (const auto& st : result.solution->steps) result.plan.push_back(st.label);
}

std::vector<std::string> HybridPlanner::explain() const {
  std::vector<std::string> out;
  const task::Task& task = problem_->task;
  for (task::FactId g : task.goal())
    if (!reached_.empty() && !reached_[g.index()]) out.push_back("goal " + task.factName(g) + " was never reached");
  auto top = [](const std::map<std::string, std::size_t>& m) {
    std::vector<std::pair<std::size_t, std::string>> v;
    for (const auto& [k, n] : m) v.push_back({n, k});
    std::sort(v.rbegin(), v.rend());
    if (v.size() > 5) v.resize(5);
    return v;
  };
  for (const auto& [n, why] : top(disconnections_))
    out.push_back("disconnected: " + why + " (" + std::to_string(n) + " times)");
  for (const auto& [n, who] : top(applier_->blockerCounts()))
    out.push_back("motions blocked by " + who + " (" + std::to_string(n) + " times)");
  // Where no grasp∩placement node was ever found, although learning tried: the robot may not
  // reach a placement there (its kinematics, the surface's size, the grasps), or each one it
  // reached collided with the static world.
  // (Units of fixed placements only look for other configurations where some may exist.)
  for (const LearningUnit& lu : model_->learningUnits())
    if (lu.kind == LearningUnit::Kind::kGraspPlacement && lu.calls > 0 && lu.useful == 0 &&
        !model_->atFixedPlacement(lu))
      out.push_back("no node of " + lu.name + " in " + std::to_string(lu.calls) +
                    " learning actions: the robot may not reach a placement there, or each one it reached collides");
  return out;
}

}  // namespace asymov::hybrid
