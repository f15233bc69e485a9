// asymov bench-pddl DIR: runs the classical planner on every instance below DIR, each run in its
// own child process (so that peak memory is the run's own and a crash cannot stop the bench),
// prints a table and writes one CSV row per run.
#include <fmt/core.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/provenance.hpp"
#include "core/statistics.hpp"
#include "cli/commands.hpp"
#include "cli/search_options.hpp"
#include "cli/verbosity.hpp"
#include "core/error.hpp"
#include "task/pipeline.hpp"

namespace asymov::cli {
namespace {

namespace fs = std::filesystem;

struct BenchOptions {
  std::string dir;
  std::string csv = "bench-pddl.csv";
  int repeat = 1;
  SearchOptions search;
};

struct Instance {
  std::string name;  // folder/problem
  std::string domain, problem;
};

// Folders with a domain.pddl; every other .pddl file beside it is a problem.
std::vector<Instance> findInstances(const std::string& root) {
  if (!fs::is_directory(root)) throw InputError({root, 0, 0}, "not a directory");
  std::vector<fs::path> dirs{fs::path(root)};
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_directory()) dirs.push_back(entry.path());
  std::sort(dirs.begin(), dirs.end());
  std::vector<Instance> out;
  for (const auto& d : dirs) {
    const fs::path domain = d / "domain.pddl";
    if (!fs::exists(domain)) continue;
    std::vector<fs::path> problems;
    for (const auto& f : fs::directory_iterator(d))
      if (f.path().extension() == ".pddl" && f.path().filename() != "domain.pddl") problems.push_back(f.path());
    std::sort(problems.begin(), problems.end());
    for (const auto& p : problems)
      out.push_back({fs::relative(d, root).string() == "."
                         ? p.stem().string()
                         : fs::relative(d, root).string() + "/" + p.filename().string(),
                     domain.string(), p.string()});
  }
  if (out.empty()) throw InputError({root, 0, 0}, "no folder with a domain.pddl below this directory");
  return out;
}

struct RunRow {
  std::string status = "crashed";  // solved, unsolvable, limit, input-error, crashed
  long long cost = -1;
  int facts = 0, operators = 0;
  unsigned long long expanded = 0;
  double parse = 0, ground = 0, search = 0;
  double peakMb = 0;
  double total() const { return parse + ground + search; }
};

RunRow runInChild(const Instance& inst, const task::PipelineOptions& options) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  std::fflush(stdout);
  pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    close(fds[0]);
    std::string line;
    try {
      task::PipelineResult r = task::runPipeline(inst.domain, inst.problem, options);
      const char* status = r.status == task::PipelineStatus::kSolved       ? "solved"
                           : r.status == task::PipelineStatus::kUnsolvable ? "unsolvable"
                                                                           : "limit";
      line = fmt::format("{} {} {} {} {} {:.6f} {:.6f} {:.6f}\n", status,
                         r.status == task::PipelineStatus::kSolved ? r.cost : -1, r.facts, r.operators, r.expanded,
                         r.parseSeconds, r.groundSeconds, r.searchSeconds);
    } catch (const InputError&) {
      line = "input-error -1 0 0 0 0 0 0\n";
    }
    [[maybe_unused]] ssize_t n = write(fds[1], line.data(), line.size());
    _exit(0);
  }
  close(fds[1]);
  std::string data;
  char buf[512];
  ssize_t n;
  while ((n = read(fds[0], buf, sizeof buf)) > 0) data.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  RunRow row;
  std::istringstream in(data);
  in >> row.status >> row.cost >> row.facts >> row.operators >> row.expanded >> row.parse >> row.ground >> row.search;
  if (!in) row = RunRow{};
  row.peakMb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
  return row;
}

