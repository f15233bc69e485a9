// Choosing, in the hybrid search (paper §5.1, §5.3): which state of the front to extend, which
// of its applicable actions or the learning action to take (a softmin over cost + heuristic with
// a floor, so that every option keeps a chance), and which learning unit a learning action grows
// (the strategies `plan`, `uniform` and `auto`).
#include <algorithm>
#include <cmath>

#include "core/log.hpp"
#include "core/timer.hpp"
#include "hybrid/planner.hpp"
#include "hybrid/planner_state.hpp"
#include "hybrid/tuning.hpp"
#include "task/state_registry.hpp"

namespace asymov::hybrid {

using task::OperatorId;
using K = io::PositionSpec::Kind;
using tuning::kDeadEnd;

bool HybridPlanner::step() {
  start();
  if (goal_) return true;
  ++stats_.steps;
  const std::size_t s = selectState();
  evaluate(s);
  State& st = *states_[s];
  tryVariant(st);
  std::vector<Choice> choices = actionChoices(st);
  std::optional<LearningUnitId> learning;
  if (options_.learning) {
    learning = chooseLearning(s);
    // Valued by the state's heuristic before its blocked actions were left out: learning is
    // what may open a way around them.
    if (learning)
      choices.push_back({-1, learningCost(*learning) + (st.h0 >= kDeadEnd ? tuning::kDeadEndScore : st.h0)});
  }
  if (choices.empty()) return false;
  const std::size_t pick = pickSoftmin(choices);
  traceChoice(s, st, choices, pick, learning);
  if (choices[pick].option < 0) {
    Timer t;
    LearningOutcome out = model_->learn(*learning, &st.geo);
    stats_.learningSeconds += t.seconds();
    ++stats_.learningActions;
    if (out.useful()) ++stats_.usefulLearning;
    ++fruitlessPlanLearning_;
    last_ = s;
    return false;
  }
  Option& o = st.options[static_cast<std::size_t>(choices[pick].option)];
  Reached r = *o.result;
  ++stats_.actionsApplied;
  const std::size_t before = states_.size();
  last_ = addState(s, std::move(r));
  if (states_.size() > before) fruitlessPlanLearning_ = 0;
  if (goal_) log::debug("step {}: goal state {} reached", stats_.steps, *goal_);
  return goal_.has_value();
}

// Sometimes one applicable motion of the state is evaluated again towards a random node of its
// accessibility list: new geometric choices, even with static roadmaps.
void HybridPlanner::tryVariant(State& st) {
  if (!rng_.bernoulli(options_.variantProbability)) return;
  std::vector<std::size_t> motions;
  for (std::size_t i = 0; i < st.options.size(); ++i)
    if (st.options[i].result && problem_->actions[st.options[i].op.index()].kind == ActionKind::kMotion)
      motions.push_back(i);
  if (motions.empty()) return;
  Option& o = st.options[motions[rng_.below(motions.size())]];
  Evaluation ev;
  auto variant = applier_->apply(st.history, st.geo, st.facts, o.op, ev, false, ActionApplier::Target::kRandomNode);
  ++stats_.evaluations;
  if (variant) {
    o.result = std::move(variant);
    o.eval = ev;
    scoreOption(o);
  }
}

// The applicable actions of a state, each scored by its cost + its result's heuristic, with a
// penalty for leading back to a known state and a bonus for clearing what blocks another.
std::vector<HybridPlanner::Choice> HybridPlanner::actionChoices(State& st) {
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
      const EntityId e = problem_->entityOfObject[static_cast<std::size_t>(a.entity)];
      return blockingRobot[static_cast<std::size_t>(model_->robotIndex(problem_->entity(e).robot))];
    }
    if (a.kind == ActionKind::kComposition) {
      const EntityId e = problem_->entityOfObject[static_cast<std::size_t>(a.object)];
      const int k = model_->objectIndex(problem_->entity(e).robot);
      return k >= 0 && blockingObject[static_cast<std::size_t>(k)];
    }
    return false;
  };
  for (std::size_t i = 0; i < st.options.size(); ++i) {
    Option& o = st.options[i];
    if (o.result && o.hVersion != heuristic_->version()) scoreOption(o);
    if (!o.result || o.h >= kDeadEnd) continue;
    // An action that leads back to a known state is worth less than one that explores; so is,
    // less so, one that leads to another geometric variant of facts already reached c times
    // (0.5 log2(1 + c), at most the same penalty): without it, a search stuck where the robots
    // are in each other's way finds new states forever (a robot parked at another node) and
    // never learns.
    double again = findState(o.result->facts, o.result->geo) ? options_.revisitPenalty : 0.0;
    if (again == 0.0) {
      auto it = symbolicVisits_.find(factsHash(o.result->facts));
      const double c = it == symbolicVisits_.end() ? 0.0 : static_cast<double>(it->second);
      again = std::min(options_.revisitPenalty, tuning::kVariantPenalty * std::log2(1.0 + c));
    }
    const double bonus = clears(o.op) ? options_.clearingBonus : 0.0;
    choices.push_back({static_cast<int>(i), o.eval.cost + o.h + again - bonus});
  }
  return choices;
}

