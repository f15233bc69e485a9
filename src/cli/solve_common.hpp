#pragma once
// What `asymov solve` and `asymov bench` share: the hybrid planner's options on the command line,
// finding the links file of a problem, and one solve run.
#include <filesystem>
#include <memory>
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
// The kept roadmaps of --roadmaps FILE (hybrid/kept_roadmaps.hpp), null when `file` is empty, or
// when it does not exist and `mustExist` is false (solve then starts empty and writes it).
// Throws InputError for a file that cannot be read, and prints what was read unless quiet.
std::shared_ptr<const hybrid::KeptRoadmaps> readRoadmapsOption(const std::string& file, bool mustExist, bool quiet);

}  // namespace asymov::cli
