#pragma once
// aSyMov's search (paper §5): a forward search over hybrid states, each made of the symbolic
// state (the task's facts, `on` facts included) and the geometric state (for every robot a node
// of one of its roadmaps, for every object a placement or its holder), with the history of
// steps that led there. Each search step selects a state of the front (usually the last one
// reached), evaluates its applicable actions (geometric ones validated against the other robots
// and objects, with adaptation) and the learning action, and chooses among them by cost plus
// heuristic with a random part that never vanishes. See docs/hybrid.md.
//
//   auto problem = HybridProblem::load("examples/forklifts/problem1.links.yaml");
//   HybridPlanner planner(problem, PlannerOptions{});
//   PlannerResult r = planner.solve();
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/rng.hpp"
#include "hybrid/geometric_model.hpp"
#include "hybrid/problem.hpp"
#include "hybrid/solution.hpp"
#include "task/heuristics.hpp"
#include "task/successor_generator.hpp"

namespace asymov::hybrid {

enum class HeuristicMode { kHybrid, kSymbolic, kNone };
enum class Strategy { kPlan, kUniform, kAuto };
const char* toString(HeuristicMode mode);
const char* toString(Strategy strategy);
std::optional<HeuristicMode> heuristicModeFromName(const std::string& name);
std::optional<Strategy> strategyFromName(const std::string& name);

struct PlannerOptions {
  std::uint64_t seed = 1;
  double timeLimit = 60.0;      // seconds of search (after set-up)
  std::uint64_t stepLimit = 0;  // search steps; 0: none
  HeuristicMode heuristic = HeuristicMode::kHybrid;
  Strategy strategy = Strategy::kAuto;
  // false: static roadmaps (grown first by staticLearning learning actions per learning unit,
  // then no learning during the search), as the paper measured its table.
  bool learning = true;
  std::size_t staticLearning = 10;
  double lastStateProbability = 0.85;      // select the last state reached
  double temperature = 0.5;                // of the softmin over cost + heuristic
  double randomFloor = 0.05;               // every option keeps at least this share / options
  double costScale = 10.0;                 // a motion costs 1 + length / costScale
  std::size_t adaptationAlternatives = 6;  // nodes tried when re-instantiating a position
  // Validation and adaptation (§5.4): a motion or a place blocked by another robot or object
  // re-instantiates that robot's or object's position and tries again. Off: blocked stays
  // blocked (progressive instantiation of the acting robot's own node still happens).
  bool adaptBlockers = true;
  double revisitPenalty = 3.0;  // added to an action that leads to a known state
  // Per search step: one applicable motion of the selected state is evaluated again towards a
  // random node of its accessibility list (new geometric choices even with static roadmaps).
  double variantProbability = 0.15;
  // Taken off the score of an action that moves a robot, or takes an object, that blocks
  // another action of the same state (a hint to clear the way; the paper's adaptation only
  // re-instantiates positions).
  double clearingBonus = 2.0;
  // After the search: drop every step whose removal (with what then no longer applies) keeps the
  // plan valid, symbolically and geometrically (the rest replayed and validated again).
  bool reducePlan = true;
  double learningChecksScale = 20000.0;  // collision checks per learning action worth 1 of cost             // added to
                                         // an action that leads to a known state
  // auto strategy: after this many learning actions of `plan` without a new applicable
  // action, `uniform` for as many.
  std::size_t autoSwitchAfter = 12;
  GeometricOptions geometry;
  // Called about every progressSeconds with the search's progress (for a terminal display).
  struct Progress {
    double seconds = 0.0;
    std::uint64_t steps = 0;
    std::size_t states = 0;
    std::size_t nodes = 0;
    int bestHeuristic = 0;
  };
  std::function<void(const Progress&)> progress;
  double progressSeconds = 0.25;
};

struct PlannerStats {
  std::uint64_t steps = 0;  // search steps (one selection and one choice each)
  std::size_t states = 0;   // hybrid states created
  std::uint64_t learningActions = 0;
  std::uint64_t usefulLearning = 0;  // learning actions that added a node, a merge or a placement
  std::uint64_t actionsApplied = 0;
  std::uint64_t evaluations = 0;       // (state, action) evaluations
  std::uint64_t pendingWoken = 0;      // pending actions put back by a component merge
  std::uint64_t blockedMotions = 0;    // motions blocked by other robots or objects
  std::uint64_t adaptations = 0;       // motions made possible by re-instantiating another's position
  std::uint64_t reinstantiations = 0;  // progressive instantiations (place or pick)
  std::uint64_t duplicates = 0;
  std::uint64_t collisionChecks = 0;
  double setupSeconds = 0.0;
  double staticSeconds = 0.0;  // growing static roadmaps
  double searchSeconds = 0.0;
  double learningSeconds = 0.0;  // within the search
  int initialHeuristic = 0;
  std::size_t planLengthFound = 0;  // before the plan reduction
  // Replays of the plan after an edge of one of its motions could not be certified free of the
  // static world (GeometricModel::certifyStatic).
  std::size_t certificationReplays = 0;
  std::size_t rejectedGoals = 0;  // goal states left because their plan could not be certified
  std::size_t leftStates = 0;     // states left because their histories cross a condemned edge
  bool planCertified = false;     // every motion of the plan returned proven free of the static world
  double reduceSeconds = 0.0;
};

struct RoadmapSummary {
  std::string name;
  std::size_t nodes = 0, edges = 0, components = 0;
};

struct PlannerResult {
  enum class Status { kSolved, kLimit, kUnsolvable };
  Status status = Status::kLimit;
  std::optional<Solution> solution;
  std::vector<std::string> plan;  // the grounded actions, "(goto forklift-1 a b transit)"
  PlannerStats stats;
  std::vector<RoadmapSummary> roadmaps;
  std::vector<std::string> explanation;  // when not solved: what stood in the way
  std::string stopReason;
};
const char* toString(PlannerResult::Status status);

class HybridPlanner {
 public:
  HybridPlanner(const HybridProblem& problem, PlannerOptions options);
  ~HybridPlanner();
  HybridPlanner(const HybridPlanner&) = delete;
  HybridPlanner& operator=(const HybridPlanner&) = delete;

