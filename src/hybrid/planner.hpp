#pragma once
// aSyMov's search (paper §5): a forward search over hybrid states, each made of the symbolic
// state (the task's facts, `on` facts included) and the geometric state (for every robot a node
// of one of its roadmaps, for every object a placement or its holder), with the history of
// steps that led there. Each search step selects a state of the front (usually the last one
// reached), evaluates its applicable actions (geometric ones validated against the other robots
// and objects, with adaptation) and the learning action, and chooses among them by cost plus
// heuristic with a random part that never vanishes. See docs/hybrid.md and, for where each part
// lives, docs/architecture.md.
//
//   auto problem = HybridProblem::share(HybridProblem::load("examples/forklifts/problem1.links.yaml"));
//   HybridPlanner planner(problem, PlannerOptions{});
//   PlannerResult r = planner.solve(StopCondition::timeLimit(10.0));
//   if (hasPlan(r.status)) ...
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/rng.hpp"
#include "core/stop_condition.hpp"
#include "hybrid/evaluation.hpp"
#include "hybrid/geometric_model.hpp"
#include "hybrid/options.hpp"
#include "hybrid/problem.hpp"
#include "hybrid/result.hpp"
#include "hybrid/search_types.hpp"
#include "hybrid/solution.hpp"
#include "task/successor_generator.hpp"

namespace asymov::hybrid {

class ActionApplier;
class HybridHeuristic;
class PlanReducer;

class HybridPlanner {
 public:
  using Evaluation = ActionEvaluation;

  HybridPlanner(std::shared_ptr<const HybridProblem> problem, PlannerOptions options);
  ~HybridPlanner();
  HybridPlanner(const HybridPlanner&) = delete;
  HybridPlanner& operator=(const HybridPlanner&) = delete;

  // Searches until a goal state is reached whose plan, reduced, is certified (PlannerStatus),
  // or `stop` says stop (polled once per search step with the number of steps so far; its clock
  // is the caller's). A goal state whose plan cannot be certified is left and the search goes
  // on (tuning::kMaxRejectedGoals times at most; then the first plan found is returned,
  // kSolvedUncertified).
  PlannerResult solve(const StopCondition& stop);
  // With the options' limits (PlannerOptions::timeLimit seconds after set-up, stepLimit).
  PlannerResult solve();
  // Forgets the search and the roadmaps learnt: the next solve gives what a new planner with the
  // same options would.
  void clear();

  // ---- finer control, for tests and tools
  // Sets up the initial state (and the static roadmaps when learning is off).
  void start();
  // One search step; true when a goal state has been reached.
  bool step();
  GeometricModel& model() { return *model_; }
  const GeometricModel& model() const { return *model_; }
  const HybridProblem& problem() const { return *problem_; }
  const PlannerStats& stats() const { return stats_; }
  std::size_t stateCount() const { return states_.size(); }

  // Evaluates every symbolically applicable action of state `s` (re-using what is still valid).
  std::vector<std::pair<task::OperatorId, Evaluation>> evaluate(std::size_t s);
  // Applies an applicable action of state `s`; returns the new (or existing) state's index.
  std::optional<std::size_t> apply(std::size_t s, task::OperatorId op);
  // States with pending actions that a component merge put back, not yet re-evaluated.
  std::size_t wokenStates() const;
  bool isGoal(std::size_t s) const;
  Solution solutionOf(std::size_t s) const;
  // The plan reduction (PlannerOptions::reducePlan) of goal state `s`'s history, as solve() does it.
  Solution reducedSolutionOf(std::size_t s);
  std::vector<std::string> explain() const;
  const GeoState& geoState(std::size_t s) const;
  // The heuristic of state `s` as the search sees it now (refined by its blocked actions,
  // computed again when the requirements learnt since call for it).
  int heuristicOf(std::size_t s);
  // The goal state reached (and not left), if any.
  std::optional<std::size_t> goalState() const { return goal_; }
  // After edges were condemned (GeometricModel::condemn): the states whose histories cross one
  // are left (never selected again, unless reached again by a history that avoids them), the
  // actions whose results cross one are evaluated again, and a goal state among the left ones is
  // no longer the goal. solve() calls it when it leaves a goal state whose plan could not be
  // certified.
  void leaveCondemned();
  // Was state `s` left by leaveCondemned (and not reached again since)?
  bool isLeft(std::size_t s) const;
  // The motions of state `s`'s history, in order.
  std::vector<MotionPath> motionsOf(std::size_t s) const;
  // The learning units a learning action of state `s` draws from with `strategy` (plan or
  // uniform), sorted, without repeats.
  std::vector<LearningUnitId> learningCandidates(std::size_t s, Strategy strategy);

