#pragma once
// An independent plan validator working on the parsed (lifted) domain and problem, not on the
// grounded task, so that it also catches mistakes of the grounder and of the searches.
//
// It applies the plan step by step to a set of ground atoms: it checks each step's action and
// arguments, evaluates the precondition under the step's binding (quantifiers over the objects
// of their type, conditional effects evaluated in the state before the step), and says which
// step fails and why (the first false literal of the precondition), or that the goal does not
// hold at the end, or the plan's cost (total-cost when the problem minimises it, otherwise the
// number of steps).
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "pddl/ast.hpp"

namespace asymov::task {

// One step of a plan file: "(action arg ...)", optionally prefixed by a time "0.000:" and
// followed by a duration "[1]" as in IPC temporal plans. Comment lines start with ';'.
struct PlanStep {
  std::string action;
  std::vector<std::string> arguments;
  SourceLocation where;
};

// Throws InputError naming the plan file, line and column on malformed lines.
std::vector<PlanStep> parsePlan(const std::string& text, const std::string& file);
std::vector<PlanStep> parsePlanFile(const std::string& path);

struct ValidationResult {
  bool valid = false;
  int failedStep = 0;        // 1-based step that cannot be applied; 0 when none
  bool goalFailed = false;   // every step applied but the goal is false at the end
  std::string reason;        // why it failed, e.g. "precondition (clear b) is false"
  std::int64_t cost = 0;     // plan cost when valid
  bool generalCost = false;  // cost is total-cost (true) or the number of steps (false)
  int steps = 0;

  // One line for the user: "plan valid: 11 steps, cost 11 (unit cost)" or
  // "step 3 (pick-up a): precondition (clear a) is false".
  std::string summary(const std::vector<PlanStep>& plan) const;
};

ValidationResult validatePlan(const pddl::Domain& domain, const pddl::Problem& problem,
                              const std::vector<PlanStep>& plan);

}  // namespace asymov::task