void addBenchPddlCommand(CLI::App& app, int& exitCode) {
  auto opts = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench-pddl",
      "Run the classical planner on every instance below DIR (each folder with a domain.pddl; "
      "every other .pddl file beside it is a problem), each run in its own process. Prints a "
      "table (instance, facts, operators, plan cost, expansions, parse / ground / search time, "
      "peak RSS) and writes one CSV row per run. Times in the table are medians over --repeat runs.\n"
      "Exit code 0 when every instance is solved, 11 otherwise.");
  cmd->add_option("dir", opts->dir, "folder of instances, e.g. benchmarks/pddl")->required();
  cmd->add_option("--csv", opts->csv, "CSV file to write, one row per run")->capture_default_str();
  cmd->add_option("--repeat", opts->repeat, "runs per instance")->check(CLI::Range(1, 1000))->capture_default_str();
  addSearchOptions(*cmd, opts->search);
  addVerbosityOptions(*cmd);
  cmd->callback([opts, &exitCode] {
    const auto instances = findInstances(opts->dir);
    const task::PipelineOptions options = toPipelineOptions(opts->search);
    std::ofstream csv(opts->csv);
    if (!csv) throw InputError({opts->csv, 0, 0}, "cannot write the CSV file");
    csv << "instance,run,search,heuristic,status,cost,facts,operators,expansions,parse_s,ground_s,search_s,total_s,"
           "peak_rss_mb,commit,machine\n";
    const Provenance provenance = Provenance::current();
    fmt::print("{}\n", provenance.line());

    fmt::print("{:<46} {:>7} {:>8} {:>6} {:>9} {:>8} {:>8} {:>8} {:>8} {:>8}\n", "instance", "facts", "ops", "cost",
               "expanded", "parse", "ground", "search", "total", "rss MB");
    std::vector<double> totals;
    double worstTotal = 0, worstRss = 0;
    int solved = 0;
    for (const auto& inst : instances) {
      std::vector<RunRow> rows;
      for (int run = 0; run < opts->repeat; ++run) {
        RunRow row = runInChild(inst, options);
        csv << fmt::format("{},{},{},{},{},{},{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.1f},{},\"{}\"\n", inst.name, run,
                           opts->search.search, opts->search.heuristic, row.status, row.cost, row.facts, row.operators,
                           row.expanded, row.parse, row.ground, row.search, row.total(), row.peakMb, provenance.commit,
                           provenance.machine);
        rows.push_back(row);
      }
      auto med = [&](auto field) {
        std::vector<double> v;
        for (const auto& r : rows) v.push_back(field(r));
        return median(v);
      };
      const RunRow& first = rows.front();
      const bool allSolved =
          std::all_of(rows.begin(), rows.end(), [](const RunRow& r) { return r.status == "solved"; });
      const double total = med([](const RunRow& r) { return r.total(); });
      const double rss = med([](const RunRow& r) { return r.peakMb; });
      if (allSolved) ++solved;
      totals.push_back(total);
      worstTotal = std::max(worstTotal, total);
      worstRss = std::max(worstRss, rss);
      fmt::print("{:<46} {:>7} {:>8} {:>6} {:>9} {:>8.4f} {:>8.4f} {:>8.4f} {:>8.4f} {:>8.1f}{}\n", inst.name,
                 first.facts, first.operators, allSolved ? std::to_string(first.cost) : first.status, first.expanded,
                 med([](const RunRow& r) { return r.parse; }), med([](const RunRow& r) { return r.ground; }),
                 med([](const RunRow& r) { return r.search; }), total, rss, allSolved ? "" : "  <- " + first.status);
      std::fflush(stdout);
    }
    fmt::print("\nsolved {}/{}; total time median {:.4f} s, max {:.4f} s; peak RSS max {:.1f} MB\n", solved,
               instances.size(), median(totals), worstTotal, worstRss);
    fmt::print("CSV written to {}\n", opts->csv);
    exitCode = toInt(solved == static_cast<int>(instances.size()) ? ExitCode::kSuccess : ExitCode::kLimitReached);
  });
}

const Registration registration{"bench-pddl", &addBenchPddlCommand};

}  // namespace
}  // namespace asymov::cli
