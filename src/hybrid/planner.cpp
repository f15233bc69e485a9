// The front of the hybrid search: its states, the evaluation of their actions, the pending
// actions woken by roadmap merges, and the solve loop with the plan's reduction and
// certification. Choosing lives in choice.cpp, applying actions in action_applier.cpp, the
// heuristic in hybrid_heuristic.cpp, the result in planner_output.cpp.
#include "hybrid/planner.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/log.hpp"
#include "core/timer.hpp"
#include "hybrid/planner_state.hpp"
#include "hybrid/tuning.hpp"
#include "task/state_registry.hpp"

namespace asymov::hybrid {

using task::OperatorId;
using tuning::kDeadEnd;

namespace {

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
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

}  // namespace

std::uint64_t factsHash(const std::vector<std::uint64_t>& facts) {
  std::uint64_t h = 1469598103934665603ull;
  for (auto w : facts) h = mix(h, w);
  return h;
}

HybridPlanner::HybridPlanner(std::shared_ptr<const HybridProblem> problem, PlannerOptions options)
    : problem_(std::move(problem)), options_(std::move(options)), rng_(options_.seed), successors_(problem_->task) {
  if (!problem_) throw std::invalid_argument("HybridPlanner: no problem");
  build();
}

HybridPlanner::~HybridPlanner() = default;

void HybridPlanner::build() {
  Timer t;
  GeometricOptions g = options_.geometry;
  g.seed = options_.seed;
  model_ = std::make_unique<GeometricModel>(problem_, g);
  for (std::size_t u = 0; u < model_->unitCount(); ++u) {
    const int unit = static_cast<int>(u);
    model_->unit(unit).roadmap->addMergeListener(
        [this, unit](motion::ComponentId a, motion::ComponentId b, motion::ComponentId) { onMerge(unit, a, b); });
  }
  applier_ = std::make_unique<ActionApplier>(*problem_, *model_, options_, rng_, stats_);
  reducer_ = std::make_unique<PlanReducer>(*problem_, *model_, *applier_, stats_);
  heuristic_ = std::make_unique<HybridHeuristic>(*problem_, *model_, options_.heuristic);
  stats_.setupSeconds = t.seconds();
}

void HybridPlanner::clear() {
  states_.clear();
  index_.clear();
  symbolicVisits_.clear();
  last_ = 0;
  goal_.reset();
  started_ = false;
  pending_.clear();
  woken_.clear();
  reached_.clear();
  disconnections_.clear();
  fruitlessPlanLearning_ = uniformLeft_ = 0;
  bestHeuristic_ = 0;
  stats_ = PlannerStats{};
  rng_ = Rng(options_.seed);
  build();
}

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
    if (std::any_of(st->options.begin(), st->options.end(), [](const Option& o) { return o.woken; })) ++n;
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

// ---------------------------------------------------------------- states

std::optional<std::size_t> HybridPlanner::findState(const std::vector<std::uint64_t>& facts,
                                                    const GeoState& geo) const {
  auto it = index_.find(hashOf(facts, geo));
  if (it == index_.end()) return std::nullopt;
  for (std::size_t s : it->second)
    if (states_[s]->facts == facts && states_[s]->geo == geo) return s;
  return std::nullopt;
}

std::size_t HybridPlanner::addState(std::size_t parent, Reached&& r) {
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
        old.h = old.h0 = heuristic_->value(old.facts, old.geo);
        old.hVersion = heuristic_->version();
        if (isGoal(s) && !goal_) goal_ = s;
      }
      return s;
    }
  auto st = std::make_unique<State>();
  st->facts = std::move(r.facts);
  st->geo = std::move(r.geo);
  st->history = std::move(r.history);
  st->parent = parent;
  st->h = st->h0 = heuristic_->value(st->facts, st->geo);
  st->hVersion = heuristic_->version();
  task::StateView v(st->facts);
  for (int f = 0; f < problem_->task.numFacts(); ++f)
    if (v.contains(task::FactId(f))) reached_[static_cast<std::size_t>(f)] = true;
  ++symbolicVisits_[factsHash(st->facts)];
  states_.push_back(std::move(st));
  const std::size_t id = states_.size() - 1;
  bucket.push_back(id);
  ++stats_.states;
  bestHeuristic_ = std::min(bestHeuristic_, states_[id]->h);
  if (isGoal(id) && !goal_) goal_ = id;
  return id;
}