  PlannerResult solve();

  // ---- finer control, for tests and tools
  // Sets up the initial state (and the static roadmaps when learning is off).
  void start();
  // One search step; true when a goal state has been reached.
  bool step();
  GeometricModel& model() { return *model_; }
  const PlannerStats& stats() const { return stats_; }
  std::size_t stateCount() const { return states_.size(); }

  // One action evaluated in a state.
  struct Evaluation {
    enum class Status { kApplicable, kPending, kBlocked, kInvalid };
    Status status = Status::kInvalid;
    double cost = 0.0;
    std::string why;  // pending / blocked: what stands in the way
    // blocked: the robots (World::robotIds() indices) and objects (World::objectIds() indices)
    // found in the way
    std::vector<int> blockingRobots, blockingObjects;
  };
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
  std::size_t goalState() const { return goal_; }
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
  // uniform; indices into model().learningUnits()), sorted, without repeats.
  std::vector<int> learningCandidates(std::size_t s, Strategy strategy);

 private:
  struct Step;
  // A state's history: its steps are shared, never changed once made (a replay makes new ones).
  using History = std::vector<std::shared_ptr<const Step>>;
  struct State;
  struct Option;
  struct Replayed;

  // The heuristic of a state (facts and geometry), the operators in `excluded` left out of the
  // relaxation.
  int heuristic(const std::vector<std::uint64_t>& facts, const GeoState& geo,
                std::span<const task::OperatorId> excluded = {});
  // What a blocked action was found to need first (see docs/hybrid.md, "requirements"): a fact
  // (the door open: its body is what blocked) or an object away from the placement where it
  // blocked.
  struct Requirement {
    std::optional<task::FactId> fact;
    int object = -1, placement = -1;
    bool operator==(const Requirement&) const = default;
  };
  void learnRequirements(const State& state, const Option& option);
  bool unmet(const Requirement& req, task::StateView facts, const GeoState& geo) const;
  int connectivityTerm(const std::vector<std::uint64_t>& facts, const GeoState& geo,
                       const std::vector<task::OperatorId>& relaxed);
  void evaluateOption(std::size_t s, Option& option);
  void scoreOption(Option& option);  // its result's heuristic, now
  void refineHeuristic(State& state);
  std::optional<Replayed> applyGeometric(const History& history, const GeoState& geo,
                                         const std::vector<std::uint64_t>& facts, task::OperatorId op, Evaluation& eval,
                                         bool adapt);
  // What stood in the way of a re-instantiated motion (names for the explanation, indices for
  // the clearing bonus).
  struct Blockers {
    std::vector<std::string> names;
    std::vector<int> objects, robots;
  };
  std::optional<Replayed> replayFrom(const History& history, std::size_t k, motion::NodeId target,
                                     Blockers* blockers = nullptr);
  std::optional<Replayed> reinstantiate(const History& history, int robotIndex,
                                        const std::function<bool(int unit, motion::NodeId)>& accept,
                                        bool* noCandidate = nullptr, Blockers* blockers = nullptr);
  std::optional<Replayed> adaptBlockers(
      const History& history, const GeoState& geo, const std::vector<int>& objects, const std::vector<int>& robots,
      const std::function<std::optional<Replayed>(const Replayed&, Evaluation&)>& retry, Evaluation& eval);
  std::optional<Replayed> replayMovedLast(const History& history, std::size_t k,
                                          std::span<const motion::NodeId> targets, Blockers* blockers);
  bool reapply(Replayed& cur, const Step& step);
  Replayed prefixOf(const History& history, std::size_t k) const;
  std::optional<MotionPath> pathAvoiding(const RobotAt& at, std::span<const motion::NodeId> targets,
                                         const GeoState& geo, Blockers* blockers);
  void appendMotion(Replayed& cur, const Step& step, MotionPath path);
  // The history replayed from the initial state without its step `drop` (and without the later
  // steps that then no longer apply), and with step `replace` (if any) done by operator `with`
  // instead; nullopt unless it still reaches the goal.
  std::optional<Replayed> replayWithout(const History& history, std::size_t drop,
                                        std::size_t replace = static_cast<std::size_t>(-1),
                                        task::OperatorId with = task::OperatorId());
  Replayed reduce(Replayed plan);
  // Certifies every motion's edges free of the static world; while one cannot be (it is then
  // condemned), replays the plan (each motion re-planned to its target node), at most three
  // times. False when the plan still has an edge not proven free (no replay reached the goal).
  bool certified(Replayed& plan);
  bool crossesCondemned(const History& history) const;
  // The motion operators that take `entity` from position `from` to `to` (object indices).
  std::vector<task::OperatorId> motionsBetween(int entity, int from, int to) const;
  Solution solutionOf(const History& history, const GeoState& finalGeo) const;
  std::optional<std::size_t> findState(const std::vector<std::uint64_t>& facts, const GeoState& geo) const;
  std::size_t addState(std::size_t parent, Replayed&& r, task::OperatorId op);
  std::size_t selectState();
  int chooseLearning(std::size_t s);
  std::vector<task::OperatorId> relaxedPlanOf(const std::vector<std::uint64_t>& facts);
  void onMerge(int unit, motion::ComponentId a, motion::ComponentId b);

