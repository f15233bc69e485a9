// asymov solve PROBLEM: the hybrid planner on a links file (or a folder holding one).
#include <fmt/core.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/solve_common.hpp"
#include "cli/verbosity.hpp"
#include "core/error.hpp"

namespace asymov::cli {
namespace {

void addSolveCommand(CLI::App& app, int& exitCode) {
  auto opts = std::make_shared<SolveOptions>();
  CLI::App* cmd = app.add_subcommand(
      "solve",
      "Solve a task-and-motion problem with the hybrid planner (aSyMov): PROBLEM is a links file "
      "(docs/links-format.md) or a folder holding exactly one *.links.yaml. Prints the plan and "
      "statistics; with --out writes plan.txt (IPC format), result.json and a trajectory-<name>.csv per robot and "
      "object that moves (docs/result-format.md).\n"
      "Exit codes: 0 solved (every motion certified), 10 unsolvable, 11 no plan within the limits, 3 input error, 4 "
      "unsupported input, 14 a plan whose final trajectories failed the fine collision check, 15 a plan with a motion "
      "not certified free of the static world, 16 a --roadmaps file learnt in another world.");
  addSolveOptions(*cmd, *opts);
  cmd->add_option("--out", opts->out, "folder for plan.txt, result.json and the trajectory CSV files (created)");
  cmd->add_option("--html", opts->html, "write a self-contained 3D replay page (docs/viewer.md)");
  addVerbosityOptions(*cmd, &opts->quiet, "no progress on stderr; print the plan and one status line");
  cmd->callback([opts, &exitCode] { exitCode = runSolve(*opts); });
}

const Registration registration{"solve", &addSolveCommand};

}  // namespace
}  // namespace asymov::cli
