#pragma once
// The states of the hybrid search's front and the actions evaluated in them (internal to
// HybridPlanner: planner.cpp and choice.cpp).
#include <cstdint>
#include <optional>
#include <vector>

#include "hybrid/action_applier.hpp"
#include "hybrid/hybrid_heuristic.hpp"
#include "hybrid/plan_reduction.hpp"
#include "hybrid/planner.hpp"

namespace asymov::hybrid {

// A hash of a state's facts (the index of symbolic visits).
std::uint64_t factsHash(const std::vector<std::uint64_t>& facts);

// An action of a state: how it was evaluated and, when applicable, what it reaches.
struct HybridPlanner::Option {
  task::OperatorId op;
  Evaluation eval;
  std::uint64_t version = 0;  // the model's connectivity version at the evaluation
  bool woken = false;         // pending, and a merge put it back
  bool evaluated = false;
  std::optional<Reached> result;
  int h = 0;
  std::uint64_t hVersion = 0;  // HybridHeuristic::version() when h was computed
};

struct HybridPlanner::State {
  std::vector<std::uint64_t> facts;
  GeoState geo;
  History history;
  std::size_t parent = 0;
  int h = 0;                               // the heuristic, refined once the state's actions are evaluated
  int h0 = 0;                              // the heuristic before its actions were evaluated
  std::vector<task::OperatorId> excluded;  // the actions the refined heuristic leaves out
  std::uint64_t hVersion = 0;              // HybridHeuristic::version() when h0 and h were computed
  bool evaluated = false;
  bool left = false;  // its history crosses a condemned edge (leaveCondemned)
  std::vector<Option> options;
};

}  // namespace asymov::hybrid
