#pragma once
// The forklift examples as the hybrid tests use them: the problems, shared, and lookups by name.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "hybrid/planner.hpp"

namespace asymov::hybrid::examples {

inline std::string example(const std::string& name) {
  return std::string(ASYMOV_SOURCE_DIR) + "/examples/forklifts/" + name;
}

inline const std::shared_ptr<const HybridProblem>& sharedProblem1() {
  static const auto p = HybridProblem::share(HybridProblem::load(example("problem1.links.yaml")));
  return p;
}

inline task::OperatorId operatorNamed(const HybridProblem& p, const std::string& name) {
  for (int o = 0; o < p.task.numOperators(); ++o)
    if (p.task.operatorName(task::OperatorId(o)) == name) return task::OperatorId(o);
  ADD_FAILURE() << "no operator " << name;
  return task::OperatorId();
}

inline HybridPlanner::Evaluation evaluationOf(HybridPlanner& planner, std::size_t state, task::OperatorId op) {
  for (const auto& [o, e] : planner.evaluate(state))
    if (o == op) return e;
  ADD_FAILURE() << "operator not applicable symbolically";
  return {};
}

}  // namespace asymov::hybrid::examples
