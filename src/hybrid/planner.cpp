#include "hybrid/planner.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <string>

#include "core/timer.hpp"
#include "task/state_registry.hpp"

namespace asymov::hybrid {

using motion::NodeId;
using task::OperatorId;
using K = io::PositionSpec::Kind;

const char* toString(HeuristicMode mode) {
  switch (mode) {
    case HeuristicMode::kHybrid: return "hybrid";
    case HeuristicMode::kSymbolic: return "symbolic";
    case HeuristicMode::kNone: return "none";
  }
  return "?";
}
const char* toString(Strategy strategy) {
  switch (strategy) {
    case Strategy::kPlan: return "plan";
    case Strategy::kUniform: return "uniform";
    case Strategy::kAuto: return "auto";
  }
  return "?";
}
std::optional<HeuristicMode> heuristicModeFromName(const std::string& name) {
  for (auto m : {HeuristicMode::kHybrid, HeuristicMode::kSymbolic, HeuristicMode::kNone})
    if (name == toString(m)) return m;
  return std::nullopt;
}
std::optional<Strategy> strategyFromName(const std::string& name) {
  for (auto s : {Strategy::kPlan, Strategy::kUniform, Strategy::kAuto})
    if (name == toString(s)) return s;
  return std::nullopt;
}
const char* toString(PlannerResult::Status status) {
  switch (status) {
    case PlannerResult::Status::kSolved: return "solved";
    case PlannerResult::Status::kLimit: return "limit";
    case PlannerResult::Status::kUnsolvable: return "unsolvable";
  }
  return "?";
}

// One action of a state's history, with its geometry.
struct HybridPlanner::Step {
  OperatorId op;
  ActionKind kind = ActionKind::kSymbolic;
  int robotIndex = -1;
  int position = -1;   // motion: the target position; decomposition: the object's position
  MotionPath path;     // motion
  int placement = -1;  // composition: taken from; decomposition: left at
  int grasp = -1;
  GeoState before;
  std::vector<std::uint64_t> factsAfter;
};

struct HybridPlanner::Replayed {
  History history;
  GeoState geo;
  std::vector<std::uint64_t> facts;
  double cost = 0.0;
};

struct HybridPlanner::Option {
  OperatorId op;
  Evaluation eval;
  std::uint64_t version = 0;
  bool woken = false;
  bool evaluated = false;
  std::optional<Replayed> result;
  int h = 0;
  std::uint64_t hVersion = 0;  // requirementsVersion_ when h was computed
};

struct HybridPlanner::State {
  std::vector<std::uint64_t> facts;
  GeoState geo;
  History history;
  std::size_t parent = 0;
  int h = 0;                         // the heuristic, refined once the state's actions are evaluated
  int h0 = 0;                        // the heuristic before its actions were evaluated
  std::vector<OperatorId> excluded;  // the actions the refined heuristic leaves out
  std::uint64_t hVersion = 0;        // requirementsVersion_ when h0 and h were computed
  bool evaluated = false;
  bool left = false;  // its history crosses a condemned edge (leaveCondemned)
  std::vector<Option> options;
};

namespace {

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  return h;
}

std::uint64_t factsHash(const std::vector<std::uint64_t>& facts) {
  std::uint64_t h = 1469598103934665603ull;
  for (auto w : facts) h = mix(h, w);
  return h;
}

std::uint64_t hashOf(const std::vector<std::uint64_t>& facts, const GeoState& g) {
  std::uint64_t h = factsHash(facts);
  for (const auto& r : g.robots)
    h = mix(mix(h, static_cast<std::uint64_t>(r.unit)), static_cast<std::uint64_t>(r.node.value()));
  for (const auto& o : g.objects)
    h = mix(mix(mix(h, static_cast<std::uint64_t>(o.placement + 7)), static_cast<std::uint64_t>(o.holder + 7)),
            static_cast<std::uint64_t>(o.grasp + 7));
  for (bool a : g.absent) h = mix(h, a);
  return h;
}

constexpr int kDead = INT_MAX / 4;

}  // namespace

HybridPlanner::HybridPlanner(const HybridProblem& problem, PlannerOptions options)
    : problem_(&problem),
      options_(std::move(options)),
      rng_(options_.seed),
      successors_(problem.task),
      ff_(problem.task, task::CostType::kUnit) {
  Timer t;
  GeometricOptions g = options_.geometry;
  g.seed = options_.seed;
  model_ = std::make_unique<GeometricModel>(problem, g);
  for (std::size_t u = 0; u < model_->unitCount(); ++u) {
    const int unit = static_cast<int>(u);
    model_->unit(unit).roadmap->addMergeListener(
        [this, unit](motion::ComponentId a, motion::ComponentId b, motion::ComponentId) { onMerge(unit, a, b); });
  }
  requirements_.resize(static_cast<std::size_t>(problem.task.numOperators()));
  const auto& objectIds = model_->world().objectIds();
  awayFacts_.resize(objectIds.size());
  removingFact_.resize(objectIds.size());
  for (int f = 0; f < problem.task.numFacts(); ++f) {
    auto [e, p] = problem.onFacts[static_cast<std::size_t>(f)];
    if (e < 0 || problem.entity(e).kind != io::EntityKind::kObject) continue;
    const int k = model_->objectIndex(problem.entity(e).robot);
    if (k >= 0 && problem.position(p).links->at.kind != K::kInitial)
      awayFacts_[static_cast<std::size_t>(k)].push_back(task::FactId(f));
  }
  for (const EffectInfo& e : problem.effects) {
    const int k = model_->objectIndex(e.object);
    // Only an obstacle that a fact becoming true removes is a goal the relaxation can reach.
    if (k >= 0 && e.fact && !e.links->presentWhile) removingFact_[static_cast<std::size_t>(k)] = e.fact;
  }
  stats_.setupSeconds = t.seconds();
  if (const char* env = std::getenv("ASYMOV_TRACE")) trace_ = std::atoi(env);
}

HybridPlanner::~HybridPlanner() = default;

const GeoState& HybridPlanner::geoState(std::size_t s) const { return states_.at(s)->geo; }

int HybridPlanner::heuristicOf(std::size_t s) {
  State& st = *states_.at(s);
  refineHeuristic(st);
  return st.h;
}

bool HybridPlanner::isGoal(std::size_t s) const {
  task::StateView v(states_.at(s)->facts);
  return v.containsAll(problem_->task.goal());
}

std::size_t HybridPlanner::wokenStates() const {
  std::size_t n = 0;
  for (const auto& st : states_)
    for (const auto& o : st->options)
      if (o.woken) {
        ++n;
        break;
      }
  return n;
}

void HybridPlanner::onMerge(int unit, motion::ComponentId a, motion::ComponentId b) {
  for (motion::ComponentId c : {a, b}) {
    auto it = pending_.find({unit, c.value()});
    if (it == pending_.end()) continue;
    for (auto [s, op] : it->second) {
      for (Option& o : states_[s]->options) {
        if (o.op.value() != op || o.eval.status != Evaluation::Status::kPending || o.woken) continue;
        o.woken = true;
        ++stats_.pendingWoken;
        woken_.push_back(s);
      }
    }
    pending_.erase(it);
  }
}

std::vector<OperatorId> HybridPlanner::relaxedPlanOf(const std::vector<std::uint64_t>& facts) {
  auto plan = ff_.relaxedPlan(task::StateView(facts));
  return plan ? *plan : std::vector<OperatorId>{};
}