 private:
  struct State;
  struct Option;

  // ---- the front (planner.cpp)
  void build();  // the model and the search's parts, afresh
  std::optional<std::size_t> findState(const std::vector<std::uint64_t>& facts, const GeoState& geo) const;
  std::size_t addState(std::size_t parent, Reached&& r);
  void evaluateOption(std::size_t s, Option& option);
  // Is motion `op` of state `st` one its parent's own motion makes needless?
  bool chainedMotion(const State& st, task::OperatorId op) const;
  // Is place `op` of state `st` the undoing of its own pick (nothing else having happened)?
  bool undoesPick(const State& st, task::OperatorId op) const;
  void scoreOption(Option& option);  // its result's heuristic, now
  void refineHeuristic(State& state);
  void onMerge(int unit, motion::ComponentId a, motion::ComponentId b);
  bool crossesCondemned(const History& history) const;
  // The reduced and certified plan of the goal state; nullopt when it cannot be certified (the
  // goal state is then left, and the first such plan kept in `firstFound`).
  std::optional<Reached> certifiedPlanOfGoal(std::optional<Reached>& firstFound, std::size_t& firstLength);

  // ---- choosing (choice.cpp)
  std::size_t selectState();
  void tryVariant(State& state);
  struct Choice {
    int option;  // -1: learning
    double score;
  };
  std::vector<Choice> actionChoices(State& state);
  double learningCost(LearningUnitId learningUnit) const;
  std::optional<LearningUnitId> chooseLearning(std::size_t s);
  std::size_t pickSoftmin(const std::vector<Choice>& choices);
  void traceChoice(std::size_t s, const State& st, const std::vector<Choice>& choices, std::size_t pick,
                   std::optional<LearningUnitId> learning) const;

  // ---- the result (planner_output.cpp)
  Solution solutionOf(const History& history, const GeoState& finalGeo) const;
  void fillResult(PlannerResult& result, const std::optional<Reached>& plan) const;

  std::shared_ptr<const HybridProblem> problem_;
  PlannerOptions options_;
  Rng rng_;
  PlannerStats stats_;
  std::unique_ptr<GeometricModel> model_;
  std::unique_ptr<ActionApplier> applier_;
  std::unique_ptr<PlanReducer> reducer_;
  std::unique_ptr<HybridHeuristic> heuristic_;
  task::SuccessorGenerator successors_;
  std::vector<std::unique_ptr<State>> states_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> index_;  // hash -> states
  std::unordered_map<std::uint64_t, std::size_t> symbolicVisits_;      // facts hash -> states
  std::size_t last_ = 0;
  std::optional<std::size_t> goal_;
  bool started_ = false;
  // Pending actions by (unit, component): (state, operator).
  std::map<std::pair<int, std::int32_t>, std::vector<std::pair<std::size_t, std::int32_t>>> pending_;
  std::vector<std::size_t> woken_;
  std::vector<bool> reached_;                          // per fact: true in some state
  std::map<std::string, std::size_t> disconnections_;  // for the explanation
  // auto strategy
  std::size_t fruitlessPlanLearning_ = 0;
  std::size_t uniformLeft_ = 0;
  int bestHeuristic_ = 0;
};

}  // namespace asymov::hybrid
