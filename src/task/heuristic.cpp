#include "task/heuristic.hpp"

#include <algorithm>
#include <stdexcept>

#include "task/heuristics.hpp"
#include "task/registry.hpp"

namespace asymov::task {

Heuristic::Heuristic(const Task& task, CostType costType) : task_(task), costType_(costType), scratch_(task) {}

Cost Heuristic::checkedCompute(StateView state, std::vector<OperatorId>* preferred) {
  if (state.words().size() != static_cast<std::size_t>(factWords(task_)))
    throw std::invalid_argument(name() + " heuristic: state of another task (word count differs)");
  Cost h = compute(state, preferred);
  if (preferred) {
    std::sort(preferred->begin(), preferred->end());
    preferred->erase(std::unique(preferred->begin(), preferred->end()), preferred->end());
  }
  return h;
}

Cost Heuristic::evaluate(StateView state) { return checkedCompute(state, nullptr); }

Cost Heuristic::evaluate(StateView state, std::vector<OperatorId>& preferred) {
  preferred.clear();
  return checkedCompute(state, &preferred);
}

Cost Heuristic::evaluate(std::span<const FactId> trueFacts) {
  scratch_.assign(trueFacts);
  return checkedCompute(scratch_.view(), nullptr);
}

Cost Heuristic::evaluate(std::span<const FactId> trueFacts, std::vector<OperatorId>& preferred) {
  scratch_.assign(trueFacts);
  preferred.clear();
  return checkedCompute(scratch_.view(), &preferred);
}

std::unique_ptr<Heuristic> createHeuristic(const Task& task, std::string_view name, CostType costType) {
  return heuristicRegistry().at(name).value.create(task, costType);
}

GoalCountHeuristic::GoalCountHeuristic(const Task& task, CostType costType)
    : Heuristic(task, costType), goal_(task.goal()) {
  std::sort(goal_.begin(), goal_.end());
  goal_.erase(std::unique(goal_.begin(), goal_.end()), goal_.end());
}

Cost GoalCountHeuristic::compute(StateView state, std::vector<OperatorId>*) {
  Cost missing = 0;
  for (FactId g : goal_)
    if (!state.contains(g)) ++missing;
  return missing;
}

}  // namespace asymov::task