int HybridPlanner::connectivityTerm(const std::vector<std::uint64_t>& facts, const GeoState& geo,
                                    const std::vector<OperatorId>& relaxed) {
  int missing = 0;
  task::StateView view(facts);
  for (OperatorId op : relaxed) {
    const ActionGeometry& a = problem_->actions[op.index()];
    if (a.kind == ActionKind::kMotion) {
      const int e = problem_->entityOfObject[static_cast<std::size_t>(a.entity)];
      const int p2 = problem_->positionOfObject[static_cast<std::size_t>(a.to)];
      const int r = model_->robotIndex(problem_->entity(e).robot);
      const RobotAt& at = geo.robots[static_cast<std::size_t>(r)];
      bool here = model_->unit(at.unit).entity == e && view.containsAll(problem_->task.preconditions(op));
      bool ok = false;
      if (here) {
        auto acc = model_->accessible(at.unit, at.node, p2, geo);
        ok = std::any_of(acc.begin(), acc.end(), [&](NodeId n) { return n != at.node; });
      } else {
        for (int u : model_->unitsOf(e)) ok = ok || model_->anyNodeSatisfies(u, p2, geo);
      }
      if (!ok) ++missing;
    } else if (a.kind == ActionKind::kDecomposition) {
      const int c = problem_->entityOfObject[static_cast<std::size_t>(a.composed)];
      const int po = problem_->positionOfObject[static_cast<std::size_t>(a.objectPosition)];
      bool ok = false;
      for (int u : model_->unitsOf(c))
        for (int g : model_->unit(u).graspNodes)
          ok = ok || model_->placementSatisfies(model_->grasps()[static_cast<std::size_t>(g)].placement, po);
      if (!ok) ++missing;
    }
  }
  return missing;
}

