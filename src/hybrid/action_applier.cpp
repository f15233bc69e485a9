#include "hybrid/action_applier.hpp"

#include <algorithm>

#include "task/state_registry.hpp"

namespace asymov::hybrid {

using motion::NodeId;
using task::OperatorId;
using Status = ActionEvaluation::Status;

ActionApplier::ActionApplier(const HybridProblem& problem, GeometricModel& model, const PlannerOptions& options,
                             Rng& rng, PlannerStats& stats)
    : problem_(problem), model_(model), options_(options), rng_(rng), stats_(stats) {}

void ActionApplier::setInitial(std::vector<std::uint64_t> facts, GeoState geo) {
  initialFacts_ = std::move(facts);
  initialGeo_ = std::move(geo);
}

std::optional<Reached> ActionApplier::apply(const History& history, const GeoState& geo,
                                            const std::vector<std::uint64_t>& facts, OperatorId op,
                                            ActionEvaluation& eval, bool adapt, Target target) {
  const ActionGeometry& a = problem_.actions[op.index()];
  Draft d;
  d.step.op = op;
  d.step.kind = a.kind;
  d.step.before = geo;
  d.out.facts.assign(facts.size(), 0);
  task::applyOperator(problem_.task, op, task::StateView(facts), d.out.facts);
  d.step.factsAfter = d.out.facts;
  d.out.geo = geo;
  eval.status = Status::kApplicable;
  eval.why.clear();
  switch (a.kind) {
    case ActionKind::kSymbolic: return applySymbolic(d, history, geo, eval);
    case ActionKind::kMotion: return applyMotion(d, history, geo, eval, adapt, target);
    case ActionKind::kComposition: return applyComposition(d, history, geo, eval, adapt);
    case ActionKind::kDecomposition: return applyDecomposition(d, history, geo, eval, adapt);
  }
  return std::nullopt;
}

std::optional<Reached> ActionApplier::finish(Draft& d, const History& history, double cost, ActionEvaluation& eval) {
  d.out.history = history;
  d.out.history.push_back(std::make_shared<const Step>(std::move(d.step)));
  d.out.cost = cost;
  eval.cost = cost;
  model_.applyEffects(d.out.geo, task::StateView(d.out.facts));
  return std::optional<Reached>(std::move(d.out));
}

// A purely symbolic action: the geometry changes only through the links' effects (a door's body
// goes away or comes back), and an obstacle that comes back must not come back on something.
std::optional<Reached> ActionApplier::applySymbolic(Draft& d, const History& history, const GeoState& geo,
                                                    ActionEvaluation& eval) {
  for (int obj : problem_.task.operatorArguments(d.step.op)) {
    const EntityId e = problem_.entityOfObject[static_cast<std::size_t>(obj)];
    if (e.valid() && problem_.entity(e).kind == io::EntityKind::kRobot) {
      d.step.robotIndex = model_.robotIndex(problem_.entity(e).robot);
      break;
    }
  }
  const ActionAnswer answer = appear(model_, geo, task::StateView(d.out.facts));
  if (!answer.free()) {
    eval.status = Status::kBlocked;
    eval.why = "'" + model_.world().robot(model_.world().objectIds()[static_cast<std::size_t>(answer.object)]).name() +
               "' would appear on something";
    return std::nullopt;
  }
  return finish(d, history, 1.0, eval);
}

// A motion of one robot (or composed robot) in its roadmap, from its node to a node of the
// target position connected to it (the accessibility list), validated against the others.
std::optional<Reached> ActionApplier::applyMotion(Draft& d, const History& history, const GeoState& geo,
                                                  ActionEvaluation& eval, bool adapt, Target target) {
  const ActionGeometry& a = problem_.actions[d.step.op.index()];
  const EntityId e = problem_.entityOfObject[static_cast<std::size_t>(a.entity)];
  const PositionId p2 = problem_.positionOfObject[static_cast<std::size_t>(a.to)];
  const int r = model_.robotIndex(problem_.entity(e).robot);
  d.step.robotIndex = r;
  d.step.position = p2;
  const RobotAt at = geo.robots[static_cast<std::size_t>(r)];
  if (model_.unit(at.unit).entity != e) {
    eval.status = Status::kInvalid;
    eval.why = "the geometric state does not hold " + problem_.entity(e).name;
    return std::nullopt;
  }
  ActionAnswer answer = moveTo(model_, geo, r, p2, target == Target::kRandomNode ? &rng_ : nullptr);
  if (answer.verdict == ActionAnswer::Verdict::kNotConnected || answer.verdict == ActionAnswer::Verdict::kNoNode) {
    // Pending on a merge when the position has nodes elsewhere in the roadmap; otherwise
    // (none at all yet, or none can exist now) re-tried when the roadmaps have changed.
    eval.status = answer.verdict == ActionAnswer::Verdict::kNotConnected ? Status::kPending : Status::kBlocked;
    eval.why =
        model_.unit(at.unit).name + ": no node of " + problem_.position(p2).links->name + " connected to where it is";
    return std::nullopt;
  }
  const Blockers& blockers = answer.blockers;
  if (!answer.free() && adapt && options_.adaptBlockers) {
    // Adaptation (§5.4): re-instantiate the position of what blocks.
    const OperatorId op = d.step.op;
    auto retry = [&](const Reached& w, ActionEvaluation& ev) {
      return apply(w.history, w.geo, w.facts, op, ev, false);
    };
    if (auto done = adaptBlockers(history, geo, blockers.objects, blockers.robots, retry, eval)) return done;
  }
  if (!answer.free()) {
    eval.status = Status::kBlocked;
    eval.blockingRobots = blockers.robots;
    eval.blockingObjects = blockers.objects;
    eval.why = model_.unit(at.unit).name + " to " + problem_.position(p2).links->name + " blocked by";
    for (const auto& n : blockers.names) eval.why += " " + n;
    // Nothing named: the lazy search ran out of searches, or the earlier verdicts of several
    // bodies together cut every path (none of them alone does, so none is named).
    if (blockers.names.empty()) eval.why += blockers.searchLimited ? " the search limit" : " several bodies together";
    ++stats_.blockedMotions;
    for (const auto& n : blockers.names) ++blockerCounts_[n];
    return std::nullopt;
  }
  d.out.geo = std::move(answer.next);
  const double cost = 1.0 + answer.path->length / options_.costScale;
  d.step.path = std::move(*answer.path);
  return finish(d, history, cost, eval);
}

// A robot at a grasp∩placement node of a resting object takes it: it moves to the same
// configuration in the composition's transfer roadmap of that grasp.
std::optional<Reached> ActionApplier::applyComposition(Draft& d, const History& history, const GeoState& geo,
                                                       ActionEvaluation& eval, bool adapt) {
  const ActionGeometry& a = problem_.actions[d.step.op.index()];
  const EntityId re = problem_.entityOfObject[static_cast<std::size_t>(a.robot)];
  const EntityId oe = problem_.entityOfObject[static_cast<std::size_t>(a.object)];
  const int r = model_.robotIndex(problem_.entity(re).robot);
  const int k = model_.objectIndex(problem_.entity(oe).robot);
  d.step.robotIndex = r;
  const ObjectAt ob = geo.objects[static_cast<std::size_t>(k)];
  const Unit& un = model_.unit(geo.robots[static_cast<std::size_t>(r)].unit);
  const EntityId ce = problem_.entityOfObject[static_cast<std::size_t>(a.composed)];
  ActionAnswer answer = take(model_, geo, r, k, ce);
  if (answer.verdict == ActionAnswer::Verdict::kMisplaced) {
    if (!adapt || ob.holder >= 0) {
      eval.status = Status::kBlocked;
      eval.why = un.name + " does not hold a grasp of " + problem_.entity(oe).name + " where it rests";
      return std::nullopt;
    }
    // Progressive instantiation: choose another node of the robot's last position.
    auto accept = [&](int u, NodeId n) {
      const int gg = model_.graspAt(u, n);
      return gg >= 0 && model_.grasps()[static_cast<std::size_t>(gg)].placement == ob.placement &&
             model_.grasps()[static_cast<std::size_t>(gg)].transitUnit == u;
    };
    auto re2 = reinstantiate(history, r, accept);
    if (!re2) {
      eval.status = Status::kBlocked;
      eval.why = un.name + ": no grasp of " + problem_.entity(oe).name + " reachable";
      return std::nullopt;
    }
    ++stats_.reinstantiations;
    return apply(re2->history, re2->geo, re2->facts, d.step.op, eval, false);
  }
  if (answer.verdict == ActionAnswer::Verdict::kSupporting) {
    eval.status = Status::kBlocked;
    eval.blockingObjects = {answer.object};
    eval.why = problem_.entity(oe).name + " cannot be taken: '" +
               model_.world().robot(model_.world().objectIds()[static_cast<std::size_t>(answer.object)]).name() +
               "' rests on it";
    return std::nullopt;
  }
  if (answer.verdict == ActionAnswer::Verdict::kMismatch) {
    eval.status = Status::kInvalid;
    eval.why = "grasp roadmap mismatch";
    return std::nullopt;
  }
  if (answer.verdict == ActionAnswer::Verdict::kBlocked) {
    eval.status = Status::kBlocked;
    eval.why =
        model_.unit(answer.next.robots[static_cast<std::size_t>(r)].unit).name + " collides where it takes the object";
    return std::nullopt;
  }
  d.out.geo = std::move(answer.next);
  d.step.placement = answer.placement;
  d.step.grasp = answer.grasp;
  return finish(d, history, 1.0, eval);
}

// A composed robot at a grasp∩placement node whose placement satisfies the object's position
// leaves the object there: the robot goes back to the same configuration in its transit roadmap.
std::optional<Reached> ActionApplier::applyDecomposition(Draft& d, const History& history, const GeoState& geo,
                                                         ActionEvaluation& eval, bool adapt) {
  const ActionGeometry& a = problem_.actions[d.step.op.index()];
  const EntityId ce = problem_.entityOfObject[static_cast<std::size_t>(a.composed)];
  const EntityId oe = problem_.entityOfObject[static_cast<std::size_t>(a.object)];
  const PositionId po = problem_.positionOfObject[static_cast<std::size_t>(a.objectPosition)];
  const int r = model_.robotIndex(problem_.entity(ce).robot);
  const int k = model_.objectIndex(problem_.entity(oe).robot);
  d.step.robotIndex = r;
  d.step.position = po;
  ActionAnswer answer = leave(model_, geo, r, k, po);
  if (answer.free()) {
    d.out.geo = std::move(answer.next);
    d.step.placement = answer.placement;
    d.step.grasp = answer.grasp;
    return finish(d, history, 1.0, eval);
  }
  if (!adapt) {
    eval.status = Status::kBlocked;
    eval.why = model_.unit(geo.robots[static_cast<std::size_t>(r)].unit).name +
               " is not where it can leave the object at " + problem_.position(po).links->name;
    return std::nullopt;
  }
  return adaptDecomposition(history, geo, d.step.op, r, po, eval);
}

// Progressive instantiation of a place (§4.3): another node of the composition's position, one
// where the object's placement satisfies the position it is left at; when every such node is
// blocked, what blocks is re-instantiated itself (§5.4) and the carrier's node chosen again.
std::optional<Reached> ActionApplier::adaptDecomposition(const History& history, const GeoState& geo, OperatorId op,
                                                         int r, PositionId po, ActionEvaluation& eval) {
  const std::string& unitName = model_.unit(geo.robots[static_cast<std::size_t>(r)].unit).name;
  auto accept = [&](int u, NodeId n) {
    const int gg = model_.graspAt(u, n);
    if (gg < 0 || model_.grasps()[static_cast<std::size_t>(gg)].transferUnit != u) return false;
    const int placement = model_.grasps()[static_cast<std::size_t>(gg)].placement;
    return model_.placementSatisfies(placement, po) && model_.supported(placement, geo);
  };
  bool noCandidate = false;
  Blockers blockers;
  auto re2 = reinstantiate(history, r, accept, &noCandidate, &blockers);
  if (re2) {
    ++stats_.reinstantiations;
    return apply(re2->history, re2->geo, re2->facts, op, eval, false);
  }
  // Pending on a merge when no node of the position is reachable yet; blocked when some are but
  // none could be reached without collision.
  const std::string& where = problem_.position(po).links->name;
  eval.status = noCandidate ? Status::kPending : Status::kBlocked;
  eval.why = noCandidate ? unitName + ": no node reachable where the object can be left at " + where
                         : unitName + ": every node tried where the object can be left at " + where + " is blocked";
  if (noCandidate) return std::nullopt;
  if (options_.adaptBlockers) {
    std::vector<int> robots, objects;
    for (int j : blockers.robots)
      if (j != r && std::find(robots.begin(), robots.end(), j) == robots.end()) robots.push_back(j);
    for (int j : blockers.objects)
      if (std::find(objects.begin(), objects.end(), j) == objects.end()) objects.push_back(j);
    ActionEvaluation ev;
    auto retry = [&](const Reached& w, ActionEvaluation& e2) {
      auto re3 = reinstantiate(w.history, r, accept);
      if (!re3) return std::optional<Reached>();
      return apply(re3->history, re3->geo, re3->facts, op, e2, false);
    };
    if (auto done = adaptBlockers(history, geo, objects, robots, retry, ev)) {
      ++stats_.reinstantiations;
      eval = ev;
      return done;
    }
  }
  eval.blockingRobots = blockers.robots;
  eval.blockingObjects = blockers.objects;
  if (!blockers.names.empty()) eval.why += " by";
  for (const auto& n : blockers.names) eval.why += " " + n;
  return std::nullopt;
}

}  // namespace asymov::hybrid
