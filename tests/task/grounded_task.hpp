#pragma once
// Looking into a grounded Task (names of facts, operators and effects) and simulating it by the
// semantics of task.hpp, for the tests of grounding.
#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <map>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "task/task.hpp"

namespace asymov::task::test {

// ---- looking into a Task

inline int factIndex(const Task& t, const std::string& name) {
  for (int f = 0; f < t.numFacts(); ++f)
    if (t.factName(FactId(f)) == name) return f;
  return -1;
}

inline bool hasFact(const Task& t, const std::string& name) { return factIndex(t, name) >= 0; }

inline std::vector<OperatorId> operatorsNamed(const Task& t, const std::string& name) {
  std::vector<OperatorId> out;
  for (int o = 0; o < t.numOperators(); ++o)
    if (t.operatorName(OperatorId(o)) == name) out.push_back(OperatorId(o));
  return out;
}

inline std::set<std::string> names(const Task& t, std::span<const FactId> facts) {
  std::set<std::string> out;
  for (FactId f : facts) out.insert(t.factName(f));
  return out;
}

inline std::set<std::string> preconditions(const Task& t, OperatorId o) { return names(t, t.preconditions(o)); }

// "+(p a)" or "-(p a) if (q a) (r b)"
inline std::set<std::string> effects(const Task& t, OperatorId o) {
  std::set<std::string> out;
  for (int i = 0; i < t.numEffects(o); ++i) {
    EffectView e = t.effect(o, i);
    std::string s = (e.isAdd ? "+" : "-") + t.factName(e.fact);
    if (!e.conditions.empty()) {
      s += " if";
      for (const std::string& c : names(t, e.conditions)) s += " " + c;
    }
    out.insert(s);
  }
  return out;
}

inline std::set<std::string> goalNames(const Task& t) { return names(t, t.goal()); }
inline std::set<std::string> initNames(const Task& t) { return names(t, t.initialFacts()); }

// ---- simulating a Task (semantics of task.hpp)

using State = std::vector<char>;

inline State initialState(const Task& t) {
  State s(static_cast<std::size_t>(t.numFacts()), 0);
  for (FactId f : t.initialFacts()) s[f.index()] = 1;
  return s;
}

inline bool holds(const State& s, std::span<const FactId> facts) {
  return std::all_of(facts.begin(), facts.end(), [&](FactId f) { return s[f.index()] != 0; });
}

inline State apply(const Task& t, const State& s, OperatorId o) {
  State next = s;
  std::vector<FactId> adds, deletes;
  for (int i = 0; i < t.numEffects(o); ++i) {
    EffectView e = t.effect(o, i);
    if (holds(s, e.conditions)) (e.isAdd ? adds : deletes).push_back(e.fact);
  }
  for (FactId f : deletes) next[f.index()] = 0;
  for (FactId f : adds) next[f.index()] = 1;
  return next;
}

// Applies the named operators in order (the first applicable one of each name).
inline State run(const Task& t, const std::vector<std::string>& plan) {
  State s = initialState(t);
  for (const std::string& name : plan) {
    bool done = false;
    for (OperatorId o : operatorsNamed(t, name))
      if (holds(s, t.preconditions(o))) {
        s = apply(t, s, o);
        done = true;
        break;
      }
    EXPECT_TRUE(done) << name << " is not applicable";
    if (!done) break;
  }
  return s;
}

// Breadth-first over reachable states (at most `limit`): every complement fact "(not p)" must be
// true exactly when its atom p is false. Returns the number of states seen.
inline int checkComplementsInvariant(const Task& t, int limit) {
  std::vector<std::pair<int, int>> pairs;
  std::map<std::pair<int, std::vector<std::int32_t>>, int> positive;
  for (int f = 0; f < t.numFacts(); ++f) {
    const Task::FactInfo& info = t.fact(FactId(f));
    if (!info.negated && info.predicate >= 0) positive[{info.predicate, info.arguments}] = f;
  }
  for (int f = 0; f < t.numFacts(); ++f) {
    const Task::FactInfo& info = t.fact(FactId(f));
    if (!info.negated) continue;
    auto it = positive.find({info.predicate, info.arguments});
    if (it != positive.end()) pairs.emplace_back(it->second, f);
  }
  std::set<State> seen;
  std::deque<State> queue;
  queue.push_back(initialState(t));
  seen.insert(queue.front());
  while (!queue.empty() && static_cast<int>(seen.size()) < limit) {
    State s = queue.front();
    queue.pop_front();
    for (const auto& [p, np] : pairs) {
      EXPECT_NE(s[static_cast<std::size_t>(p)], s[static_cast<std::size_t>(np)])
          << t.factName(FactId(p)) << " and its complement agree";
    }
    for (int o = 0; o < t.numOperators(); ++o) {
      if (!holds(s, t.preconditions(OperatorId(o)))) continue;
      State next = apply(t, s, OperatorId(o));
      if (seen.insert(next).second) queue.push_back(std::move(next));
    }
  }
  return static_cast<int>(seen.size());
}

}  // namespace asymov::task::test