// The hybrid heuristic: the relaxed plan's length plus its geometric steps the roadmaps cannot
// do now. When that plan uses actions the geometry found blocked elsewhere by something a fact
// or a move would take away (requirements), the value is the better of two relaxed plans: one
// that also reaches what they need (the door open, the box away), one that avoids them.
int HybridPlanner::heuristic(const std::vector<std::uint64_t>& facts, const GeoState& geo,
                             std::span<const OperatorId> excluded) {
  if (options_.heuristic == HeuristicMode::kNone) return 0;
  const bool hybrid = options_.heuristic == HeuristicMode::kHybrid;
  const task::StateView view(facts);
  auto value = [&](const std::vector<OperatorId>& plan) {
    int h = 0;
    for (OperatorId op : plan) h += problem_->task.isInternal(op) ? 0 : 1;
    if (hybrid) h += connectivityTerm(facts, geo, plan);
    return h;
  };
  if (!excluded.empty()) ff_.setExcludedOperators(excluded);
  auto plan = ff_.relaxedPlan(view);
  int h = plan ? value(*plan) : kDead;
  if (plan && hybrid && requirementsVersion_ > 0) {
    std::vector<task::FactId> extra;
    std::vector<OperatorId> needy;
    std::optional<std::vector<OperatorId>> withNeeds = plan;
    for (int round = 0; round < 3 && withNeeds; ++round) {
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
    if (!needy.empty()) {
      const int hNeeds = withNeeds ? value(*withNeeds) : kDead;
      std::vector<OperatorId> out(excluded.begin(), excluded.end());
      out.insert(out.end(), needy.begin(), needy.end());
      ff_.setExcludedOperators(out);
      auto around = ff_.relaxedPlan(view);
      const int hAround = around ? value(*around) : kDead;
      // A requirement is a guess from one blocked attempt: when neither plan exists, the state
      // is not a dead end for it, only dearer (one per action that needs something).
      const int better = std::min(hNeeds, hAround);
      h = better < kDead ? std::max(h, better) : h + static_cast<int>(needy.size());
    }
  }
  if (!excluded.empty() || requirementsVersion_ > 0) ff_.setExcludedOperators({});
  return h;
}

bool HybridPlanner::unmet(const Requirement& req, task::StateView facts, const GeoState& geo) const {
  if (req.fact) return !facts.contains(*req.fact);
  const ObjectAt& o = geo.objects[static_cast<std::size_t>(req.object)];
  if (o.holder >= 0 || o.placement != req.placement || geo.absent[static_cast<std::size_t>(req.object)]) return false;
  // Only when a symbolic move takes it away: a position it is not at now, other than `initial`.
  for (task::FactId f : awayFacts_[static_cast<std::size_t>(req.object)])
    if (!facts.contains(f)) return true;
  return false;
}

// A blocked action teaches the hybrid heuristic what it needs first: for each object named in
// its way, the fact that removes it (a door: its fact in the links effects) or, for an object
// resting where it can be moved from, the object away from that placement.
void HybridPlanner::learnRequirements(const State& st, const Option& o) {
  if (options_.heuristic != HeuristicMode::kHybrid || o.eval.status != Evaluation::Status::kBlocked) return;
  auto& reqs = requirements_[o.op.index()];
  for (int k : o.eval.blockingObjects) {
    const auto kk = static_cast<std::size_t>(k);
    Requirement req;
    if (removingFact_[kk]) {
      req.fact = removingFact_[kk];
    } else if (!awayFacts_[kk].empty() && st.geo.objects[kk].holder < 0 && st.geo.objects[kk].placement >= 0) {
      req.object = k;
      req.placement = st.geo.objects[kk].placement;
    } else {
      continue;
    }
    if (std::find(reqs.begin(), reqs.end(), req) != reqs.end()) continue;
    reqs.push_back(req);
    ++requirementsVersion_;
  }
}

// ---------------------------------------------------------------- applying actions

std::optional<HybridPlanner::Replayed> HybridPlanner::applyGeometric(const History& history, const GeoState& geo,
                                                                     const std::vector<std::uint64_t>& facts,
                                                                     OperatorId op, Evaluation& eval, bool adapt) {
  const task::Task& task = problem_->task;
  const ActionGeometry& a = problem_->actions[op.index()];
  Step step;
  step.op = op;
  step.kind = a.kind;
  step.before = geo;
  Replayed out;
  out.facts.assign(facts.size(), 0);
  task::applyOperator(task, op, task::StateView(facts), out.facts);
  step.factsAfter = out.facts;
  out.geo = geo;
  eval.status = Evaluation::Status::kApplicable;
  eval.why.clear();

  auto finish = [&](double cost) {
    out.history = history;
    out.history.push_back(std::make_shared<const Step>(std::move(step)));
    out.cost = cost;
    eval.cost = cost;
    model_->applyEffects(out.geo, task::StateView(out.facts));
    return std::optional<Replayed>(std::move(out));
  };

  switch (a.kind) {
    case ActionKind::kSymbolic: {
      for (int obj : task.operatorArguments(op)) {
        int e = problem_->entityOfObject[static_cast<std::size_t>(obj)];
        if (e >= 0 && problem_->entity(e).kind == io::EntityKind::kRobot) {
          step.robotIndex = model_->robotIndex(problem_->entity(e).robot);
          break;
        }
      }
      GeoState next = geo;
      model_->applyEffects(next, task::StateView(out.facts));
      // An obstacle that appears must not appear on someone.
      for (std::size_t k = 0; k < next.absent.size(); ++k) {
        if (geo.absent[k] && !next.absent[k] && !model_->placementFree(next.objects[k].placement, next, -1)) {
          eval.status = Evaluation::Status::kBlocked;
          eval.why = "'" + model_->world().robot(model_->world().objectIds()[k]).name() + "' would appear on something";
          return std::nullopt;
        }
      }
      return finish(1.0);
    }
    case ActionKind::kMotion: {
      const int e = problem_->entityOfObject[static_cast<std::size_t>(a.entity)];
      const int p2 = problem_->positionOfObject[static_cast<std::size_t>(a.to)];
      const int r = model_->robotIndex(problem_->entity(e).robot);
      step.robotIndex = r;
      step.position = p2;
      const RobotAt at = geo.robots[static_cast<std::size_t>(r)];
      if (model_->unit(at.unit).entity != e) {
        eval.status = Evaluation::Status::kInvalid;
        eval.why = "the geometric state does not hold " + problem_->entity(e).name;
        return std::nullopt;
      }
      std::vector<NodeId> targets = model_->accessible(at.unit, at.node, p2, geo);
      targets.erase(std::remove(targets.begin(), targets.end(), at.node), targets.end());
      if (targets.empty()) {
        bool anywhere = model_->anyNodeSatisfies(at.unit, p2, geo);
        // Pending on a merge when the position has nodes elsewhere in the roadmap; otherwise
        // (none at all yet, or none can exist now) re-tried when the roadmaps have changed.
        eval.status = anywhere ? Evaluation::Status::kPending : Evaluation::Status::kBlocked;
        eval.why = model_->unit(at.unit).name + ": no node of " + problem_->position(p2).links->name +
                   " connected to where it is";
        return std::nullopt;
      }
      std::vector<std::string> names;
      std::vector<int> objects, robots;
      std::optional<MotionPath> path;
      if (randomTarget_ && targets.size() > 1) {
        // A variant: another node of the accessibility list than the nearest (§5: the chosen
        // node is one of the list; drawing it keeps the search complete with fixed roadmaps).
        const NodeId pick[1] = {targets[rng_.below(targets.size())]};
        path = model_->validPath(at.unit, at.node, pick, geo);
      }
      bool searchLimited = false;
      if (!path) path = model_->validPath(at.unit, at.node, targets, geo, &names, &objects, &robots, &searchLimited);
      if (!path && adapt && options_.adaptBlockers) {
        // Adaptation (§5.4): re-instantiate the position of what blocks.
        auto done = adaptBlockers(
            history, geo, objects, robots,
            [&](const Replayed& w, Evaluation& ev) { return applyGeometric(w.history, w.geo, w.facts, op, ev, false); },
            eval);
        if (done) return done;
      }
      if (!path) {
        eval.status = Evaluation::Status::kBlocked;
        eval.blockingRobots = robots;
        eval.blockingObjects = objects;
        eval.why = model_->unit(at.unit).name + " to " + problem_->position(p2).links->name + " blocked by";
        for (const auto& n : names) eval.why += " " + n;
        // Nothing named: the lazy search ran out of searches, or the earlier verdicts of several
        // bodies together cut every path (none of them alone does, so none is named).
        if (names.empty()) eval.why += searchLimited ? " the search limit" : " several bodies together";
        ++stats_.blockedMotions;
        for (const auto& n : names) ++blockers_[n];
        return std::nullopt;
      }
      out.geo.robots[static_cast<std::size_t>(r)].node = path->nodes.back();
      const double cost = 1.0 + path->length / options_.costScale;
      step.path = std::move(*path);
      return finish(cost);
    }
    case ActionKind::kComposition: {
      const int re = problem_->entityOfObject[static_cast<std::size_t>(a.robot)];
      const int oe = problem_->entityOfObject[static_cast<std::size_t>(a.object)];
      const int r = model_->robotIndex(problem_->entity(re).robot);
      const int k = model_->objectIndex(problem_->entity(oe).robot);
      step.robotIndex = r;
      const RobotAt at = geo.robots[static_cast<std::size_t>(r)];
      const ObjectAt ob = geo.objects[static_cast<std::size_t>(k)];
      const Unit& un = model_->unit(at.unit);
      int g = at.node.index() < un.nodeGrasp.size() ? un.nodeGrasp[at.node.index()] : -1;
      bool fits = g >= 0 && ob.holder < 0 && model_->grasps()[static_cast<std::size_t>(g)].placement == ob.placement;
      if (!fits) {
        if (!adapt || ob.holder >= 0) {
          eval.status = Evaluation::Status::kBlocked;
          eval.why = un.name + " does not hold a grasp of " + problem_->entity(oe).name + " where it rests";
          return std::nullopt;
        }
        // Progressive instantiation: choose another node of the robot's last position.
        auto accept = [&](int u, NodeId n) {
          const Unit& uu = model_->unit(u);
          int gg = n.index() < uu.nodeGrasp.size() ? uu.nodeGrasp[n.index()] : -1;
          return gg >= 0 && model_->grasps()[static_cast<std::size_t>(gg)].placement == ob.placement;
        };
        auto re2 = reinstantiate(history, r, accept);
        if (!re2) {
          eval.status = Evaluation::Status::kBlocked;
          eval.why = un.name + ": no grasp of " + problem_->entity(oe).name + " reachable";
          return std::nullopt;
        }
        ++stats_.reinstantiations;
        return applyGeometric(re2->history, re2->geo, re2->facts, op, eval, false);
      }
      const GraspRecord& gr = model_->grasps()[static_cast<std::size_t>(g)];
      const int ce = problem_->entityOfObject[static_cast<std::size_t>(a.composed)];
      if (model_->unit(gr.transferUnit).entity != ce) {
        eval.status = Evaluation::Status::kInvalid;
        eval.why = "grasp roadmap mismatch";
        return std::nullopt;
      }
      out.geo.robots[static_cast<std::size_t>(r)] = {gr.transferUnit, gr.transferNode};
      out.geo.objects[static_cast<std::size_t>(k)] = {-1, r, gr.grasp};
      if (!model_->configurationFree(gr.transferUnit, gr.transferNode, out.geo)) {
        eval.status = Evaluation::Status::kBlocked;
        eval.why = model_->unit(gr.transferUnit).name + " collides where it takes the object";
        return std::nullopt;
      }
      step.placement = ob.placement;
      step.grasp = gr.grasp;
      return finish(1.0);
    }
    case ActionKind::kDecomposition: {
      const int ce = problem_->entityOfObject[static_cast<std::size_t>(a.composed)];
      const int oe = problem_->entityOfObject[static_cast<std::size_t>(a.object)];
      const int po = problem_->positionOfObject[static_cast<std::size_t>(a.objectPosition)];
      const int r = model_->robotIndex(problem_->entity(ce).robot);
      const int k = model_->objectIndex(problem_->entity(oe).robot);
      step.robotIndex = r;
      step.position = po;
      const RobotAt at = geo.robots[static_cast<std::size_t>(r)];
      const Unit& un = model_->unit(at.unit);
      int g = at.node.index() < un.nodeGrasp.size() ? un.nodeGrasp[at.node.index()] : -1;
      bool fits = g >= 0 && model_->placementSatisfies(model_->grasps()[static_cast<std::size_t>(g)].placement, po);
      if (fits) {
        const GraspRecord& gr = model_->grasps()[static_cast<std::size_t>(g)];
        GeoState next = geo;
        next.robots[static_cast<std::size_t>(r)] = {gr.transitUnit, gr.transitNode};
        next.objects[static_cast<std::size_t>(k)] = {gr.placement, -1, -1};
        fits = model_->placementFree(gr.placement, next, r);
        if (fits) {
          out.geo = next;
          step.placement = gr.placement;
          step.grasp = gr.grasp;
          return finish(1.0);
        }
      }
      if (!adapt) {
        eval.status = Evaluation::Status::kBlocked;
        eval.why = un.name + " is not where it can leave the object at " + problem_->position(po).links->name;
        return std::nullopt;
      }
      // Progressive instantiation (§4.3): another node of the composition's position, one
      // where the object's placement satisfies the position it is left at.
      auto accept = [&](int u, NodeId n) {
        const Unit& uu = model_->unit(u);
        int gg = n.index() < uu.nodeGrasp.size() ? uu.nodeGrasp[n.index()] : -1;
        return gg >= 0 && model_->placementSatisfies(model_->grasps()[static_cast<std::size_t>(gg)].placement, po);
      };
      bool noCandidate = false;
      Blockers blockers;
      auto re2 = reinstantiate(history, r, accept, &noCandidate, &blockers);
      if (!re2) {
        // Pending on a merge when no node of the position is reachable yet; blocked when some
        // are but none could be reached without collision.
        eval.status = noCandidate ? Evaluation::Status::kPending : Evaluation::Status::kBlocked;
        eval.why = un.name +
                   (noCandidate ? ": no node reachable where the object can be left at "
                                : ": every node tried where the object can be left at ") +
                   problem_->position(po).links->name + (noCandidate ? "" : " is blocked");
        if (!noCandidate) {
          // What stands in the way may be re-instantiated itself (§5.4), then the carrier's
          // node chosen again.
          if (options_.adaptBlockers) {
            std::vector<int> robots, objects;
            for (int j : blockers.robots)
              if (j != r && std::find(robots.begin(), robots.end(), j) == robots.end()) robots.push_back(j);
            for (int j : blockers.objects)
              if (std::find(objects.begin(), objects.end(), j) == objects.end()) objects.push_back(j);
            Evaluation ev;
            auto done = adaptBlockers(
                history, geo, objects, robots,
                [&](const Replayed& w, Evaluation& e2) {
                  auto re3 = reinstantiate(w.history, r, accept);
                  if (!re3) return std::optional<Replayed>();
                  return applyGeometric(re3->history, re3->geo, re3->facts, op, e2, false);
                },
                ev);
            if (done) {
              ++stats_.reinstantiations;
              eval = ev;
              return done;
            }
          }
          eval.blockingRobots = blockers.robots;
          eval.blockingObjects = blockers.objects;
          if (!blockers.names.empty()) eval.why += " by";
          for (const auto& n : blockers.names) eval.why += " " + n;
        }
        return std::nullopt;
      }
      ++stats_.reinstantiations;
      return applyGeometric(re2->history, re2->geo, re2->facts, op, eval, false);
    }
  }
  return std::nullopt;
}

// Adaptation (§5.4): an action is blocked by `objects` (left where they rest by earlier
// decompositions) and `robots` (where their last motions left them). Re-instantiates each
// blocker in turn to another node of the same position (an object: the motion of its holder
// before it was put down, so that it rests elsewhere; a robot: its last motion), replays what
// followed, and tries the action again with `retry`. The first success is returned, with its
// evaluation in `eval`.
std::optional<HybridPlanner::Replayed> HybridPlanner::adaptBlockers(
    const History& history, const GeoState& geo, const std::vector<int>& objects, const std::vector<int>& robots,
    const std::function<std::optional<Replayed>(const Replayed&, Evaluation&)>& retry, Evaluation& eval) {
  auto retried = [&](const Replayed& adapted) -> std::optional<Replayed> {
    Evaluation ev;
    auto done = retry(adapted, ev);
    if (done) {
      ++stats_.adaptations;
      eval = ev;
    }
    return done;
  };
  for (int k : objects) {
    const ObjectAt& o = geo.objects[static_cast<std::size_t>(k)];
    if (o.placement < 0) continue;
    // The decomposition that left it there, and the motion of its robot before it.
    int d = -1;
    for (int i = static_cast<int>(history.size()) - 1; i >= 0; --i) {
      const Step& st = *history[static_cast<std::size_t>(i)];
      if (st.kind == ActionKind::kDecomposition && st.placement == o.placement) {
        d = i;
        break;
      }
    }
    if (d < 0) continue;
    const int po = history[static_cast<std::size_t>(d)]->position;
    const int holder = history[static_cast<std::size_t>(d)]->robotIndex;
    History prefix(history.begin(), history.begin() + d + 1);
    auto accept = [&, po](int u, NodeId n) {
      const Unit& un = model_->unit(u);
      int g = n.index() < un.nodeGrasp.size() ? un.nodeGrasp[n.index()] : -1;
      return g >= 0 && model_->grasps()[static_cast<std::size_t>(g)].placement != o.placement &&
             model_->placementSatisfies(model_->grasps()[static_cast<std::size_t>(g)].placement, po);
    };
    // Re-instantiate within the prefix up to the decomposition, then replay what follows.
    auto re = reinstantiate(prefix, holder, accept);
    if (!re) continue;
    std::optional<Replayed> whole = std::move(re);
    for (std::size_t i = static_cast<std::size_t>(d) + 1; i < history.size() && whole; ++i) {
      Evaluation ev;
      whole = applyGeometric(whole->history, whole->geo, whole->facts, history[i]->op, ev, false);
    }
    if (!whole) continue;
    if (auto done = retried(*whole)) return done;
  }
  for (int j : robots) {
    auto accept = [](int, NodeId) { return true; };
    auto re = reinstantiate(history, j, accept);
    if (!re) continue;
    if (auto done = retried(*re)) return done;
  }
  return std::nullopt;
}

// Replays history[k..] with step k's motion ending at `target`.
std::optional<HybridPlanner::Replayed> HybridPlanner::replayFrom(const History& history, std::size_t k, NodeId target,
                                                                 Blockers* blockers) {
  Replayed cur = prefixOf(history, k);
  {
    const Step& st = *history[k];
    const RobotAt at = cur.geo.robots[static_cast<std::size_t>(st.robotIndex)];
    const NodeId targets[1] = {target};
    auto path = pathAvoiding(at, targets, cur.geo, blockers);
    if (!path) return std::nullopt;
    appendMotion(cur, st, std::move(*path));
  }
  for (std::size_t i = k + 1; i < history.size(); ++i) {
    if (!reapply(cur, *history[i])) return std::nullopt;
  }
  return cur;
}

bool HybridPlanner::reapply(Replayed& cur, const Step& st) {
  if (st.kind == ActionKind::kMotion && st.robotIndex >= 0 && !st.path.nodes.empty()) {
    // Keep the same target node when it is still reachable and free.
    const RobotAt at = cur.geo.robots[static_cast<std::size_t>(st.robotIndex)];
    const NodeId want = st.path.nodes.back();
    const NodeId targets[1] = {want};
    if (at.unit == st.path.unit && want != at.node && model_->unit(at.unit).roadmap->sameComponent(at.node, want) &&
        model_->nodeSatisfies(at.unit, want, st.position, cur.geo)) {
      auto path = model_->validPath(at.unit, at.node, targets, cur.geo);
      if (path) {
        appendMotion(cur, st, std::move(*path));
        return true;
      }
    }
  }
  Evaluation ev;
  auto next = applyGeometric(cur.history, cur.geo, cur.facts, st.op, ev, false);
  if (!next) return false;
  cur = std::move(*next);
  return true;
}

std::optional<HybridPlanner::Replayed> HybridPlanner::replayWithout(const History& history, std::size_t drop,
                                                                    std::size_t replace, OperatorId with) {
  Replayed cur;
  cur.facts = states_[0]->facts;
  cur.geo = states_[0]->geo;
  for (std::size_t i = 0; i < history.size(); ++i) {
    if (i == drop) continue;
    if (i == replace) {
      if (!task::isApplicable(problem_->task, with, task::StateView(cur.facts))) return std::nullopt;
      Evaluation ev;
      auto next = applyGeometric(cur.history, cur.geo, cur.facts, with, ev, false);
      if (!next) return std::nullopt;
      cur = std::move(*next);
      continue;
    }
    const Step& st = *history[i];
    // A later step that no longer applies (symbolically or geometrically) goes too.
    if (!task::isApplicable(problem_->task, st.op, task::StateView(cur.facts))) continue;
    reapply(cur, st);
  }
  if (!task::StateView(cur.facts).containsAll(problem_->task.goal())) return std::nullopt;
  return cur;
}

std::optional<HybridPlanner::Replayed> HybridPlanner::reinstantiate(const History& history, int robotIndex,
                                                                    const std::function<bool(int, NodeId)>& accept,
                                                                    bool* noCandidate, Blockers* blockers) {
  if (noCandidate) *noCandidate = true;
  // The last motion of the robot (what it did since, a place or a pick, is replayed and
  // validated again after it).
  int k = -1;
  for (int i = static_cast<int>(history.size()) - 1; i >= 0 && k < 0; --i) {
    const Step& st = *history[static_cast<std::size_t>(i)];
    if (st.robotIndex == robotIndex && st.kind == ActionKind::kMotion) k = i;
  }
  if (k < 0) return std::nullopt;
  const Step& st = *history[static_cast<std::size_t>(k)];
  const RobotAt start = st.before.robots[static_cast<std::size_t>(robotIndex)];
  std::vector<NodeId> alternatives = model_->accessible(start.unit, start.node, st.position, st.before);
  const NodeId current = st.path.nodes.back();
  std::vector<NodeId> candidates;
  for (NodeId n : alternatives)
    if (n != current && n != start.node && accept(start.unit, n)) candidates.push_back(n);
  if (candidates.empty()) return std::nullopt;
  if (noCandidate) *noCandidate = false;
  // A seeded random choice among them, nearest to the start first for half of the picks.
  const auto& space = *model_->unit(start.unit).space;
  const motion::Config& from = model_->config(start.unit, start.node);
  std::vector<std::pair<double, NodeId>> byDistance;
  byDistance.reserve(candidates.size());
  for (NodeId n : candidates) byDistance.emplace_back(space.distance(from, model_->config(start.unit, n)), n);
  std::sort(byDistance.begin(), byDistance.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t i = 0; i < candidates.size(); ++i) candidates[i] = byDistance[i].second;
  std::vector<NodeId> tries;
  for (std::size_t i = 0; i < candidates.size() && tries.size() < options_.adaptationAlternatives; ++i) {
    std::size_t j = rng_.bernoulli(0.5) ? i : i + rng_.below(candidates.size() - i);
    std::swap(candidates[i], candidates[j]);
    tries.push_back(candidates[i]);
  }
  for (NodeId n : tries) {
    auto r = replayFrom(history, static_cast<std::size_t>(k), n, blockers);
    if (r) return r;
  }
  // The motion as the last step instead, among where everything else now is: what stood in its
  // way when it was made may have moved since.
  if (static_cast<std::size_t>(k) + 1 < history.size())
    if (auto r = replayMovedLast(history, static_cast<std::size_t>(k), candidates, blockers)) return r;
  return std::nullopt;
}

// Replays history without its step k (a motion of a robot that does nothing after it), then that
// motion again, towards one of `targets`, as the last step. Every replayed step must still be
// applicable symbolically.
std::optional<HybridPlanner::Replayed> HybridPlanner::replayMovedLast(const History& history, std::size_t k,
                                                                      std::span<const NodeId> targets,
                                                                      Blockers* blockers) {
  const task::Task& task = problem_->task;
  const Step& moved = *history[k];
  for (std::size_t i = k + 1; i < history.size(); ++i)
    if (history[i]->robotIndex == moved.robotIndex) return std::nullopt;
  Replayed cur = prefixOf(history, k);
  for (std::size_t i = k + 1; i < history.size(); ++i) {
    if (!task::StateView(cur.facts).containsAll(task.preconditions(history[i]->op))) return std::nullopt;
    if (!reapply(cur, *history[i])) return std::nullopt;
  }
  if (!task::StateView(cur.facts).containsAll(task.preconditions(moved.op))) return std::nullopt;
  const RobotAt at = cur.geo.robots[static_cast<std::size_t>(moved.robotIndex)];
  auto path = pathAvoiding(at, targets, cur.geo, blockers);
  if (!path) return std::nullopt;
  appendMotion(cur, moved, std::move(*path));
  return cur;
}

// The history before step k, with the geometric state and facts just before it.
HybridPlanner::Replayed HybridPlanner::prefixOf(const History& history, std::size_t k) const {
  Replayed cur;
  cur.history.assign(history.begin(), history.begin() + static_cast<std::ptrdiff_t>(k));
  cur.geo = history[k]->before;
  cur.facts = k > 0 ? history[k - 1]->factsAfter : states_[0]->facts;
  return cur;
}

// A valid path for the robot at `at` to one of `targets`; what blocked it goes to `blockers`.
std::optional<MotionPath> HybridPlanner::pathAvoiding(const RobotAt& at, std::span<const NodeId> targets,
                                                      const GeoState& geo, Blockers* blockers) {
  return blockers ? model_->validPath(at.unit, at.node, targets, geo, &blockers->names, &blockers->objects,
                                      &blockers->robots)
                  : model_->validPath(at.unit, at.node, targets, geo);
}

// Appends motion step `st` again along `path`, from where everything is in `cur`.
void HybridPlanner::appendMotion(Replayed& cur, const Step& st, MotionPath path) {
  Step s2 = st;
  s2.before = cur.geo;
  cur.geo.robots[static_cast<std::size_t>(st.robotIndex)].node = path.nodes.back();
  s2.path = std::move(path);
  std::vector<std::uint64_t> facts(cur.facts.size(), 0);
  task::applyOperator(problem_->task, st.op, task::StateView(cur.facts), facts);
  s2.factsAfter = facts;
  cur.facts = std::move(facts);
  model_->applyEffects(cur.geo, task::StateView(cur.facts));
  cur.history.push_back(std::make_shared<const Step>(std::move(s2)));
}

HybridPlanner::Replayed HybridPlanner::reduce(Replayed plan) {
  // Greedy action elimination: drop a step (and what then no longer applies) whenever the rest,
  // replayed and validated again, still reaches the goal.
  auto eliminate = [&] {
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
  };
  // Two motions of one entity in a row (other robots' steps between them allowed), A to B then B
  // to C, become the motion A to C when the domain has it and the plan, replayed, still reaches
  // the goal: a detour through B that nothing needed (the elimination alone cannot drop either
  // motion, the other then no longer applies).
  auto merge = [&] {
    for (std::size_t i = 0; i < plan.history.size(); ++i) {
      const ActionGeometry& a = problem_->actions[plan.history[i]->op.index()];
      if (a.kind != ActionKind::kMotion) continue;
      for (std::size_t j = i + 1; j < plan.history.size(); ++j) {
        const ActionGeometry& b = problem_->actions[plan.history[j]->op.index()];
        if (b.kind != ActionKind::kMotion || b.entity != a.entity) continue;
        if (b.from == a.to && b.to != a.from)
          for (OperatorId m : motionsBetween(a.entity, a.from, b.to))
            // Where the first motion was, or where the second was (the entity waits at A
            // meanwhile: out of the others' way, or in it).
            for (auto [drop, replace] : {std::pair{j, i}, std::pair{i, j}}) {
              auto merged = replayWithout(plan.history, drop, replace, m);
              if (merged && merged->history.size() < plan.history.size()) {
                plan = std::move(*merged);
                return true;
              }
            }
        break;  // only the entity's next motion
      }
    }
    return false;
  };
  eliminate();
  while (merge()) eliminate();
  return plan;
}

std::vector<OperatorId> HybridPlanner::motionsBetween(int entity, int from, int to) const {
  std::vector<OperatorId> out;
  for (std::size_t k = 0; k < problem_->actions.size(); ++k) {
    const ActionGeometry& a = problem_->actions[k];
    if (a.kind == ActionKind::kMotion && a.entity == entity && a.from == from && a.to == to)
      out.push_back(OperatorId(static_cast<std::int32_t>(k)));
  }
  return out;
}

// ---------------------------------------------------------------- states

std::optional<std::size_t> HybridPlanner::findState(const std::vector<std::uint64_t>& facts,
                                                    const GeoState& geo) const {
  auto it = index_.find(hashOf(facts, geo));
  if (it == index_.end()) return std::nullopt;
  for (std::size_t s : it->second)
    if (states_[s]->facts == facts && states_[s]->geo == geo) return s;
  return std::nullopt;
}

std::size_t HybridPlanner::addState(std::size_t parent, Replayed&& r, OperatorId) {
  const std::uint64_t h = hashOf(r.facts, r.geo);
  auto& bucket = index_[h];
  for (std::size_t s : bucket)
    if (states_[s]->facts == r.facts && states_[s]->geo == r.geo) {
      ++stats_.duplicates;
      State& old = *states_[s];
      if (old.left && !crossesCondemned(r.history)) {
        // Reached again by a history that avoids the condemned edges: back in the search.
        old.left = false;
        old.history = std::move(r.history);
        old.parent = parent;
        old.evaluated = false;
        old.options.clear();
        old.excluded.clear();
        old.h = old.h0 = heuristic(old.facts, old.geo);
        old.hVersion = requirementsVersion_;
        if (isGoal(s) && goal_ == static_cast<std::size_t>(-1)) goal_ = s;
      }
      return s;
    }
  auto st = std::make_unique<State>();
  st->facts = std::move(r.facts);
  st->geo = std::move(r.geo);
  st->history = std::move(r.history);
  st->parent = parent;
  st->h = st->h0 = heuristic(st->facts, st->geo);
  st->hVersion = requirementsVersion_;
  task::StateView v(st->facts);
  for (int f = 0; f < problem_->task.numFacts(); ++f)
    if (v.contains(task::FactId(f))) reached_[static_cast<std::size_t>(f)] = true;
  ++symbolicVisits_[factsHash(st->facts)];
  states_.push_back(std::move(st));
  const std::size_t id = states_.size() - 1;
  bucket.push_back(id);
  ++stats_.states;
  bestHeuristic_ = std::min(bestHeuristic_, states_[id]->h);
  if (isGoal(id) && goal_ == static_cast<std::size_t>(-1)) goal_ = id;
  return id;
}

void HybridPlanner::start() {
  if (started_) return;
  started_ = true;
  reached_.assign(static_cast<std::size_t>(problem_->task.numFacts()), false);
  if (!options_.learning) {
    Timer t;
    for (std::size_t l = 0; l < model_->learningUnits().size(); ++l)
      for (std::size_t i = 0; i < options_.staticLearning; ++i) model_->learn(static_cast<int>(l));
    stats_.staticSeconds = t.seconds();
  }
  task::FactSet init(problem_->task, problem_->task.initialFacts());
  Replayed r;
  r.facts.assign(init.view().words().begin(), init.view().words().end());
  r.geo = model_->initialState(init);
  bestHeuristic_ = kDead;
  std::size_t s = addState(0, std::move(r), OperatorId());
  stats_.initialHeuristic = states_[s]->h;
  last_ = s;
}

void HybridPlanner::scoreOption(Option& o) {
  o.h = heuristic(o.result->facts, o.result->geo);
  o.hVersion = requirementsVersion_;
}

void HybridPlanner::evaluateOption(std::size_t s, Option& o) {
  State& st = *states_[s];
  ++stats_.evaluations;
  o.evaluated = true;
  o.woken = false;
  o.version = model_->version();
  o.result = applyGeometric(st.history, st.geo, st.facts, o.op, o.eval, true);
  learnRequirements(st, o);
  if (o.result) {
    scoreOption(o);
  } else if (o.eval.status == Evaluation::Status::kPending) {
    const ActionGeometry& a = problem_->actions[o.op.index()];
    int e = a.kind == ActionKind::kMotion ? problem_->entityOfObject[static_cast<std::size_t>(a.entity)]
                                          : problem_->entityOfObject[static_cast<std::size_t>(a.composed)];
    const int r = model_->robotIndex(problem_->entity(e).robot);
    const RobotAt at = st.geo.robots[static_cast<std::size_t>(r)];
    auto comp = model_->unit(at.unit).roadmap->componentOf(at.node);
    pending_[{at.unit, comp.value()}].push_back({s, o.op.value()});
    ++disconnections_[o.eval.why];
  }
}

std::vector<std::pair<OperatorId, HybridPlanner::Evaluation>> HybridPlanner::evaluate(std::size_t s) {
  State& st = *states_[s];
  if (!st.evaluated) {
    st.evaluated = true;
    for (OperatorId op : successors_.applicableOperators(task::StateView(st.facts))) {
      Option o;
      o.op = op;
      st.options.push_back(std::move(o));
    }
  }
  for (Option& o : st.options) {
    bool again = !o.evaluated || (o.eval.status == Evaluation::Status::kPending && o.woken) ||
                 (o.eval.status == Evaluation::Status::kBlocked && model_->version() >= o.version + 64);
    if (again) evaluateOption(s, o);
  }
  refineHeuristic(st);
  std::vector<std::pair<OperatorId, Evaluation>> out;
  for (const Option& o : st.options) out.push_back({o.op, o.eval});
  return out;
}

// Once a state's actions are evaluated, its heuristic is computed again without those the
// geometry found blocked there (by other bodies, or by the search limit of the motion): the
// relaxed plan through them is not one the robots can follow from this state. When no relaxed
// plan avoids them, the state keeps its first value plus one for each such action that plan used.
// Actions that wait on a roadmap merge are not left out: learning is what makes them possible
// (leaving them out too was measured worse: 81 of 100 seeds of problem 2 solved against 90).
void HybridPlanner::refineHeuristic(State& st) {
  if (options_.heuristic == HeuristicMode::kNone) return;
  std::vector<OperatorId> out;
  for (const Option& o : st.options)
    if (o.eval.status == Evaluation::Status::kBlocked) out.push_back(o.op);
  const bool stale = st.hVersion != requirementsVersion_;
  if (stale) {
    st.h0 = heuristic(st.facts, st.geo);
    st.hVersion = requirementsVersion_;
  }
  if (out == st.excluded && !stale) return;
  st.excluded = out;
  if (out.empty()) {
    st.h = st.h0;
    return;
  }
  const int refined = heuristic(st.facts, st.geo, out);
  if (refined < kDead) {
    st.h = std::max(st.h0, refined);
    return;
  }
  int used = 0;
  for (OperatorId op : relaxedPlanOf(st.facts)) used += std::count(out.begin(), out.end(), op) > 0 ? 1 : 0;
  st.h = st.h0 >= kDead ? kDead : st.h0 + std::max(1, used);
}

std::optional<std::size_t> HybridPlanner::apply(std::size_t s, OperatorId op) {
  evaluate(s);
  for (Option& o : states_[s]->options) {
    if (o.op != op || !o.result) continue;
    Replayed r = *o.result;
    ++stats_.actionsApplied;
    return addState(s, std::move(r), op);
  }
  return std::nullopt;
}

std::size_t HybridPlanner::selectState() {
  if (rng_.bernoulli(options_.lastStateProbability) && !states_[last_]->left) return last_;
  // A state whose pending action a merge put back.
  while (!woken_.empty() && rng_.bernoulli(0.5)) {
    std::size_t s = woken_.back();
    woken_.pop_back();
    bool any = false;
    for (const Option& o : states_[s]->options) any = any || o.woken;
    if (!any || states_[s]->left) continue;
    evaluate(s);
    for (const Option& o : states_[s]->options)
      if (o.result) return s;
  }
  // An earlier state of the front, by heuristic (softmin with a floor).
  const std::size_t n = states_.size();
  int best = kDead;
  for (const auto& st : states_)
    if (!st->left) best = std::min(best, st->h);
  std::vector<double> w(n);
  double total = 0.0;
  std::size_t lastIn = 0;  // the initial state is never left (its history is empty)
  for (std::size_t i = 0; i < n; ++i) {
    double d = states_[i]->h >= kDead ? 50.0 : states_[i]->h - best;
    w[i] = states_[i]->left ? 0.0 : std::exp(-d) + 0.02;
    if (!states_[i]->left) lastIn = i;
    total += w[i];
  }
  double x = rng_.uniform(0.0, total);
  for (std::size_t i = 0; i < n; ++i) {
    if (w[i] == 0.0) continue;
    x -= w[i];
    if (x <= 0) return i;
  }
  return lastIn;
}

std::vector<int> HybridPlanner::learningCandidates(std::size_t s, Strategy strategy) {
  if (!states_.at(s)->evaluated) evaluate(s);
  const State& st = *states_[s];
  std::vector<int> units;
  auto addFor = [&](OperatorId op) {
    const ActionGeometry& a = problem_->actions[op.index()];
    std::vector<int> l;
    if (a.kind == ActionKind::kMotion) {
      const int e = problem_->entityOfObject[static_cast<std::size_t>(a.entity)];
      const int p = problem_->positionOfObject[static_cast<std::size_t>(a.to)];
      l = model_->learningFor(e, p);
      // A composition going where it can leave its load: the placements of the load.
      if (problem_->position(p).links->at.kind == K::kGraspPlacement &&
          problem_->entity(e).kind == io::EntityKind::kComposition)
        for (std::size_t q = 0; q < problem_->positions.size(); ++q)
          if (problem_->entity(problem_->positions[q].entity).robot == problem_->entity(e).load) {
            auto more = model_->learningFor(e, static_cast<int>(q));
            l.insert(l.end(), more.begin(), more.end());
          }
    } else if (a.kind == ActionKind::kDecomposition)
      l = model_->learningFor(problem_->entityOfObject[static_cast<std::size_t>(a.composed)],
                              problem_->positionOfObject[static_cast<std::size_t>(a.objectPosition)]);
    // A robot already in one of the entity's roadmaps (a load held with one grasp) moves in that
    // one only: its other roadmaps (the other grasps) are no use from this state.
    const int e = a.kind == ActionKind::kMotion ? problem_->entityOfObject[static_cast<std::size_t>(a.entity)]
                  : a.kind == ActionKind::kDecomposition
                      ? problem_->entityOfObject[static_cast<std::size_t>(a.composed)]
                      : -1;
    if (e >= 0) {
      const RobotAt at = st.geo.robots[static_cast<std::size_t>(model_->robotIndex(problem_->entity(e).robot))];
      if (model_->unit(at.unit).entity == e)
        std::erase_if(l, [&](int u) {
          const LearningUnit& lu = model_->learningUnits()[static_cast<std::size_t>(u)];
          return lu.kind == LearningUnit::Kind::kRoadmap && lu.unit != at.unit;
        });
    }
    units.insert(units.end(), l.begin(), l.end());
  };
  if (strategy == Strategy::kPlan) {
    for (OperatorId op : relaxedPlanOf(st.facts)) addFor(op);
  }
  if (strategy == Strategy::kUniform || units.empty()) {
    for (const Option& o : st.options) addFor(o.op);
  }
  if (units.empty())
    for (std::size_t l = 0; l < model_->learningUnits().size(); ++l) units.push_back(static_cast<int>(l));
  std::sort(units.begin(), units.end());
  units.erase(std::unique(units.begin(), units.end()), units.end());
  return units;
}

int HybridPlanner::chooseLearning(std::size_t s) {
  Strategy strategy = options_.strategy;
  if (strategy == Strategy::kAuto) {
    if (uniformLeft_ > 0) {
      --uniformLeft_;
      strategy = Strategy::kUniform;
    } else {
      strategy = Strategy::kPlan;
      if (fruitlessPlanLearning_ >= options_.autoSwitchAfter) {
        fruitlessPlanLearning_ = 0;
        uniformLeft_ = options_.autoSwitchAfter;
        strategy = Strategy::kUniform;
      }
    }
  }
  const std::vector<int> units = learningCandidates(s, strategy);
  if (units.empty()) return -1;
  std::vector<double> w;
  double total = 0.0;
  for (int l : units) {
    const LearningUnit& lu = model_->learningUnits()[static_cast<std::size_t>(l)];
    double rate = (static_cast<double>(lu.useful) + 1.0) / (static_cast<double>(lu.calls) + 2.0);
    // Productive units more often, much-used ones less (diminishing returns).
    double weight = (0.5 + rate) / (1.0 + 0.05 * static_cast<double>(lu.calls));
    w.push_back(weight);
    total += weight;
  }
  double x = rng_.uniform(0.0, total);
  for (std::size_t i = 0; i < units.size(); ++i) {
    x -= w[i];
    if (x <= 0) return units[i];
  }
  return units.back();
}

bool HybridPlanner::step() {
  start();
  if (goal_ != static_cast<std::size_t>(-1)) return true;
  ++stats_.steps;
  const std::size_t s = selectState();
  evaluate(s);
  State& st = *states_[s];
  // Sometimes one applicable motion is evaluated again towards a random node of its list.
  if (rng_.bernoulli(options_.variantProbability)) {
    std::vector<std::size_t> motions;
    for (std::size_t i = 0; i < st.options.size(); ++i)
      if (st.options[i].result && problem_->actions[st.options[i].op.index()].kind == ActionKind::kMotion)
        motions.push_back(i);
    if (!motions.empty()) {
      Option& o = st.options[motions[rng_.below(motions.size())]];
      randomTarget_ = true;
      Evaluation ev;
      auto variant = applyGeometric(st.history, st.geo, st.facts, o.op, ev, false);
      randomTarget_ = false;
      ++stats_.evaluations;
      if (variant) {
        o.result = std::move(variant);
        o.eval = ev;
        scoreOption(o);
      }
    }
  }
  // Options: applicable actions by cost + heuristic of their result; the learning action by its
  // expected cost + the state's heuristic.
  struct Choice {
    int option;  // -1: learning
    double score;
  };
  std::vector<Choice> choices;
  // What blocks the blocked actions of this state: moving it is worth something.
  std::vector<bool> blockingRobot(model_->world().robotIds().size(), false);
  std::vector<bool> blockingObject(model_->world().objectIds().size(), false);
  for (const Option& o : st.options) {
    if (o.eval.status != Evaluation::Status::kBlocked) continue;
    for (int r : o.eval.blockingRobots) blockingRobot[static_cast<std::size_t>(r)] = true;
    for (int k : o.eval.blockingObjects) blockingObject[static_cast<std::size_t>(k)] = true;
  }
  auto clears = [&](OperatorId op) -> bool {
    const ActionGeometry& a = problem_->actions[op.index()];
    if (a.kind == ActionKind::kMotion) {
      const int r =
          model_->robotIndex(problem_->entity(problem_->entityOfObject[static_cast<std::size_t>(a.entity)]).robot);
      return blockingRobot[static_cast<std::size_t>(r)];
    }
    if (a.kind == ActionKind::kComposition) {
      const int k =
          model_->objectIndex(problem_->entity(problem_->entityOfObject[static_cast<std::size_t>(a.object)]).robot);
      return k >= 0 && blockingObject[static_cast<std::size_t>(k)];
    }
    return false;
  };
  for (std::size_t i = 0; i < st.options.size(); ++i) {
    Option& o = st.options[i];
    if (o.result && o.hVersion != requirementsVersion_) scoreOption(o);
    if (!o.result || o.h >= kDead) continue;
    // An action that leads back to a known state is worth less than one that explores; so is,
    // less so, one that leads to another geometric variant of facts already reached c times
    // (0.5 log2(1 + c), at most the same penalty): without it, a search stuck where the robots
    // are in each other's way finds new states forever (a robot parked at another node) and
    // never learns.
    double again = findState(o.result->facts, o.result->geo) ? options_.revisitPenalty : 0.0;
    if (again == 0.0) {
      auto it = symbolicVisits_.find(factsHash(o.result->facts));
      const double c = it == symbolicVisits_.end() ? 0.0 : static_cast<double>(it->second);
      again = std::min(options_.revisitPenalty, 0.5 * std::log2(1.0 + c));
    }
    const double bonus = clears(o.op) ? options_.clearingBonus : 0.0;
    choices.push_back({static_cast<int>(i), o.eval.cost + o.h + again - bonus});
  }
  int learning = -1;
  if (options_.learning) {
    learning = chooseLearning(s);
    if (learning >= 0) {
      const LearningUnit& lu = model_->learningUnits()[static_cast<std::size_t>(learning)];
      double rate = (static_cast<double>(lu.useful) + 1.0) / (static_cast<double>(lu.calls) + 2.0);
      // Its cost: dearer as its success rate drops, and as its work (collision checks per call,
      // a machine-independent measure of its time, so that the same seed gives the same plan)
      // grows.
      double perCall = lu.calls ? static_cast<double>(lu.checks) / static_cast<double>(lu.calls) : 0.0;
      double cost = 1.0 + 2.0 * (1.0 - rate) + std::min(2.0, perCall / options_.learningChecksScale) +
                    std::min(3.0, 0.02 * static_cast<double>(lu.calls));
      // Valued by the state's heuristic before its blocked actions were left out: learning is
      // what may open a way around them.
      choices.push_back({-1, cost + (st.h0 >= kDead ? 50.0 : st.h0)});
    }
  }
  if (choices.empty()) return false;
  double best = choices[0].score;
  for (const Choice& c : choices) best = std::min(best, c.score);
  std::vector<double> w;
  double total = 0.0;
  for (const Choice& c : choices) {
    w.push_back(std::exp(-(c.score - best) / options_.temperature));
    total += w.back();
  }
  const double floor = options_.randomFloor * total / static_cast<double>(choices.size());
  for (double& x : w) x += floor;
  total += floor * static_cast<double>(choices.size());
  double x = rng_.uniform(0.0, total);
  std::size_t pick = choices.size() - 1;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    x -= w[i];
    if (x <= 0) {
      pick = i;
      break;
    }
  }
  if (trace_ > 2) {
    // The selected state: its facts and where each robot is.
    task::StateView v(st.facts);
    std::string line;
    for (int f = 0; f < problem_->task.numFacts(); ++f)
      if (v.contains(task::FactId(f))) line += " " + problem_->task.factName(task::FactId(f));
    std::fprintf(stderr, "  facts:%s\n", line.c_str());
    for (std::size_t r = 0; r < st.geo.robots.size(); ++r) {
      const RobotAt at = st.geo.robots[r];
      std::fprintf(stderr, "  %s at node %d:", model_->unit(at.unit).name.c_str(), static_cast<int>(at.node.value()));
      for (double x : model_->config(at.unit, at.node)) std::fprintf(stderr, " %.2f", x);
      std::fprintf(stderr, "\n");
    }
  }
  if (trace_) {
    if (choices[pick].option < 0)
      std::fprintf(stderr, "step %llu state %zu h %d: learn %s\n", (unsigned long long)stats_.steps, s, st.h,
                   model_->learningUnits()[static_cast<std::size_t>(learning)].name.c_str());
    else
      std::fprintf(stderr, "step %llu state %zu h %d: %s (cost %.2f, h' %d)\n", (unsigned long long)stats_.steps, s,
                   st.h,
                   problem_->task.operatorName(st.options[static_cast<std::size_t>(choices[pick].option)].op).c_str(),
                   st.options[static_cast<std::size_t>(choices[pick].option)].eval.cost,
                   st.options[static_cast<std::size_t>(choices[pick].option)].h);
    for (const Option& o : st.options)
      if (!o.result && trace_ > 1)
        std::fprintf(stderr, "    not: %s: %s\n", problem_->task.operatorName(o.op).c_str(), o.eval.why.c_str());
  }
  if (choices[pick].option < 0) {
    Timer t;
    LearningOutcome out = model_->learn(learning);
    stats_.learningSeconds += t.seconds();
    ++stats_.learningActions;
    if (out.useful()) ++stats_.usefulLearning;
    ++fruitlessPlanLearning_;
    last_ = s;
    return false;
  }
  Option& o = st.options[static_cast<std::size_t>(choices[pick].option)];
  Replayed r = *o.result;
  ++stats_.actionsApplied;
  const std::size_t before = states_.size();
  last_ = addState(s, std::move(r), o.op);
  if (states_.size() > before) fruitlessPlanLearning_ = 0;
  return goal_ != static_cast<std::size_t>(-1);
}

