#pragma once
// Plans: IPC output format, cost, and replay on the Task.
#include <span>
#include <string>
#include <vector>

#include "task/task.hpp"

namespace asymov::task {

// The plan in IPC format: one "(action arg ...)" line per non-internal operator, then
// "; cost = N (unit cost)", or "(general cost)" when the task uses action costs; N is the sum
// of the task's costs of all operators, internal ones included (they cost 0 unless the grounder
// says otherwise).
std::string formatPlan(const Task& task, const std::vector<OperatorId>& plan);

// The PDDL spelling of one operator, "(action arg ...)".
std::string formatOperator(const Task& task, OperatorId op);

// Sum of the task's own operator costs.
Cost planCost(const Task& task, std::span<const OperatorId> plan);

// Replay of a plan from the initial state.
struct PlanCheck {
  bool valid = false;
  int failedStep = -1;  // index of the first inapplicable operator, or -1
  std::string message;  // empty when valid
};
PlanCheck checkPlan(const Task& task, std::span<const OperatorId> plan);

}  // namespace asymov::task
