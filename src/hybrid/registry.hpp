#pragma once
// The hybrid planner's choices by name, for the command line and the bench: its heuristic modes
// (PlannerOptions::heuristic) and learning strategies (PlannerOptions::strategy), each with a
// one-line description (docs/hybrid.md explains them).
#include "core/registry.hpp"
#include "hybrid/options.hpp"

namespace asymov::hybrid {

const Registry<HeuristicMode>& heuristicModeRegistry();
const Registry<Strategy>& strategyRegistry();

}  // namespace asymov::hybrid