PlannerResult HybridPlanner::solve() {
  PlannerResult result;
  if (!problem_->goalReachable) {
    result.status = PlannerResult::Status::kUnsolvable;
    result.stopReason = "the goal is unreachable even without geometry";
    for (const auto& g : problem_->unreachableGoals)
      result.explanation.push_back("goal " + g + " is unreachable symbolically");
    result.stats = stats_;
    return result;
  }
  start();
  Timer timer;
  double nextProgress = options_.progressSeconds;
  bool solved = goal_ != static_cast<std::size_t>(-1);
  std::optional<Replayed> plan, first;  // first: the first plan found, should none be proven
  std::size_t firstFound = 0;
  // Search until a goal state is reached whose plan, reduced, has every motion proven free of
  // the static world. When one of its edges is not and no replay avoids it, the search goes on
  // (the edge is condemned: no validation uses it again), a few times at most.
  while (true) {
    while (!solved) {
      if (timer.seconds() >= options_.timeLimit) {
        result.stopReason = "time limit";
        break;
      }
      if (options_.stepLimit && stats_.steps >= options_.stepLimit) {
        result.stopReason = "step limit";
        break;
      }
      solved = step();
      if (options_.progress && timer.seconds() >= nextProgress) {
        nextProgress = timer.seconds() + options_.progressSeconds;
        PlannerOptions::Progress p{timer.seconds(), stats_.steps, states_.size(), model_->totalNodes(), bestHeuristic_};
        options_.progress(p);
      }
    }
    if (!solved) break;
    const State& goal = *states_[goal_];
    stats_.planLengthFound = goal.history.size();
    plan.emplace();
    plan->history = goal.history;
    plan->geo = goal.geo;
    plan->facts = goal.facts;
    Timer t;
    if (options_.reducePlan) plan = reduce(std::move(*plan));
    const bool proven = certified(*plan);
    stats_.planCertified = proven;
    stats_.reduceSeconds += t.seconds();
    if (proven) break;
    if (!first) {
      first = plan;
      firstFound = stats_.planLengthFound;
    }
    if (stats_.rejectedGoals >= 5) {
      plan = std::move(first);
      stats_.planLengthFound = firstFound;
      break;
    }
    ++stats_.rejectedGoals;
    goal_ = static_cast<std::size_t>(-1);
    leaveCondemned();
    solved = false;
  }
  stats_.searchSeconds = timer.seconds() - stats_.reduceSeconds;
  stats_.collisionChecks = model_->collisionChecks();
  result.stats = stats_;
  for (std::size_t u = 0; u < model_->unitCount(); ++u) {
    const Unit& un = model_->unit(static_cast<int>(u));
    result.roadmaps.push_back(
        {un.name, un.roadmap->nodeCount(), un.roadmap->edgeCount(), un.roadmap->componentCount()});
  }
  if (solved) {
    result.status = PlannerResult::Status::kSolved;
    result.solution = solutionOf(plan->history, plan->geo);
    stats_.collisionChecks = model_->collisionChecks();
    result.stats = stats_;
    for (const auto& st : result.solution->steps) result.plan.push_back(st.label);
  } else {
    result.status = PlannerResult::Status::kLimit;
    result.explanation = explain();
  }
  return result;
}

