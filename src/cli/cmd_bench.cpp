// asymov bench PROBLEM --runs N: the paper's results table for our planner. Every configuration
// (heuristic on or off, learning during the search or static roadmaps grown first) runs on seeds
// first..first+N-1; the table gives success rate, median search steps, median time and more, and
// --csv writes one row per run.
#include <fmt/core.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/solve_common.hpp"
#include "core/error.hpp"
#include "core/timer.hpp"

namespace asymov::cli {
namespace {

struct BenchOptions {
  std::string problem;
  std::size_t runs = 20;
  std::uint64_t firstSeed = 1;
  double timeLimit = 60.0;
  std::string configs = "hybrid-learning,none-learning,none-learning-uniform,hybrid-static,none-static";
  std::string strategy = "auto";
  std::size_t staticLearning = 120;
  std::size_t prmSteps = 0;  // 0: the planner's default
  std::string csv;
  bool quiet = false;
};

struct Config {
  std::string name;
  hybrid::HeuristicMode heuristic;
  bool learning;
  std::optional<hybrid::Strategy> strategy;  // else --strategy
};

struct Run {
  std::uint64_t seed = 0;
  bool solved = false;
  std::uint64_t steps = 0;
  double seconds = 0.0;  // set-up + static roadmaps + search
  double searchSeconds = 0.0;
  std::size_t states = 0, planLength = 0, nodes = 0;
  std::uint64_t learning = 0, checks = 0;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<Config> parseConfigs(const std::string& text) {
  std::vector<Config> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::vector<std::string> parts;
    std::stringstream words(item);
    for (std::string w; std::getline(words, w, '-');) parts.push_back(w);
    const auto h = parts.size() >= 2 ? hybrid::heuristicModeFromName(parts[0]) : std::nullopt;
    const std::string mode = parts.size() >= 2 ? parts[1] : "";
    std::optional<hybrid::Strategy> strategy;
    if (parts.size() == 3) strategy = hybrid::strategyFromName(parts[2]);
    if (!h || (mode != "learning" && mode != "static") || parts.size() > 3 || (parts.size() == 3 && !strategy))
      throw CLI::ValidationError("--configs", "'" + item +
                                                  "': heuristic hybrid, symbolic or none, then learning or static, "
                                                  "then optionally a strategy plan, uniform or auto "
                                                  "(hybrid-learning, none-static, none-learning-uniform, ...)");
    out.push_back({item, *h, mode == "learning", strategy});
  }
  if (out.empty()) throw CLI::ValidationError("--configs", "no configuration");
  return out;
}

int runBench(const BenchOptions& o) {
  const std::vector<Config> configs = parseConfigs(o.configs);
  const auto linksFile = findLinksFile(o.problem);
  auto problem = hybrid::HybridProblem::share(hybrid::HybridProblem::load(linksFile));
  std::ofstream csv;
  if (!o.csv.empty()) {
    csv.open(o.csv);
    if (!csv) throw InputError(SourceLocation{o.csv, 0, 0}, "cannot write the CSV file");
    csv << "problem,configuration,seed,solved,steps,seconds,search_seconds,states,plan_length,learning_actions,"
           "roadmap_nodes,collision_checks\n";
  }
  const bool terminal = !o.quiet && isatty(STDERR_FILENO);
  const std::size_t total = configs.size() * o.runs;
  std::size_t done = 0;
  Timer wall;
  std::vector<std::vector<Run>> all(configs.size());
  for (std::size_t c = 0; c < configs.size(); ++c) {
    for (std::size_t i = 0; i < o.runs; ++i) {
      if (terminal)
        fmt::print(stderr, "\r{:7.1f} s  run {}/{}  {} seed {}        ", wall.seconds(), done + 1, total,
                   configs[c].name, o.firstSeed + i);
      hybrid::PlannerOptions p;
      p.seed = o.firstSeed + i;
      p.timeLimit = o.timeLimit;
      p.heuristic = configs[c].heuristic;
      p.strategy = configs[c].strategy.value_or(*hybrid::strategyFromName(o.strategy));
      if (o.prmSteps) p.geometry.prmStepsPerLearning = o.prmSteps;
      p.learning = configs[c].learning;
      p.staticLearning = o.staticLearning;
      hybrid::HybridPlanner planner(problem, p);
      hybrid::PlannerResult r = planner.solve();
      Run run;
      run.seed = p.seed;
      run.solved = hybrid::hasPlan(r.status);
      run.steps = r.stats.steps;
      run.searchSeconds = r.stats.searchSeconds;
      run.seconds = r.stats.setupSeconds + r.stats.staticSeconds + r.stats.searchSeconds;
      run.states = r.stats.states;
      run.planLength = r.plan.size();
      run.learning = r.stats.learningActions;
      run.checks = r.stats.collisionChecks;
      for (const auto& m : r.roadmaps) run.nodes += m.nodes;
      all[c].push_back(run);
      if (csv)
        csv << fmt::format("{},{},{},{},{},{:.6f},{:.6f},{},{},{},{},{}\n", linksFile.filename().string(),
                           configs[c].name, run.seed, run.solved ? 1 : 0, run.steps, run.seconds, run.searchSeconds,
                           run.states, run.planLength, run.learning, run.nodes, run.checks);
      ++done;
    }
  }
  if (terminal) fmt::print(stderr, "\r{:80}\r", "");
  fmt::print(
      "{}: {} runs per configuration (seeds {}..{}), time limit {} s, strategy {} (unless a configuration "
      "names one), static roadmaps: {} learning actions per unit{}\n",
      linksFile.filename().string(), o.runs, o.firstSeed, o.firstSeed + o.runs - 1, o.timeLimit, o.strategy,
      o.staticLearning, o.prmSteps ? fmt::format(", {} PRM steps per learning action", o.prmSteps) : "");
  fmt::print(
      "| configuration | solved | median steps | median time (s) | median plan length | median states | "
      "median learning actions | median roadmap nodes | median collision checks |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|\n");
  std::vector<double> medianSteps(configs.size(), 0.0), medianFloor(configs.size(), 0.0);
  for (std::size_t c = 0; c < configs.size(); ++c) {
    std::vector<double> steps, secs, plan, states, learning, nodes, checks, floor;
    std::size_t solved = 0;
    for (const Run& r : all[c]) {
      if (!r.solved) continue;
      ++solved;
      steps.push_back(static_cast<double>(r.steps));
      secs.push_back(r.seconds);
      plan.push_back(static_cast<double>(r.planLength));
      states.push_back(static_cast<double>(r.states));
      learning.push_back(static_cast<double>(r.learning));
      nodes.push_back(static_cast<double>(r.nodes));
      checks.push_back(static_cast<double>(r.checks));
      floor.push_back(static_cast<double>(r.learning + r.planLength));
    }
    medianSteps[c] = median(steps);
    medianFloor[c] = median(floor);
    fmt::print("| {} | {}/{} ({:.0f}%) | {:.0f} | {:.3f} | {:.0f} | {:.0f} | {:.0f} | {:.0f} | {:.0f} |\n",
               configs[c].name, solved, all[c].size(),
               100.0 * static_cast<double>(solved) / static_cast<double>(all[c].size()), median(steps), median(secs),
               median(plan), median(states), median(learning), median(nodes), median(checks));
  }
  fmt::print("(medians over the solved runs; time = set-up + static roadmaps + search)\n");
  // The paper's "gain": median steps without heuristic over median steps with it, for every pair
  // of configurations in the same mode (learning or static) whose learning strategies are the
  // same or, without heuristic, uniform (no help from the task planner at all).
  const hybrid::Strategy common = *hybrid::strategyFromName(o.strategy);
  for (std::size_t c = 0; c < configs.size(); ++c)
    for (std::size_t n = 0; n < configs.size(); ++n) {
      const hybrid::Strategy sc = configs[c].strategy.value_or(common), sn = configs[n].strategy.value_or(common);
      if (configs[c].heuristic != hybrid::HeuristicMode::kNone &&
          configs[n].heuristic == hybrid::HeuristicMode::kNone && configs[c].learning == configs[n].learning &&
          (sc == sn || sn == hybrid::Strategy::kUniform) && medianSteps[c] > 0.0 && medianSteps[n] > 0.0)
        fmt::print(
            "gain in median steps, {} over {}: {:.2f}x{}\n", configs[n].name, configs[c].name,
            medianSteps[n] / medianSteps[c],
            // With learning, a run takes at least its learning actions and its plan's
            // steps whatever its choices: the gain a perfect choice of actions could reach.
            configs[c].learning && medianFloor[c] > 0.0
                ? fmt::format(" (at most {:.2f}x with {}'s learning actions and plan steps alone, median {:.0f})",
                              medianSteps[n] / medianFloor[c], configs[c].name, medianFloor[c])
                : "");
    }
  return toInt(ExitCode::kSuccess);
}

void addBenchCommand(CLI::App& app, int& exitCode) {
  auto opts = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "Run the hybrid planner on PROBLEM (a links file or a folder holding one) for several seeds and "
      "configurations and print the paper's results table (success rate, median search steps, median "
      "time, ...). --csv writes one row per run.\n"
      "Exit codes: 0 table printed, 3 input error, 2 bad command line.");
  cmd->add_option("problem", opts->problem, "links file (docs/links-format.md), or a folder holding one")->required();
  cmd->add_option("--runs", opts->runs, "seeds per configuration")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--seed", opts->firstSeed, "first seed")->capture_default_str();
  cmd->add_option("--time-limit", opts->timeLimit, "seconds of search per run")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--configs", opts->configs,
                  "comma-separated HEURISTIC-MODE[-STRATEGY] list: heuristic hybrid, symbolic or none; mode learning "
                  "(roadmaps grown during the search) or static (grown first, no learning in the search); strategy "
                  "plan, uniform or auto (default: --strategy), e.g. none-learning-uniform")
      ->capture_default_str();
  cmd->add_option("--strategy", opts->strategy, "learning strategy: plan, uniform or auto")
      ->capture_default_str()
      ->check(CLI::IsMember({"plan", "uniform", "auto"}));
  cmd->add_option("--static-learning", opts->staticLearning,
                  "learning actions per learning unit for static roadmaps (120: roadmaps that hold a "
                  "solution for the forklift examples on most seeds; 30 often hold none)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--prm-steps", opts->prmSteps, "visibility-PRM steps of one learning action (default 20)");
  cmd->add_option("--csv", opts->csv, "write one row per run to this file");
  cmd->add_flag("--quiet,-q", opts->quiet, "no progress on stderr");
  cmd->callback([opts, &exitCode] { exitCode = runBench(*opts); });
}

const Registration registration{"bench", &addBenchCommand};

}  // namespace
}  // namespace asymov::cli
