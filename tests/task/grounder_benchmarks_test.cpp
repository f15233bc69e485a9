// Grounding every bundled IPC instance (benchmarks/pddl, listed in reference.tsv): the task is the
// same each time, its operators are those of the domain, its complement facts stay consistent, a
// plan found on it is valid for the lifted problem, and so is every explored transition. How long
// grounding takes is measured by `asymov bench-pddl benchmarks/pddl` (the "ground" column), not here.
#include <gtest/gtest.h>

#include <cstdio>
#include <deque>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "grounded_task.hpp"
#include "pddl/parser.hpp"
#include "task/grounder.hpp"
#include "task/search.hpp"
#include "task/validator.hpp"

namespace asymov::task {
namespace {

using namespace asymov::task::test;

const std::string kBenchmarks = std::string(ASYMOV_SOURCE_DIR) + "/benchmarks/pddl/";

std::vector<std::pair<std::string, std::string>> referenceInstances() {
  std::ifstream in(kBenchmarks + "reference.tsv");
  std::vector<std::pair<std::string, std::string>> out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string domain, problem;
    if (std::getline(fields, domain, '\t') && std::getline(fields, problem, '\t')) out.emplace_back(domain, problem);
  }
  return out;
}

// The plan of a search as steps for the lifted validator, which does not look at the Task.
std::vector<PlanStep> planSteps(const Task& t, const std::vector<OperatorId>& plan) {
  std::vector<PlanStep> steps;
  for (OperatorId o : plan) {
    if (t.isInternal(o)) continue;
    PlanStep step;
    step.action = t.schemaNames()[static_cast<std::size_t>(t.operatorSchema(o))];
    for (std::int32_t a : t.operatorArguments(o))
      step.arguments.push_back(t.objectNames()[static_cast<std::size_t>(a)]);
    steps.push_back(std::move(step));
  }
  return steps;
}

TEST(GrounderBenchmarks, EveryInstanceGroundsTheSameTwiceAndItsPlansAreValid) {
  const auto instances = referenceInstances();
  ASSERT_EQ(instances.size(), 21u);
  std::printf("%-26s %7s %7s %7s %7s\n", "domain", "facts", "compl", "ops", "atoms");
  for (const auto& [name, problemFile] : instances) {
    SCOPED_TRACE(name);
    const pddl::Domain domain = pddl::parseDomainFile(kBenchmarks + name + "/domain.pddl");
    const pddl::Problem problem = pddl::parseProblemFile(kBenchmarks + name + "/" + problemFile, domain);
    GroundingResult r = ground(domain, problem);
    const GroundingResult again = ground(domain, problem);
    ASSERT_EQ(again.task.numFacts(), r.task.numFacts());  // deterministic
    ASSERT_EQ(again.task.numOperators(), r.task.numOperators());
    const Task& t = r.task;
    int complements = 0;
    for (int f = 0; f < t.numFacts(); ++f) complements += t.fact(FactId(f)).negated;
    std::printf("%-26s %7d %7d %7d %7lld\n", name.c_str(), t.numFacts(), complements, t.numOperators(),
                static_cast<long long>(r.reachableAtoms));
    EXPECT_TRUE(r.goalReachable);
    EXPECT_GT(t.numFacts(), 0);
    EXPECT_GT(t.numOperators(), 0);
    EXPECT_FALSE(t.goal().empty());
    EXPECT_EQ(r.groundedOperators, t.numOperators());
    EXPECT_EQ(t.usesActionCosts(), problem.minimizeTotalCost);
    // Operators print only the original parameters; names are "(action args)" in lower case.
    for (int o = 0; o < t.numOperators(); ++o) {
      const OperatorId op(o);
      if (t.isInternal(op)) continue;
      const pddl::ActionDecl& action = domain.actions[static_cast<std::size_t>(t.operatorSchema(op))];
      ASSERT_EQ(t.operatorArguments(op).size(), action.parameters.size());
      ASSERT_EQ(t.operatorName(op).rfind("(" + action.name, 0), 0u);
      ASSERT_GE(t.operatorCost(op), 0);
    }
    checkComplementsInvariant(t, 3000);
    // Soundness end to end: a plan found on the task is valid for the lifted problem.
    SearchConfig config;
    config.costType = CostType::kUnit;
    const SearchResult found = runSearch(t, config, StopCondition::timeLimit(20.0));
    ASSERT_EQ(found.status, SearchStatus::kSolved) << found.reason;
    const std::vector<PlanStep> steps = planSteps(t, found.plan);
    const ValidationResult valid = validatePlan(domain, problem, steps);
    EXPECT_TRUE(valid.valid) << valid.summary(steps);
    Cost cost = 0;
    for (OperatorId o : found.plan) cost += t.operatorCost(o);
    if (valid.valid) {
      EXPECT_EQ(valid.cost, cost) << "the task's costs differ from the problem's";
    }
  }
}

// Every transition of the grounded task from the first explored states is applicable in the
// lifted semantics (the validator does not look at the Task), and the task's goal test agrees
// with the lifted goal: checks quantifiers, disjunctions, conditional effects and complements.
TEST(GrounderBenchmarks, ExploredTransitionsAreValidInTheLiftedSemantics) {
  for (const auto& [name, problemFile] : referenceInstances()) {
    SCOPED_TRACE(name);
    const pddl::Domain domain = pddl::parseDomainFile(kBenchmarks + name + "/domain.pddl");
    const pddl::Problem problem = pddl::parseProblemFile(kBenchmarks + name + "/" + problemFile, domain);
    const Task t = ground(domain, problem).task;
    std::map<State, std::vector<OperatorId>> pathTo;
    std::deque<State> queue{initialState(t)};
    pathTo[queue.front()] = {};
    int checkedStates = 0, checkedTransitions = 0;
    while (!queue.empty() && checkedStates < 150) {
      const State s = queue.front();
      queue.pop_front();
      ++checkedStates;
      const std::vector<OperatorId> path = pathTo[s];
      const ValidationResult here = validatePlan(domain, problem, planSteps(t, path));
      ASSERT_EQ(here.failedStep, 0) << here.summary(planSteps(t, path));
      EXPECT_EQ(here.valid, holds(s, t.goal())) << "goal test disagrees";
      for (int o = 0; o < t.numOperators() && checkedTransitions < 4000; ++o) {
        if (!holds(s, t.preconditions(OperatorId(o)))) continue;
        std::vector<OperatorId> longer = path;
        longer.push_back(OperatorId(o));
        const State next = apply(t, s, OperatorId(o));
        if (!t.isInternal(OperatorId(o))) {
          ++checkedTransitions;
          const std::vector<PlanStep> steps = planSteps(t, longer);
          const ValidationResult v = validatePlan(domain, problem, steps);
          ASSERT_EQ(v.failedStep, 0) << v.summary(steps);
        }
        if (pathTo.emplace(next, longer).second) queue.push_back(next);
      }
    }
    EXPECT_GT(checkedTransitions, 0);
  }
}

}  // namespace
}  // namespace asymov::task