// ---------------------------------------------------------------- output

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

bool HybridPlanner::crossesCondemned(const History& history) const {
  for (const auto& st : history)
    if (st->kind == ActionKind::kMotion && model_->crossesCondemned(st->path)) return true;
  return false;
}

void HybridPlanner::leaveCondemned() {
  for (auto& st : states_)
    if (!st->left && crossesCondemned(st->history)) {
      st->left = true;
      ++stats_.leftStates;
    }
  for (auto& st : states_) {
    if (st->left) continue;
    for (Option& o : st->options)
      if (o.result && crossesCondemned(o.result->history)) {
        o.result.reset();
        o.evaluated = false;
      }
  }
  if (goal_ != static_cast<std::size_t>(-1) && states_[goal_]->left) goal_ = static_cast<std::size_t>(-1);
  while (states_[last_]->left) last_ = states_[last_]->parent;
}

bool HybridPlanner::isLeft(std::size_t s) const { return states_.at(s)->left; }

std::vector<MotionPath> HybridPlanner::motionsOf(std::size_t s) const {
  std::vector<MotionPath> out;
  for (const auto& st : states_.at(s)->history)
    if (st->kind == ActionKind::kMotion) out.push_back(st->path);
  return out;
}

bool HybridPlanner::certified(Replayed& plan) {
  for (int round = 0;; ++round) {
    bool all = true;
    for (const auto& st : plan.history)
      if (st->kind == ActionKind::kMotion && st->path.nodes.size() >= 2) all = model_->certifyStatic(st->path) && all;
    if (all) return true;
    if (round == 3) return false;
    auto again = replayWithout(plan.history, static_cast<std::size_t>(-1));
    if (trace_)
      std::fprintf(stderr, "an edge of the plan is not proven free of the static world: replay %s\n",
                   again ? "reaches the goal" : "fails, the search goes on");
    if (!again) return false;
    ++stats_.certificationReplays;
    plan = std::move(*again);
  }
}

