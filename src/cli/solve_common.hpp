#pragma once
// What `asymov solve` and `asymov bench` share: the hybrid planner's options on the command line,
// finding the links file of a problem, and one solve run.
#include <filesystem>
#include <string>

#include "cli/planner_options.hpp"
#include "hybrid/planner.hpp"

namespace CLI {
class App;
}

namespace asymov::cli {

// `solve`'s options: the planner's (shared with `bench`), then post-processing and output.
struct SolveOptions : PlannerCommandOptions {
  std::string problem;
  bool noShortcut = false, noCoordination = false;  // post-processing steps left out
  std::string out;
  std::string html;
  bool quiet = false;
};

// PROBLEM, the planner options (addPlannerOptions) and the post-processing flags.
void addSolveOptions(CLI::App& cmd, SolveOptions& options);
// PROBLEM is a links file, or a folder with exactly one *.links.yaml; throws InputError.
std::filesystem::path findLinksFile(const std::string& problem);
int runSolve(const SolveOptions& options);

}  // namespace asymov::cli