void HybridPlanner::start() {
  if (started_) return;
  started_ = true;
  reached_.assign(static_cast<std::size_t>(problem_->task.numFacts()), false);
  if (!options_.learning) {
    Timer t;
    for (std::size_t l = 0; l < model_->learningUnits().size(); ++l)
      for (std::size_t i = 0; i < options_.staticLearning; ++i)
        model_->learn(LearningUnitId(static_cast<std::int32_t>(l)));
    stats_.staticSeconds = t.seconds();
  }
  task::FactSet init(problem_->task, problem_->task.initialFacts());
  Reached r;
  r.facts.assign(init.view().words().begin(), init.view().words().end());
  r.geo = model_->initialState(init);
  applier_->setInitial(r.facts, r.geo);
  bestHeuristic_ = kDeadEnd;
  std::size_t s = addState(0, std::move(r));
  stats_.initialHeuristic = states_[s]->h;
  last_ = s;
}

void HybridPlanner::scoreOption(Option& o) {
  o.h = heuristic_->value(o.result->facts, o.result->geo);
  o.hVersion = heuristic_->version();
}

void HybridPlanner::evaluateOption(std::size_t s, Option& o) {
  State& st = *states_[s];
  ++stats_.evaluations;
  o.evaluated = true;
  o.woken = false;
  o.version = model_->version();
  o.result = applier_->apply(st.history, st.geo, st.facts, o.op, o.eval, true);
  heuristic_->learnFrom(st.geo, o.op, o.eval);
  if (o.result) {
    scoreOption(o);
  } else if (o.eval.status == Evaluation::Status::kPending) {
    const ActionGeometry& a = problem_->actions[o.op.index()];
    const EntityId e = problem_->entityOfTaskObject(a.kind == ActionKind::kMotion ? a.entity : a.composed);
    const int r = model_->robotIndex(problem_->entity(e).robot);
    const RobotAt at = st.geo.robots[static_cast<std::size_t>(r)];
    // A motion to an initial position whose one node (the robot's initial node) is where the
    // robot stands, there for another position of the same configuration (a goal configuration
    // equal to the start): no merge can bring another node, so it is not possible from this
    // state. Left pending, every merge of the robot's component woke it and it was evaluated
    // again, to the same answer (1583 times in 3 s of pddlstream-2d/blocked seed 1).
    if (a.kind == ActionKind::kMotion &&
        problem_->position(problem_->positionOfObject[static_cast<std::size_t>(a.to)]).links->at.kind ==
            io::PositionSpec::Kind::kInitial &&
        at.node == model_->unit(at.unit).initialNode) {
      o.eval.status = Evaluation::Status::kInvalid;
      o.eval.why += " (it stands on that position's only node)";
      return;
    }
    auto comp = model_->unit(at.unit).roadmap->componentOf(at.node);
    pending_[{at.unit, comp.value()}].push_back({s, o.op.value()});
    ++disconnections_[o.eval.why];
  }
}

