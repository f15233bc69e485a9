#pragma once
// The hybrid planner's options on the command line, one mapping for `asymov solve` and
// `asymov bench`: the same option names, checks and defaults, and one function from them to
// hybrid::PlannerOptions. `bench` takes its heuristic and mode from --configs instead of
// --heuristic, reads --seed as the first seed and --static as the size of its static roadmaps.
#include <cstddef>
#include <cstdint>
#include <string>

#include "hybrid/planner.hpp"

namespace CLI {
class App;
}

namespace asymov::cli {

struct PlannerCommandOptions {
  std::uint64_t seed = 1;
  double timeLimit = 60.0;
  std::uint64_t stepLimit = 0;       // 0: no limit
  std::string heuristic = "hybrid";  // a name of hybrid::heuristicModeRegistry()
  std::string strategy = "auto";     // a name of hybrid::strategyRegistry()
  std::size_t staticLearning = 0;    // > 0: static roadmaps of that many learning actions per unit
  double resolution = hybrid::GeometricOptions{}.resolution;
  double fineResolution = hybrid::GeometricOptions{}.fineResolution;
  bool certify = false;
  std::size_t prmSteps = 0;       // 0: the planner's default
  double connectionDistance = 0;  // 0: the planner's default
  std::string roadmaps;           // --roadmaps FILE (docs/roadmaps-format.md); empty: none
};

enum class PlannerCommand { kSolve, kBench };

// --seed, --time-limit, --step-limit, --heuristic (solve only), --strategy, --static (bench: also
// the deprecated --static-learning), --resolution, --fine-resolution, --prm-steps,
// --connection-distance, --certify, --roadmaps. For bench, set options.staticLearning to its default first.
void addPlannerOptions(CLI::App& cmd, PlannerCommandOptions& options, PlannerCommand command);

// Throws std::invalid_argument for a heuristic or strategy name not registered (the command line
// has checked them already).
hybrid::PlannerOptions toPlannerOptions(const PlannerCommandOptions& options);

}  // namespace asymov::cli
