#pragma once
// Small random tasks (conditional effects, zero costs, internal operators) for the tests that
// compare heuristics and searches against brute force.
#include <random>
#include <string>
#include <vector>

#include "task/task.hpp"

namespace asymov::task::testing {

// "One in N" odds of each random choice.
struct RandomTaskOdds {
  unsigned conditionalEffect = 3;  // an effect gets a condition
  unsigned deleteEffect = 4;       // an effect deletes instead of adding
  unsigned internalOperator = 10;  // an operator is internal (schema -1)
  unsigned initiallyTrue = 4;      // a fact is in the initial state
};

inline Task randomTask(std::mt19937& rng, int numFacts, int numOperators, const RandomTaskOdds& odds) {
  Task t;
  for (int i = 0; i < numFacts; ++i) {
    Task::FactInfo info;
    info.name = "f" + std::to_string(i);
    t.addFact(std::move(info));
  }
  auto fact = [&] { return FactId(static_cast<int>(rng() % static_cast<unsigned>(numFacts))); };
  for (int o = 0; o < numOperators; ++o) {
    std::vector<FactId> pre;
    for (int k = static_cast<int>(rng() % 3); k > 0; --k) pre.push_back(fact());
    std::vector<Task::EffectSpec> effects;
    for (int k = 1 + static_cast<int>(rng() % 3); k > 0; --k) {
      Task::EffectSpec e;
      if (rng() % odds.conditionalEffect == 0) e.conditions.push_back(fact());
      e.fact = fact();
      e.isAdd = rng() % odds.deleteEffect != 0;
      effects.push_back(e);
    }
    t.addOperator("o" + std::to_string(o), static_cast<Cost>(rng() % 4), pre, effects,
                  rng() % odds.internalOperator == 0 ? -1 : 0);
  }
  std::vector<FactId> init, goal;
  for (int i = 0; i < numFacts; ++i)
    if (rng() % odds.initiallyTrue == 0) init.emplace_back(i);
  for (int k = 1 + static_cast<int>(rng() % 3); k > 0; --k) goal.push_back(fact());
  t.setInitial(init);
  t.setGoal(goal);
  t.setUsesActionCosts(true);
  return t;
}

}  // namespace asymov::task::testing
