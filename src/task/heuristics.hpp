#pragma once
// The concrete heuristics: goal count and the delete-relaxation family (h_max, h_add, h_FF).
//
// The relaxation heuristics work, as in Fast Downward, on unary operators: one per (operator,
// add effect), whose preconditions are the operator's preconditions plus the effect's
// conditions. A Dijkstra-style exploration with a bucket queue over integer costs (binary heap
// beyond a large cost) and per-unary-operator counters of unsatisfied preconditions computes
// the cost of every fact; it stops as soon as every goal fact is settled. h_max combines
// preconditions by max, h_add by sum; both are infinite when a goal fact is relaxed-unreachable.
// h_FF is the cost of the relaxed plan formed by the best (h_add) supporters of the goals, each
// operator counted once (as in Fast Downward) except when a conditional effect of it is needed
// whose conditions only become true after its first place in the plan: the plan then applies it
// again, so that the relaxed plan is always a valid sequence in the delete relaxation.
//
// Helpful (preferred) actions, for h_add and h_FF: the operators of the relaxed plan that are
// applicable in the state with the supporting effect firing, i.e. whose unary operator has all
// its preconditions true in the state.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "task/heuristic.hpp"

namespace asymov::task {

// Number of goal facts not true in the state; never infinite, ignores costs.
class GoalCountHeuristic : public Heuristic {
 public:
  GoalCountHeuristic(const Task& task, CostType costType);
  std::string name() const override { return "goalcount"; }
  bool deadEndsAreReliable() const override { return false; }

 protected:
  Cost compute(StateView state, std::vector<OperatorId>* preferred) override;

 private:
  std::vector<FactId> goal_;
};

// Shared machinery of h_max, h_add and h_FF.
class RelaxationHeuristic : public Heuristic {
 public:
  enum class Combine { kMax, kSum };

  std::size_t numUnaryOperators() const { return unaryEffect_.size(); }
  // Operators the following explorations leave out, as if they were not in the task (an empty
  // span brings all of them back). A unary operator shared by several operators (exact
  // duplicates are merged) stays while one of them is left in, at that operator's cost. Used by
  // the hybrid planner to drop actions the geometry has found impossible in a state.
  void setExcludedOperators(std::span<const OperatorId> ops);
  // Facts the following explorations must reach besides the task's goal (an empty span: the
  // task's goal alone). Used by the hybrid planner for what the geometry found a blocked action
  // needs first (a door open before the passage behind it).
  void setExtraGoals(std::span<const FactId> facts);
  // Cost of reaching `f` in the last exploration (kInfiniteCost when unreached or when the
  // exploration stopped before settling it; every fact of the relaxed plan is settled).
  Cost lastFactCost(FactId f) const;

 protected:
  RelaxationHeuristic(const Task& task, CostType costType, Combine combine);

  // Runs the exploration from `state`; returns the h_max or h_add value of the goal.
  Cost explore(StateView state);
  // After explore() with a finite value: the relaxed plan from the best supporters, in an order
  // where every operator's preconditions are reached by earlier ones or true in the state;
  // returns its cost and appends helpful actions to `preferred` when it is not null.
  Cost extractRelaxedPlan(StateView state, std::vector<OperatorId>& plan, std::vector<OperatorId>* preferred);

 private:
  void push(Cost key, std::int32_t fact);
  std::int32_t pop(Cost& key);
  void clearQueue();