// The cost of a learning action on a unit: dearer as its success rate drops, and as its work
// (collision checks per call, a machine-independent measure of its time, so that the same seed
// gives the same plan) grows.
double HybridPlanner::learningCost(LearningUnitId learningUnit) const {
  const LearningUnit& lu = model_->learningUnit(learningUnit);
  double rate = (static_cast<double>(lu.useful) + 1.0) / (static_cast<double>(lu.calls) + 2.0);
  double perCall = lu.calls ? static_cast<double>(lu.checks) / static_cast<double>(lu.calls) : 0.0;
  return 1.0 + tuning::kFailureCost * (1.0 - rate) +
         std::min(tuning::kWorkCostCap, perCall / options_.learningChecksScale) +
         std::min(tuning::kRepeatCostCap, tuning::kRepeatCostPerCall * static_cast<double>(lu.calls));
}

std::size_t HybridPlanner::pickSoftmin(const std::vector<Choice>& choices) {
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
  for (std::size_t i = 0; i < choices.size(); ++i) {
    x -= w[i];
    if (x <= 0) return i;
  }
  return choices.size() - 1;
}

void HybridPlanner::traceChoice(std::size_t s, const State& st, const std::vector<Choice>& choices, std::size_t pick,
                                std::optional<LearningUnitId> learning) const {
  if (!log::enabled(log::Level::kTrace)) return;
  if (choices[pick].option < 0) {
    log::trace("step {} state {} h {}: learn {}", stats_.steps, s, st.h, model_->learningUnit(*learning).name);
  } else {
    const Option& o = st.options[static_cast<std::size_t>(choices[pick].option)];
    log::trace("step {} state {} h {}: {} (cost {:.2f}, h' {})", stats_.steps, s, st.h,
               problem_->task.operatorName(o.op), o.eval.cost, o.h);
  }
  for (const Option& o : st.options)
    if (!o.result) log::trace("    not: {}: {}", problem_->task.operatorName(o.op), o.eval.why);
}

