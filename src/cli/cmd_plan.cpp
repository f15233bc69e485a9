// asymov plan DOMAIN PROBLEM: the classical planner on its own.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <fstream>

#include "cli/commands.hpp"
#include "cli/search_options.hpp"
#include "cli/verbosity.hpp"
#include "core/error.hpp"
#include "task/pipeline.hpp"

namespace asymov::cli {
namespace {

struct PlanOptions {
  std::string domain, problem, planFile;
  bool quiet = false;
  SearchOptions search;
};

void printStatistics(const task::PipelineResult& r) {
  fmt::print("; facts: {} (reachable atoms {}), operators: {}\n", r.facts, r.reachableAtoms, r.operators);
  fmt::print("; expanded: {}, evaluated: {}, generated: {}\n", r.expanded, r.evaluated, r.generated);
  fmt::print("; time: parse {:.4f} s, ground {:.4f} s, search {:.4f} s, total {:.4f} s\n", r.parseSeconds,
             r.groundSeconds, r.searchSeconds, r.totalSeconds());
  fmt::print("; peak memory: {:.1f} MB\n", static_cast<double>(r.peakRssBytes) / (1024.0 * 1024.0));
}

void addPlanCommand(CLI::App& app, int& exitCode) {
  auto opts = std::make_shared<PlanOptions>();
  CLI::App* cmd =
      app.add_subcommand("plan",
                         "Solve a PDDL planning problem with the symbolic layer alone. Prints the plan in the IPC "
                         "format (one (action arg ...) a line, then '; cost = N (unit cost|general cost)') followed "
                         "by statistics as ';' comment lines, so that the output is itself a valid plan file.\n"
                         "Exit codes: 0 solved, 10 proven unsolvable, 11 no plan within the limit, 3 input error, "
                         "4 unsupported PDDL feature.");
  cmd->add_option("domain", opts->domain, "PDDL domain file")->required();
  cmd->add_option("problem", opts->problem, "PDDL problem file")->required();
  cmd->add_option("--plan-file", opts->planFile, "also write the plan (without statistics) to this file");
  addVerbosityOptions(*cmd, &opts->quiet, "print the plan only, no statistics");
  addSearchOptions(*cmd, opts->search);
  cmd->callback([opts, &exitCode] {
    const task::PipelineOptions pipelineOptions = toPipelineOptions(opts->search);
    const task::PipelineResult r = task::runPipeline(opts->domain, opts->problem, pipelineOptions);
    switch (r.status) {
      case task::PipelineStatus::kSolved:
        fmt::print("{}", r.planText);
        if (!opts->planFile.empty()) {
          std::ofstream out(opts->planFile);
          out << r.planText;
          if (!out) throw InputError({opts->planFile, 0, 0}, "cannot write the plan file");
        }
        exitCode = toInt(ExitCode::kSuccess);
        break;
      case task::PipelineStatus::kUnsolvable:
        fmt::print(stderr, "proven unsolvable: {}\n", r.reason);
        exitCode = toInt(ExitCode::kUnsolvable);
        break;
      case task::PipelineStatus::kLimitReached:
        fmt::print(stderr, "no plan within the limit: {}\n", r.reason);
        exitCode = toInt(ExitCode::kLimitReached);
        break;
    }
    if (!opts->quiet) printStatistics(r);
  });
}

const Registration registration{"plan", &addPlanCommand};

}  // namespace
}  // namespace asymov::cli
