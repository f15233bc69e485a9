#include "task/plan.hpp"

#include "task/state_registry.hpp"

namespace asymov::task {

std::string formatOperator(const Task& task, OperatorId op) {
  const std::string& name = task.operatorName(op);
  if (!name.empty() && name.front() == '(') return name;
  return "(" + name + ")";
}

std::string formatPlan(const Task& task, const std::vector<OperatorId>& plan) {
  std::string out;
  for (OperatorId op : plan) {
    if (task.isInternal(op)) continue;
    out += formatOperator(task, op);
    out += '\n';
  }
  out += "; cost = " + std::to_string(planCost(task, plan)) +
         (task.usesActionCosts() ? " (general cost)\n" : " (unit cost)\n");
  return out;
}

Cost planCost(const Task& task, std::span<const OperatorId> plan) {
  Cost c = 0;
  for (OperatorId op : plan) c += task.operatorCost(op);
  return c;
}

PlanCheck checkPlan(const Task& task, std::span<const OperatorId> plan) {
  PlanCheck check;
  FactSet state(task, task.initialFacts());
  FactSet next(task);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const OperatorId op = plan[i];
    if (!op.valid() || op.value() < 0 || op.value() >= task.numOperators()) {
      check.failedStep = static_cast<int>(i);
      check.message = "step " + std::to_string(i + 1) + ": unknown operator id";
      return check;
    }
    for (FactId f : task.preconditions(op)) {
      if (!state.contains(f)) {
        check.failedStep = static_cast<int>(i);
        check.message = "step " + std::to_string(i + 1) + " " + formatOperator(task, op) + ": precondition " +
                        task.factName(f) + " is false";
        return check;
      }
    }
    applyOperator(task, op, state.view(), next.words());
    std::swap(state, next);
  }
  for (FactId g : task.goal()) {
    if (!state.contains(g)) {
      check.message = "goal " + task.factName(g) + " is false at the end of the plan";
      return check;
    }
  }
  check.valid = true;
  return check;
}

}  // namespace asymov::task