  Combine combine_;
  // Unary operators (structure of arrays).
  std::vector<std::int32_t> unaryEffect_;
  std::vector<std::int32_t> unaryOperator_;
  std::vector<Cost> unaryBaseCost_;
  std::vector<std::int32_t> unaryPreCount_;
  std::vector<std::uint32_t> unaryPreBegin_;
  std::vector<std::int32_t> unaryPrePool_;
  std::vector<std::int32_t> noPreconditionUnaries_;
  // Every operator of a unary operator (CSR; the merged duplicates too) and the unary operators
  // of each operator (CSR), with the unary's own operator and cost as built.
  std::vector<std::uint32_t> unaryOpsBegin_;
  std::vector<std::int32_t> unaryOpsPool_;
  std::vector<std::uint32_t> opUnariesBegin_;
  std::vector<std::int32_t> opUnariesPool_;
  std::vector<std::int32_t> builtOperator_;
  std::vector<Cost> builtCost_;
  // Exclusion: per operator, per unary operator (1: every operator of it left out), and the
  // unary operators changed by the current exclusion.
  std::vector<std::uint8_t> operatorExcluded_;
  std::vector<std::uint8_t> unaryOff_;
  std::vector<std::int32_t> touchedUnaries_;
  std::vector<std::int32_t> excludedOperators_;
  // Fact -> unary operators having it as a precondition (CSR).
  std::vector<std::uint32_t> triggerBegin_;
  std::vector<std::int32_t> triggers_;
  std::vector<std::int32_t> goal_;  // the task's goal, then the extra goals
  std::vector<std::uint8_t> isGoal_;
  std::size_t taskGoals_ = 0;

  // Per-evaluation data, reset lazily: an entry whose stamp is not the current evaluation's
  // reads as "unreached" (facts) or "untouched" (unary operators).
  struct FactData {
    std::uint32_t stamp = 0;
    std::int32_t supporter = -1;  // unary operator, -1 when true in the state
    Cost cost = 0;
  };
  struct UnaryData {
    std::uint32_t stamp = 0;
    std::int32_t remaining = 0;
    Cost cost = 0;
  };
  void newEvaluationStamp();
  std::vector<FactData> factData_;
  std::vector<UnaryData> unaryData_;
  std::uint32_t evalStamp_ = 0;
  // Monotone queue: buckets for small keys, a heap beyond.
  std::vector<std::vector<std::int32_t>> buckets_;
  std::size_t currentBucket_ = 0, maxUsedBucket_ = 0, bucketed_ = 0;
  std::vector<std::pair<Cost, std::int32_t>> heap_;

  // Relaxed plan extraction.
  std::vector<std::uint32_t> factMark_, opMark_, preferredMark_;
  std::vector<std::int32_t> factAvailable_;   // plan position that makes the fact true, -1: state
  std::vector<std::int32_t> opLastPosition_;  // last plan position of the operator
  std::uint32_t stamp_ = 0;
  std::vector<std::int32_t> stack_;
};

class MaxHeuristic : public RelaxationHeuristic {
 public:
  MaxHeuristic(const Task& task, CostType costType);
  std::string name() const override { return "max"; }

 protected:
  Cost compute(StateView state, std::vector<OperatorId>* preferred) override;
};

class AdditiveHeuristic : public RelaxationHeuristic {
 public:
  AdditiveHeuristic(const Task& task, CostType costType);
  std::string name() const override { return "add"; }
  bool providesPreferredOperators() const override { return true; }

 protected:
  Cost compute(StateView state, std::vector<OperatorId>* preferred) override;

 private:
  std::vector<OperatorId> plan_;
};

class FFHeuristic : public RelaxationHeuristic {
 public:
  FFHeuristic(const Task& task, CostType costType);
  std::string name() const override { return "ff"; }
  bool providesPreferredOperators() const override { return true; }

  // The relaxed plan itself (operators in an order valid in the delete relaxation), or nullopt
  // when the goal is relaxed-unreachable. Its cost under costType() is the h_FF value.
  std::optional<std::vector<OperatorId>> relaxedPlan(StateView state);
  std::optional<std::vector<OperatorId>> relaxedPlan(std::span<const FactId> trueFacts);

 protected:
  Cost compute(StateView state, std::vector<OperatorId>* preferred) override;

 private:
  std::vector<OperatorId> plan_;
  FactSet scratchFacts_;
};

}  // namespace asymov::task
