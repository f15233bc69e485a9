#include "cli/planner_options.hpp"

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "cli/registry_choice.hpp"
#include "hybrid/registry.hpp"

namespace asymov::cli {

namespace {

void addStaticOption(CLI::App& cmd, PlannerCommandOptions& o, PlannerCommand command) {
  if (command == PlannerCommand::kSolve) {
    cmd.add_option("--static", o.staticLearning,
                   "static roadmaps: N learning actions per learning unit first, then search without learning")
        ->capture_default_str();
    return;
  }
  CLI::Option* s =
      cmd.add_option("--static", o.staticLearning,
                     "learning actions per learning unit for the static configurations (120: roadmaps that hold a "
                     "solution for the forklift examples on most seeds; 30 often hold none)")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
  cmd.add_option_function<std::size_t>(
         "--static-learning",
         [&o](const std::size_t& n) {
           fmt::print(stderr, "warning: --static-learning is deprecated; use --static {}\n", n);
           o.staticLearning = n;
         },
         "deprecated name of --static")
      ->check(CLI::PositiveNumber)
      ->excludes(s);
}

}  // namespace

void addPlannerOptions(CLI::App& cmd, PlannerCommandOptions& o, PlannerCommand command) {
  const bool bench = command == PlannerCommand::kBench;
  cmd.add_option("--seed", o.seed, bench ? "first seed" : "random seed (same seed, same plan)")->capture_default_str();
  cmd.add_option("--time-limit", o.timeLimit, bench ? "seconds of search per run" : "seconds of search at most")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd.add_option("--step-limit", o.stepLimit,
                 bench ? "search steps per run at most (0: no limit)" : "search steps at most (0: no limit)")
      ->capture_default_str();
  if (!bench)
    cmd.add_option("--heuristic", o.heuristic, hybrid::heuristicModeRegistry().choicesHelp())
        ->capture_default_str()
        ->check(choiceOf(hybrid::heuristicModeRegistry()));
  cmd.add_option("--strategy", o.strategy,
                 "learning strategy" + std::string(bench ? " unless a configuration names one" : "") + ": " +
                     hybrid::strategyRegistry().choicesHelp() + " (docs/hybrid.md)")
      ->capture_default_str()
      ->check(choiceOf(hybrid::strategyRegistry()));
  addStaticOption(cmd, o, command);
  cmd.add_option("--resolution", o.resolution, "collision checking step along paths (m)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd.add_option("--fine-resolution", o.fineResolution,
                 "validation checks the edges of the paths it uses so that no robot point moves more than this "
                 "between checks (m; 0: at --resolution only, the static world not checked again)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--prm-steps", o.prmSteps, "visibility-PRM steps of one learning action (default 20)");
  cmd.add_option("--connection-distance", o.connectionDistance,
                 "longest local path tried when growing roadmaps, in metric units (default 6)")
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--roadmaps", o.roadmaps,
                 bench ? "every run starts from the roadmaps kept in this file (written by `solve --roadmaps`; "
                         "never written by bench), learnt in the same world (docs/roadmaps-format.md)"
                       : "start from the roadmaps kept in this file, learnt earlier in the same world, and write them "
                         "back grown after the search; a missing file: start empty and write it "
                         "(docs/roadmaps-format.md; exit 16 when it was learnt in another world)");
  cmd.add_flag("--certify", o.certify,
               "certify every roadmap edge by clearance as well (about 4x slower; the final trajectories are "
               "re-checked finely either way)");
}

hybrid::PlannerOptions toPlannerOptions(const PlannerCommandOptions& o) {
  hybrid::PlannerOptions p;
  p.seed = o.seed;
  p.timeLimit = o.timeLimit;
  p.stepLimit = o.stepLimit;
  p.heuristic = hybrid::heuristicModeRegistry().at(o.heuristic).value;
  p.strategy = hybrid::strategyRegistry().at(o.strategy).value;
  p.learning = o.staticLearning == 0;
  if (!p.learning) p.staticLearning = o.staticLearning;
  p.geometry.resolution = o.resolution;
  p.geometry.fineResolution = o.fineResolution;
  p.geometry.certify = o.certify;
  if (o.prmSteps) p.geometry.prmStepsPerLearning = o.prmSteps;
  if (o.connectionDistance > 0) p.geometry.maxConnectionDistance = o.connectionDistance;
  return p;
}

}  // namespace asymov::cli
