#include "post/bench_report.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <stdexcept>

namespace asymov::post {

BenchSummary summarize(const std::vector<BenchRun>& runs) {
  std::vector<double> steps, secs, plan, states, learning, nodes, checks, floor;
  BenchSummary s;
  s.runs = runs.size();
  for (const BenchRun& r : runs) {
    if (!r.solved) continue;
    ++s.solved;
    steps.push_back(static_cast<double>(r.steps));
    secs.push_back(r.seconds);
    plan.push_back(static_cast<double>(r.planLength));
    states.push_back(static_cast<double>(r.states));
    learning.push_back(static_cast<double>(r.learning));
    nodes.push_back(static_cast<double>(r.nodes));
    checks.push_back(static_cast<double>(r.checks));
    floor.push_back(static_cast<double>(r.learning + r.planLength));
  }
  s.steps = median(steps);
  s.seconds = median(secs);
  s.planLength = median(plan);
  s.states = median(states);
  s.learning = median(learning);
  s.nodes = median(nodes);
  s.checks = median(checks);
  s.floor = median(floor);
  return s;
}

std::string benchSettingsLine(const BenchSettings& b) {
  std::string notes;
  for (const auto& n : b.notes) notes += ", " + n;
  const std::string provenance = b.provenance.commit.empty() ? "" : b.provenance.line() + "\n";
  return provenance + fmt::format(
      "{}: {} runs per configuration (seeds {}..{}), time limit {} s, strategy {} (unless a configuration "
      "names one), static roadmaps: {} learning actions per unit{}\n",
      b.problem, b.runs, b.firstSeed, b.firstSeed + b.runs - 1, b.timeLimit, b.strategy, b.staticLearning, notes);
}

std::string benchTable(const std::vector<BenchConfiguration>& configs, const std::vector<BenchSummary>& summaries) {
  if (configs.size() != summaries.size())
    throw std::invalid_argument("benchTable: one summary per configuration expected");
  std::string out =
      "| configuration | solved | median steps | median time (s) | median plan length | median states | "
      "median learning actions | median roadmap nodes | median collision checks |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < configs.size(); ++c) {
    const BenchSummary& s = summaries[c];
    const double percent = s.runs ? 100.0 * static_cast<double>(s.solved) / static_cast<double>(s.runs) : 0.0;
    out += fmt::format("| {} | {}/{} ({:.0f}%) | {:.0f} | {:.3f} | {:.0f} | {:.0f} | {:.0f} | {:.0f} | {:.0f} |\n",
                       configs[c].name, s.solved, s.runs, percent, s.steps, s.seconds, s.planLength, s.states,
                       s.learning, s.nodes, s.checks);
  }
  return out + "(medians over the solved runs; time = set-up + static roadmaps + search)\n";
}

std::string benchGainLines(const std::vector<BenchConfiguration>& configs, const std::vector<BenchSummary>& summaries) {
  if (configs.size() != summaries.size())
    throw std::invalid_argument("benchGainLines: one summary per configuration expected");
  std::string out;
  for (std::size_t c = 0; c < configs.size(); ++c)
    for (std::size_t n = 0; n < configs.size(); ++n) {
      const BenchConfiguration &with = configs[c], &without = configs[n];
      const double stepsWith = summaries[c].steps, stepsWithout = summaries[n].steps, floor = summaries[c].floor;
      const bool comparable = with.heuristic && !without.heuristic && with.learning == without.learning &&
                              (with.strategy == without.strategy || without.strategy == kUninformedStrategy);
      if (!comparable || stepsWith <= 0.0 || stepsWithout <= 0.0) continue;
      // With learning, a run takes at least its learning actions and its plan's steps whatever
      // its choices: the gain a perfect choice of actions could reach.
      const std::string cap =
          with.learning && floor > 0.0
              ? fmt::format(" (at most {:.2f}x with {}'s learning actions and plan steps alone, median {:.0f})",
                            stepsWithout / floor, with.name, floor)
              : "";
      out += fmt::format("gain in median steps, {} over {}: {:.2f}x{}\n", without.name, with.name,
                         stepsWithout / stepsWith, cap);
    }
  return out;
}

std::string formatBenchReport(const BenchSettings& settings, const std::vector<BenchConfiguration>& configs,
                              const std::vector<std::vector<BenchRun>>& runs) {
  if (configs.size() != runs.size())
    throw std::invalid_argument("formatBenchReport: one list of runs per configuration expected");
  std::vector<BenchSummary> summaries;
  for (const auto& r : runs) summaries.push_back(summarize(r));
  return benchSettingsLine(settings) + benchTable(configs, summaries) + benchGainLines(configs, summaries);
}

std::string benchCsvHeader() {
  return "problem,configuration,seed,solved,steps,seconds,search_seconds,states,plan_length,learning_actions,"
         "roadmap_nodes,collision_checks,post_seconds,fine_check_ok,cpu_seconds,commit,machine\n";
}

std::string benchCsvRow(const std::string& problem, const std::string& configuration, const BenchRun& r,
                        const Provenance& provenance) {
  const std::string post = r.postSeconds ? fmt::format("{:.6f}", *r.postSeconds) : "";
  const std::string fine = r.fineCheckOk ? (*r.fineCheckOk ? "1" : "0") : "";
  return fmt::format("{},{},{},{},{},{:.6f},{:.6f},{},{},{},{},{},{},{},{:.6f},{},\"{}\"\n", problem, configuration,
                     r.seed, r.solved ? 1 : 0, r.steps, r.seconds, r.searchSeconds, r.states, r.planLength, r.learning,
                     r.nodes, r.checks, post, fine, r.cpuSeconds, provenance.commit, provenance.machine);
}

}  // namespace asymov::post