Solution HybridPlanner::reducedSolutionOf(std::size_t s) {
  const State& st = *states_.at(s);
  if (!isGoal(s)) throw std::invalid_argument("reducedSolutionOf: state " + std::to_string(s) + " is not a goal state");
  Replayed found;
  found.history = st.history;
  found.geo = st.geo;
  found.facts = st.facts;
  Replayed reduced = reduce(std::move(found));
  return solutionOf(reduced.history, reduced.geo);
}

Solution HybridPlanner::solutionOf(const History& history, const GeoState& finalGeo) const {
  const task::Task& task = problem_->task;
  const geometry::World& w = model_->world();
  Solution out;
  for (const auto& stepPtr : history) {
    const Step& step = *stepPtr;
    SolutionStep o;
    o.op = step.op.value();
    o.label = task.operatorName(step.op);
    o.kind = step.kind;
    if (step.robotIndex >= 0) o.robot = w.robotIds()[static_cast<std::size_t>(step.robotIndex)];
    o.before = snapshotOf(*model_, step.before);
    if (step.kind == ActionKind::kMotion) {
      const Unit& un = model_->unit(step.path.unit);
      o.mover = un.robot;
      for (NodeId n : step.path.nodes) o.path.push_back(model_->toVector(un.roadmap->config(n)));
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
  for (const auto& [n, who] : top(blockers_))
    out.push_back("motions blocked by " + who + " (" + std::to_string(n) + " times)");
  return out;
}

}  // namespace asymov::hybrid