// Motion `op` of the robot that reached `st` by a motion from A to B, going on from B to C: one
// roadmap, the same obstacles, so the parent's own motion from A to C (or the parent itself, for
// C = A) reaches what this one would, and with the parent's choice of nodes. Only where that
// motion exists in the parent and was not ruled out (a symbolic graph of positions keeps its
// chains).
bool HybridPlanner::chainedMotion(const State& st, OperatorId op) const {
  if (st.history.empty() || st.parent >= states_.size()) return false;
  const Step& last = *st.history.back();
  const ActionGeometry& a = problem_->actions[op.index()];
  const ActionGeometry& b = problem_->actions[last.op.index()];
  if (a.kind != ActionKind::kMotion || last.kind != ActionKind::kMotion || a.entity != b.entity || a.from != b.to)
    return false;
  if (a.to == b.from) return true;
  for (const Option& o : states_[st.parent]->options) {
    const ActionGeometry& d = problem_->actions[o.op.index()];
    if (d.kind == ActionKind::kMotion && d.entity == a.entity && d.from == b.from && d.to == a.to)
      return o.evaluated && o.eval.status != Evaluation::Status::kInvalid;
  }
  return false;
}

// Place `op` of an object back at the fixed start pose it was taken from, its robot having only
// moved since: the state before the pick, with the robot at a grasp node of it, has everything
// this one would. Another robot's step in between keeps it (the object held may have let it pass).
bool HybridPlanner::undoesPick(const State& st, OperatorId op) const {
  const ActionGeometry& a = problem_->actions[op.index()];
  if (a.kind != ActionKind::kDecomposition ||
      problem_->position(problem_->positionOfObject[static_cast<std::size_t>(a.objectPosition)]).links->at.kind !=
          io::PositionSpec::Kind::kInitial)
    return false;
  for (auto it = st.history.rbegin(); it != st.history.rend(); ++it) {
    const Step& step = **it;
    const ActionGeometry& b = problem_->actions[step.op.index()];
    if (step.kind == ActionKind::kMotion && b.entity == a.composed) continue;
    return step.kind == ActionKind::kComposition && b.object == a.object && b.objectPosition == a.objectPosition;
  }
  return false;
}

