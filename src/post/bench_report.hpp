#pragma once
// The results of `asymov bench` from its runs: one row per run (the CSV), the medians of each
// configuration over its solved runs, the table in the paper's shape and the paper's "gain" lines.
// Computing them needs no planner: the rows are plain data, so the table can be tested (and
// recomputed from a CSV) without running anything.
//
//   std::vector<post::BenchRun> runs = ...;  // one per seed, per configuration
//   fmt::print("{}", post::formatBenchReport(settings, configurations, runsPerConfiguration));
#include "core/provenance.hpp"
#include "core/statistics.hpp"
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace asymov::post {

// One run of the planner.
struct BenchRun {
  std::uint64_t seed = 0;
  bool solved = false;
  std::uint64_t steps = 0;
  double seconds = 0.0;  // set-up + static roadmaps + search
  double searchSeconds = 0.0;
  std::size_t states = 0, planLength = 0, nodes = 0;  // nodes: of every roadmap
  std::uint64_t learning = 0, checks = 0;             // learning actions, collision checks
  // `bench --post` only, for a solved run: the post-processing's seconds and whether the fine
  // check of its trajectories found them free.
  std::optional<double> postSeconds;
  std::optional<bool> fineCheckOk;
  // The processor time of the run (search, and post-processing with --post; user + system),
  // beside the wall-clock times above: on a shared machine the two differ.
  double cpuSeconds = 0.0;
};

// A configuration of the bench, as the gain lines compare them.
struct BenchConfiguration {
  std::string name;       // "hybrid-learning", "none-learning-uniform"
  bool heuristic = true;  // false: no heuristic (`none`)
  bool learning = true;   // false: static roadmaps
  std::string strategy;   // the learning strategy of its runs
};

// The learning strategy that takes no help from the task planner: a configuration without
// heuristic that uses it is compared with heuristic configurations of any strategy.
inline constexpr const char* kUninformedStrategy = "uniform";

// What the first line of the report says about the bench.
struct BenchSettings {
  std::string problem;  // the links file's name
  std::size_t runs = 0;
  std::uint64_t firstSeed = 1;
  double timeLimit = 0.0;
  std::string strategy;
  std::size_t staticLearning = 0;
  std::vector<std::string> notes;  // settings that differ from the defaults, "40 PRM steps per learning action"
  Provenance provenance;           // the build and the machine (Provenance::current()); empty: not printed
};

// The medians of a configuration over its solved runs (0 when none is solved).
struct BenchSummary {
  std::size_t runs = 0, solved = 0;
  double steps = 0, seconds = 0, planLength = 0, states = 0, learning = 0, nodes = 0, checks = 0;
  // A run's learning actions plus its plan length: the fewest steps any choice of actions could
  // have taken with the same learning.
  double floor = 0;
};

// The median (core/statistics.hpp).
using asymov::median;
BenchSummary summarize(const std::vector<BenchRun>& runs);

// The report's parts, each ending in a newline. The settings line follows the provenance line
// (Provenance::line()) when the settings hold one.
std::string benchSettingsLine(const BenchSettings& settings);
std::string benchTable(const std::vector<BenchConfiguration>& configurations,
                       const std::vector<BenchSummary>& summaries);
// The paper's gain: median steps without heuristic over median steps with it, for every pair of
// a heuristic configuration and one without in the same mode whose strategies are the same or,
// for the one without, kUninformedStrategy; with learning, also the cap that the heuristic
// configuration's median floor puts on it.
std::string benchGainLines(const std::vector<BenchConfiguration>& configurations,
                           const std::vector<BenchSummary>& summaries);
// The settings line, the table and the gain lines; `runs[c]` are the runs of configurations[c].
std::string formatBenchReport(const BenchSettings& settings, const std::vector<BenchConfiguration>& configurations,
                              const std::vector<std::vector<BenchRun>>& runs);

// The CSV: the header line and one row per run (post_seconds and fine_check_ok empty without
// `bench --post` and for an unsolved run), then cpu_seconds, the commit and the machine.
std::string benchCsvHeader();
std::string benchCsvRow(const std::string& problem, const std::string& configuration, const BenchRun& run,
                        const Provenance& provenance);

}  // namespace asymov::post
