// asymov bench PROBLEM --runs N: the paper's results table for our planner. Every configuration
// (heuristic on or off, learning during the search or static roadmaps grown first) runs on seeds
// first..first+N-1; the table gives success rate, median search steps, median time and more, and
// --csv writes one row per run. The planner options are those of `solve` (cli/planner_options.hpp);
// the table is computed by post/bench_report.hpp.
#include <fmt/core.h>
#include <sys/resource.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/planner_options.hpp"
#include "cli/solve_common.hpp"
#include "cli/verbosity.hpp"
#include "core/error.hpp"
#include "core/provenance.hpp"
#include "core/timer.hpp"
#include "hybrid/registry.hpp"
#include "post/bench_report.hpp"
#include "post/postprocess.hpp"
#include "post/time_parameterization.hpp"

namespace asymov::cli {
namespace {

constexpr std::size_t kDefaultStaticLearning = 120;

struct BenchOptions : PlannerCommandOptions {
  BenchOptions() { staticLearning = kDefaultStaticLearning; }
  std::string problem;
  std::size_t runs = 20;
  std::string configs = "hybrid-learning,none-learning,none-learning-uniform,hybrid-static,none-static";
  std::string csv;
  bool quiet = false;
  bool post = false;  // post-process every solved run as `solve` does (shortcuts, coordination, fine check)
};

// HEURISTIC-MODE[-STRATEGY], e.g. none-learning-uniform.
struct Config {
  std::string name;
  std::string heuristic;
  bool learning = true;
  std::optional<std::string> strategy;  // else --strategy
};

std::vector<Config> parseConfigs(const std::string& text) {
  const auto& heuristics = hybrid::heuristicModeRegistry();
  const auto& strategies = hybrid::strategyRegistry();
  std::vector<Config> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::vector<std::string> parts;
    std::stringstream words(item);
    for (std::string w; std::getline(words, w, '-');) parts.push_back(w);
    const bool valid = (parts.size() == 2 || parts.size() == 3) && heuristics.contains(parts[0]) &&
                       (parts[1] == "learning" || parts[1] == "static") &&
                       (parts.size() == 2 || strategies.contains(parts[2]));
    if (!valid)
      throw CLI::ValidationError("--configs", "'" + item + "': heuristic " + heuristics.nameList() +
                                                  ", then learning or static, then optionally a strategy " +
                                                  strategies.nameList() +
                                                  " (hybrid-learning, none-static, none-learning-uniform, ...)");
    Config c{item, parts[0], parts[1] == "learning", std::nullopt};
    if (parts.size() == 3) c.strategy = parts[2];
    out.push_back(std::move(c));
  }
  if (out.empty()) throw CLI::ValidationError("--configs", "no configuration");
  return out;
}

// The options of one run of configuration `c` on seed `seed`.
PlannerCommandOptions runOptions(const BenchOptions& o, const Config& c, std::uint64_t seed) {
  PlannerCommandOptions run = o;
  run.seed = seed;
  run.heuristic = c.heuristic;
  run.strategy = c.strategy.value_or(o.strategy);
  run.staticLearning = c.learning ? 0 : o.staticLearning;
  return run;
}

// `solve`'s post-processing of a solution (cli/solve_common.cpp: shortcuts, coordination, the
// fine check), timed.
void postprocessRun(const hybrid::HybridProblem& problem, const hybrid::Solution& solution, std::uint64_t seed,
                    post::BenchRun& run) {
  post::PostprocessOptions post;
  post.seed = seed;
  const geometry::World& world = *problem.linked.world;
  post.limits = [&world](geometry::RobotId robot) { return post::declaredLimits(world.robot(robot)); };
  Timer timer;
  const post::Trajectories t = post::postprocess(problem.linked.world, solution, post);
  run.postSeconds = timer.seconds();
  run.fineCheckOk = t.check.ok;
}

// This process's processor time so far (user + system), in seconds.
double processorSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; };
  return seconds(u.ru_utime) + seconds(u.ru_stime);
}

// One run; `kept`: the roadmaps of --roadmaps as the file holds them (every run starts from them).
post::BenchRun runOnce(const std::shared_ptr<const hybrid::HybridProblem>& problem, const PlannerCommandOptions& options,
                       const std::shared_ptr<const hybrid::KeptRoadmaps>& kept, bool post) {
  const double cpuStart = processorSeconds();
  hybrid::PlannerOptions plannerOptions = toPlannerOptions(options);
  plannerOptions.geometry.kept = kept;
  hybrid::HybridPlanner planner(problem, plannerOptions);
  const hybrid::PlannerResult r = planner.solve();
  post::BenchRun run;
  run.seed = options.seed;
  run.solved = r.solution.has_value();
  run.steps = r.stats.steps;
  run.searchSeconds = r.stats.searchSeconds;
  run.seconds = r.stats.setupSeconds + r.stats.staticSeconds + r.stats.searchSeconds;
  run.states = r.stats.states;
  run.planLength = r.plan.size();
  run.learning = r.stats.learningActions;
  run.checks = r.stats.collisionChecks;
  for (const auto& m : r.roadmaps) run.nodes += m.nodes;
  if (post && r.solution) postprocessRun(*problem, *r.solution, options.seed, run);
  run.cpuSeconds = processorSeconds() - cpuStart;
  return run;
}