std::size_t HybridPlanner::selectState() {
  if (rng_.bernoulli(options_.lastStateProbability) && !states_[last_]->left) return last_;
  // A state whose pending action a merge put back.
  while (!woken_.empty() && rng_.bernoulli(tuning::kWokenStateProbability)) {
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
  int best = kDeadEnd;
  for (const auto& st : states_)
    if (!st->left) best = std::min(best, st->h);
  std::vector<double> w(n);
  double total = 0.0;
  std::size_t lastIn = 0;  // the initial state is never left (its history is empty)
  for (std::size_t i = 0; i < n; ++i) {
    double d = states_[i]->h >= kDeadEnd ? tuning::kDeadEndScore : states_[i]->h - best;
    w[i] = states_[i]->left ? 0.0 : std::exp(-d) + tuning::kStateSelectionFloor;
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

std::vector<LearningUnitId> HybridPlanner::learningCandidates(std::size_t s, Strategy strategy) {
  if (!states_.at(s)->evaluated) evaluate(s);
  const State& st = *states_[s];
  std::vector<LearningUnitId> units;
  auto addFor = [&](OperatorId op) {
    const ActionGeometry& a = problem_->actions[op.index()];
    std::vector<LearningUnitId> l;
    if (a.kind == ActionKind::kMotion) {
      const EntityId e = problem_->entityOfObject[static_cast<std::size_t>(a.entity)];
      const PositionId p = problem_->positionOfObject[static_cast<std::size_t>(a.to)];
      l = model_->learningFor(e, p);
      // A composition going where it can leave its load: the placements of the load.
      if (problem_->position(p).links->at.kind == K::kGraspPlacement &&
          problem_->entity(e).kind == io::EntityKind::kComposition)
        for (std::size_t q = 0; q < problem_->positions.size(); ++q)
          if (problem_->entity(problem_->positions[q].entity).robot == problem_->entity(e).load) {
            auto more = model_->learningFor(e, PositionId(static_cast<std::int32_t>(q)));
            l.insert(l.end(), more.begin(), more.end());
          }
    } else if (a.kind == ActionKind::kDecomposition) {
      l = model_->learningFor(problem_->entityOfObject[static_cast<std::size_t>(a.composed)],
                              problem_->positionOfObject[static_cast<std::size_t>(a.objectPosition)]);
    }
    // A robot already in one of the entity's roadmaps (a load held with one grasp) moves in that
    // one only: its other roadmaps (the other grasps) are no use from this state.
    const EntityId e = a.kind == ActionKind::kMotion          ? problem_->entityOfTaskObject(a.entity)
                       : a.kind == ActionKind::kDecomposition ? problem_->entityOfTaskObject(a.composed)
                                                              : EntityId();
    if (e.valid()) {
      const RobotAt at = st.geo.robots[static_cast<std::size_t>(model_->robotIndex(problem_->entity(e).robot))];
      if (model_->unit(at.unit).entity == e)
        std::erase_if(l, [&](LearningUnitId u) {
          const LearningUnit& lu = model_->learningUnit(u);
          return lu.kind == LearningUnit::Kind::kRoadmap && lu.unit != at.unit;
        });
    }
    units.insert(units.end(), l.begin(), l.end());
  };
  if (strategy == Strategy::kPlan) {
    for (OperatorId op : heuristic_->relaxedPlan(st.facts)) addFor(op);
  }
  if (strategy == Strategy::kUniform || units.empty()) {
    for (const Option& o : st.options) addFor(o.op);
  }
  if (units.empty())
    for (std::size_t l = 0; l < model_->learningUnits().size(); ++l)
      units.push_back(LearningUnitId(static_cast<std::int32_t>(l)));
  std::sort(units.begin(), units.end());
  units.erase(std::unique(units.begin(), units.end()), units.end());
  return units;
}

std::optional<LearningUnitId> HybridPlanner::chooseLearning(std::size_t s) {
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
  const std::vector<LearningUnitId> units = learningCandidates(s, strategy);
  if (units.empty()) return std::nullopt;
  std::vector<double> w;
  double total = 0.0;
  for (LearningUnitId l : units) {
    const LearningUnit& lu = model_->learningUnit(l);
    double rate = (static_cast<double>(lu.useful) + 1.0) / (static_cast<double>(lu.calls) + 2.0);
    // Productive units more often, much-used ones less (diminishing returns).
    double weight = (tuning::kUnitWeightBase + rate) / (1.0 + tuning::kUnitWeightDecay * static_cast<double>(lu.calls));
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

}  // namespace asymov::hybrid
