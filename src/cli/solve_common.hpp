#pragma once
// What `asymov solve` and `asymov bench` share: the hybrid planner's options on the command line,
// finding the links file of a problem, and one solve run.
#include <filesystem>
#include <string>

#include "hybrid/planner.hpp"

namespace CLI {
class App;
}

namespace asymov::cli {

struct SolveOptions {
  std::string problem;
  std::uint64_t seed = 1;
  double timeLimit = 60.0;
  std::uint64_t stepLimit = 0;
  std::string heuristic = "hybrid";
  std::string strategy = "auto";
  std::size_t staticLearning = 0;  // > 0: static roadmaps of that many learning actions per unit
  double resolution = 0.02;
  double fineResolution = 0.01;
  bool certify = false;
  bool noShortcut = false, noCoordination = false;  // post-processing steps left out
  std::size_t prmSteps = 0;                         // 0: the planner's default
  double connectionDistance = 0;                    // 0: the planner's default
  std::string out;
  std::string html;
  bool quiet = false;
};

// The planner options (--seed, --time-limit, --step-limit, --heuristic, --strategy, --static,
// --resolution, --no-certify).
void addSolveOptions(CLI::App& cmd, SolveOptions& options);
hybrid::PlannerOptions toPlannerOptions(const SolveOptions& options);
// PROBLEM is a links file, or a folder with exactly one *.links.yaml; throws InputError.
std::filesystem::path findLinksFile(const std::string& problem);
int runSolve(const SolveOptions& options);

}  // namespace asymov::cli
