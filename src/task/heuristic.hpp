#pragma once
// Heuristic estimates of the cost from a state to the goal of a Task.
//
// A heuristic reads a state as a bitset of true facts (StateView: a registered state or any
// bitset the caller keeps) or as a plain list of true facts, and returns an integer estimate or
// kInfiniteCost for a dead end. Heuristics keep scratch buffers, so one object must not be used
// from two threads at once. Concrete heuristics are in heuristics.hpp; createHeuristic() makes
// one by name.
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "task/state_registry.hpp"
#include "task/task.hpp"

namespace asymov::task {

// How operator costs are read by heuristics and searches.
//   kUnit:   every operator costs 1, internal operators (schema < 0) cost 0;
//   kNormal: the task's own costs.
enum class CostType { kUnit, kNormal };

inline constexpr Cost kInfiniteCost = std::numeric_limits<Cost>::max();

inline Cost adjustedCost(const Task& task, OperatorId op, CostType type) {
  if (type == CostType::kNormal) return task.operatorCost(op);
  return task.isInternal(op) ? 0 : 1;
}

class Heuristic {
 public:
  explicit Heuristic(const Task& task, CostType costType);
  virtual ~Heuristic() = default;
  Heuristic(const Heuristic&) = delete;
  Heuristic& operator=(const Heuristic&) = delete;

  virtual std::string name() const = 0;
  const Task& task() const { return task_; }
  CostType costType() const { return costType_; }

  // The estimate for `state`, or kInfiniteCost for a dead end.
  Cost evaluate(StateView state);
  // Same, and replaces the content of `preferred` with the helpful actions of the state
  // (operators applicable in it, sorted by id); empty when the heuristic has none.
  Cost evaluate(StateView state, std::vector<OperatorId>& preferred);
  // The same for a plain list of true facts.
  Cost evaluate(std::span<const FactId> trueFacts);
  Cost evaluate(std::span<const FactId> trueFacts, std::vector<OperatorId>& preferred);

  // Whether evaluate() fills the preferred operators.
  virtual bool providesPreferredOperators() const { return false; }
  // True when an infinite estimate proves that no plan exists from the state (the relaxation
  // heuristics: the goal is not reachable even when deletes are ignored).
  virtual bool deadEndsAreReliable() const { return true; }

 protected:
  // `preferred` is null when the caller does not want them; otherwise it is empty on entry.
  virtual Cost compute(StateView state, std::vector<OperatorId>* preferred) = 0;

  const Task& task_;
  const CostType costType_;

 private:
  Cost checkedCompute(StateView state, std::vector<OperatorId>* preferred);
  FactSet scratch_;
};

// A heuristic of the registry (task/registry.hpp: ff, add, max, goalcount); throws
// std::invalid_argument naming the registered ones for another name.
std::unique_ptr<Heuristic> createHeuristic(const Task& task, std::string_view name, CostType costType);

}  // namespace asymov::task