  const HybridProblem* problem_;
  PlannerOptions options_;
  Rng rng_;
  std::unique_ptr<GeometricModel> model_;
  task::SuccessorGenerator successors_;
  task::FFHeuristic ff_;
  std::vector<std::unique_ptr<State>> states_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> index_;  // hash -> states
  std::unordered_map<std::uint64_t, std::size_t> symbolicVisits_;      // facts hash -> states
  std::size_t last_ = 0;
  std::size_t goal_ = static_cast<std::size_t>(-1);
  bool started_ = false;
  PlannerStats stats_;
  // Pending actions by (unit, component): (state, operator).
  std::map<std::pair<int, std::int32_t>, std::vector<std::pair<std::size_t, std::int32_t>>> pending_;
  std::vector<std::size_t> woken_;
  std::vector<bool> reached_;  // per fact: true in some state
  // Per operator: what the geometry found it needs first (hybrid heuristic only); their count
  // is the version that tells heuristic values computed before an addition from those after.
  std::vector<std::vector<Requirement>> requirements_;
  std::uint64_t requirementsVersion_ = 0;  // requirements learnt so far
  // Per World::objectIds() index: the `on` facts that take it away from where it rests
  // (its positions other than `initial` ones), and the fact that removes it (links effects).
  std::vector<std::vector<task::FactId>> awayFacts_;
  std::vector<std::optional<task::FactId>> removingFact_;
  // For the explanation.
  std::map<std::string, std::size_t> disconnections_;
  std::map<std::string, std::size_t> blockers_;
  // auto strategy
  std::size_t fruitlessPlanLearning_ = 0;
  std::size_t uniformLeft_ = 0;
  int bestHeuristic_ = 0;
  int trace_ = 0;
  // ASYMOV_TRACE=1: every choice on stderr; 2: and the actions not applicable
  bool randomTarget_ = false;  // applyGeometric: a motion goes to a random node of its list
};

}  // namespace asymov::hybrid