// The first line of the report: the bench, and every planner setting not at its default.
post::BenchSettings settingsOf(const BenchOptions& o, const std::string& problem, const Provenance& provenance) {
  post::BenchSettings s{problem, o.runs, o.seed, o.timeLimit, o.strategy, o.staticLearning, {}, provenance};
  const PlannerCommandOptions defaults;
  if (o.prmSteps) s.notes.push_back(fmt::format("{} PRM steps per learning action", o.prmSteps));
  if (o.stepLimit) s.notes.push_back(fmt::format("step limit {}", o.stepLimit));
  if (o.resolution != defaults.resolution) s.notes.push_back(fmt::format("resolution {} m", o.resolution));
  if (o.fineResolution != defaults.fineResolution)
    s.notes.push_back(fmt::format("fine resolution {} m", o.fineResolution));
  if (o.connectionDistance > 0) s.notes.push_back(fmt::format("connection distance {}", o.connectionDistance));
  if (o.certify) s.notes.push_back("roadmap edges certified");
  if (!o.roadmaps.empty()) s.notes.push_back("every run starts from the roadmaps of " + o.roadmaps);
  return s;
}

// --post: per configuration, the medians over its solved runs of the post-processing and of
// search + post-processing, and the solved runs whose fine check failed.
void printPostLines(const std::vector<post::BenchConfiguration>& configurations,
                    const std::vector<std::vector<post::BenchRun>>& runs) {
  for (std::size_t c = 0; c < configurations.size(); ++c) {
    std::vector<double> postSeconds, total, cpu;
    std::size_t failed = 0;
    for (const post::BenchRun& r : runs[c]) {
      if (!r.postSeconds) continue;
      postSeconds.push_back(*r.postSeconds);
      total.push_back(r.seconds + *r.postSeconds);
      cpu.push_back(r.cpuSeconds);
      if (!r.fineCheckOk.value_or(true)) ++failed;
    }
    fmt::print("{}: post-processing median {:.2f} s, with the search median {:.2f} s (processor time {:.2f} s) over {} "
               "solved runs; fine check failed in {}\n",
               configurations[c].name, post::median(postSeconds), post::median(total), post::median(cpu),
               postSeconds.size(), failed);
  }
}

int runBench(const BenchOptions& o) {
  const std::vector<Config> configs = parseConfigs(o.configs);
  const auto linksFile = findLinksFile(o.problem);
  const std::string problemName = linksFile.filename().string();
  auto problem = hybrid::HybridProblem::share(hybrid::HybridProblem::load(linksFile));
  const Provenance provenance = Provenance::current();
  const auto kept = readRoadmapsOption(o.roadmaps, true, o.quiet);
  std::ofstream csv;
  if (!o.csv.empty()) {
    csv.open(o.csv);
    if (!csv) throw InputError(SourceLocation{o.csv, 0, 0}, "cannot write the CSV file");
    csv << post::benchCsvHeader();
  }
  const bool terminal = !o.quiet && isatty(STDERR_FILENO);
  const std::size_t total = configs.size() * o.runs;
  std::size_t done = 0;
  Timer wall;
  std::vector<std::vector<post::BenchRun>> runs(configs.size());
  std::vector<post::BenchConfiguration> configurations;
  for (std::size_t c = 0; c < configs.size(); ++c) {
    for (std::size_t i = 0; i < o.runs; ++i) {
      if (terminal)
        fmt::print(stderr, "\r{:7.1f} s  run {}/{}  {} seed {}        ", wall.seconds(), done + 1, total,
                   configs[c].name, o.seed + i);
      const post::BenchRun run = runOnce(problem, runOptions(o, configs[c], o.seed + i), kept, o.post);
      runs[c].push_back(run);
      if (csv) csv << post::benchCsvRow(problemName, configs[c].name, run, provenance);
      ++done;
    }
    const PlannerCommandOptions any = runOptions(o, configs[c], o.seed);
    configurations.push_back({configs[c].name, any.heuristic != hybrid::toString(hybrid::HeuristicMode::kNone),
                              configs[c].learning, any.strategy});
  }
  if (terminal) fmt::print(stderr, "\r{:80}\r", "");
  fmt::print("{}", post::formatBenchReport(settingsOf(o, problemName, provenance), configurations, runs));
  if (o.post) printPostLines(configurations, runs);
  return toInt(ExitCode::kSuccess);
}

void addBenchCommand(CLI::App& app, int& exitCode) {
  auto opts = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "Run the hybrid planner on PROBLEM (a links file or a folder holding one) for several seeds and "
      "configurations and print the paper's results table (success rate, median search steps, median "
      "time, ...). --csv writes one row per run. The planner options are those of `solve`.\n"
      "Exit codes: 0 table printed, 3 input error, 2 bad command line, 16 --roadmaps learnt in another world.");
  cmd->add_option("problem", opts->problem, "links file (docs/links-format.md), or a folder holding one")->required();
  cmd->add_option("--runs", opts->runs, "seeds per configuration")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--configs", opts->configs,
                  "comma-separated HEURISTIC-MODE[-STRATEGY] list: heuristic " +
                      hybrid::heuristicModeRegistry().nameList() +
                      "; mode learning (roadmaps grown during the search) or static (grown first, no learning in "
                      "the search); strategy " +
                      hybrid::strategyRegistry().nameList() + " (default: --strategy), e.g. none-learning-uniform")
      ->capture_default_str();
  addPlannerOptions(*cmd, *opts, PlannerCommand::kBench);
  cmd->add_option("--csv", opts->csv, "write one row per run to this file");
  cmd->add_flag("--post", opts->post,
                "post-process every solved run as `solve` does (shortcuts, coordination, fine check): its time and the "
                "fine check's verdict go to the CSV (post_seconds, fine_check_ok) and to a line per configuration");
  addVerbosityOptions(*cmd, &opts->quiet, "no progress on stderr");
  cmd->callback([opts, &exitCode] { exitCode = runBench(*opts); });
}

const Registration registration{"bench", &addBenchCommand};

}  // namespace
}  // namespace asymov::cli