std::vector<std::pair<OperatorId, HybridPlanner::Evaluation>> HybridPlanner::evaluate(std::size_t s) {
  State& st = *states_[s];
  if (!st.evaluated) {
    st.evaluated = true;
    for (OperatorId op : successors_.applicableOperators(task::StateView(st.facts))) {
      if (options_.pruneNeedless && (chainedMotion(st, op) || undoesPick(st, op))) continue;
      Option o;
      o.op = op;
      st.options.push_back(std::move(o));
    }
  }
  for (Option& o : st.options) {
    bool again = !o.evaluated || (o.eval.status == Evaluation::Status::kPending && o.woken) ||
                 (o.eval.status == Evaluation::Status::kBlocked &&
                  model_->version() >= o.version + tuning::kBlockedRetryVersions);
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
  const bool stale = st.hVersion != heuristic_->version();
  if (stale) {
    st.h0 = heuristic_->value(st.facts, st.geo);
    st.hVersion = heuristic_->version();
  }
  if (out == st.excluded && !stale) return;
  st.excluded = out;
  if (out.empty()) {
    st.h = st.h0;
    return;
  }
  const int refined = heuristic_->value(st.facts, st.geo, out);
  if (refined < kDeadEnd) {
    st.h = std::max(st.h0, refined);
    return;
  }
  int used = 0;
  for (OperatorId op : heuristic_->relaxedPlan(st.facts)) used += std::count(out.begin(), out.end(), op) > 0 ? 1 : 0;
  st.h = st.h0 >= kDeadEnd ? kDeadEnd : st.h0 + std::max(1, used);
}

std::optional<std::size_t> HybridPlanner::apply(std::size_t s, OperatorId op) {
  evaluate(s);
  for (Option& o : states_[s]->options) {
    if (o.op != op || !o.result) continue;
    Reached r = *o.result;
    ++stats_.actionsApplied;
    return addState(s, std::move(r));
  }
  return std::nullopt;
}

// ---------------------------------------------------------------- solving

PlannerResult HybridPlanner::solve() {
  if (!problem_->goalReachable) return solve(StopCondition::never());
  start();
  StopCondition stop = StopCondition::timeLimit(options_.timeLimit);
  if (options_.stepLimit) stop = stop | StopCondition::stepLimit(options_.stepLimit);
  return solve(stop);
}

std::optional<Reached> HybridPlanner::certifiedPlanOfGoal(std::optional<Reached>& firstFound,
                                                          std::size_t& firstLength) {
  const State& goal = *states_[*goal_];
  stats_.planLengthFound = static_cast<std::size_t>(
      std::count_if(goal.history.begin(), goal.history.end(),
                    [&](const auto& step) { return !problem_->task.isInternal(step->op); }));
  Reached plan;
  plan.history = goal.history;
  plan.geo = goal.geo;
  plan.facts = goal.facts;
  Timer t;
  if (options_.reducePlan) plan = reducer_->reduce(std::move(plan));
  const bool proven = reducer_->certify(plan);
  stats_.planCertified = proven;
  stats_.reduceSeconds += t.seconds();
  if (proven) return plan;
  log::debug("goal state {} left: its plan has an edge that cannot be certified", *goal_);
  if (!firstFound) {
    firstFound = std::move(plan);
    firstLength = stats_.planLengthFound;
  }
  return std::nullopt;
}

PlannerResult HybridPlanner::solve(const StopCondition& stop) {
  PlannerResult result;
  if (!problem_->goalReachable) {
    result.status = PlannerStatus::kUnsolvable;
    result.stopReason = "the goal is unreachable even without geometry";
    for (const auto& g : problem_->unreachableGoals)
      result.explanation.push_back("goal " + g + " is unreachable symbolically");
    result.stats = stats_;
    return result;
  }
  start();
  Timer timer;
  double nextProgress = options_.progressSeconds;
  std::optional<Reached> plan, first;  // first: the first plan found, should none be proven
  std::size_t firstLength = 0;
  while (!plan) {
    while (!goal_) {
      if (stop(stats_.steps)) {
        result.stopReason = stop.reason();
        break;
      }
      step();
      if (options_.progress && timer.seconds() >= nextProgress) {
        nextProgress = timer.seconds() + options_.progressSeconds;
        options_.progress({timer.seconds(), stats_.steps, states_.size(), model_->totalNodes(), bestHeuristic_});
      }
    }
    if (!goal_) break;
    plan = certifiedPlanOfGoal(first, firstLength);
    if (plan) break;
    if (stats_.rejectedGoals >= tuning::kMaxRejectedGoals) {
      plan = std::move(first);
      stats_.planLengthFound = firstLength;
      break;
    }
    ++stats_.rejectedGoals;
    goal_.reset();
    leaveCondemned();
  }
  // Out of time or steps after a goal state was left: the first plan found, not certified, is
  // still a plan (the fine check of post-processing judges it).
  if (!plan && first) {
    plan = std::move(first);
    stats_.planLengthFound = firstLength;
  }
  stats_.searchSeconds = timer.seconds() - stats_.reduceSeconds;
  fillResult(result, plan);
  return result;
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
  if (goal_ && states_[*goal_]->left) goal_.reset();
  while (states_[last_]->left) last_ = states_[last_]->parent;
}

bool HybridPlanner::isLeft(std::size_t s) const { return states_.at(s)->left; }

std::vector<MotionPath> HybridPlanner::motionsOf(std::size_t s) const {
  std::vector<MotionPath> out;
  for (const auto& st : states_.at(s)->history)
    if (st->kind == ActionKind::kMotion) out.push_back(st->path);
  return out;
}

Solution HybridPlanner::reducedSolutionOf(std::size_t s) {
  const State& st = *states_.at(s);
  if (!isGoal(s)) throw std::invalid_argument("reducedSolutionOf: state " + std::to_string(s) + " is not a goal state");
  Reached found;
  found.history = st.history;
  found.geo = st.geo;
  found.facts = st.facts;
  Reached reduced = reducer_->reduce(std::move(found));
  return solutionOf(reduced.history, reduced.geo);
}

}  // namespace asymov::hybrid
