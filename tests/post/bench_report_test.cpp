#include "post/bench_report.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace asymov::post {
namespace {

BenchRun run(std::uint64_t seed, bool solved, std::uint64_t steps, double seconds, std::size_t planLength,
             std::uint64_t learning) {
  BenchRun r;
  r.seed = seed;
  r.solved = solved;
  r.steps = steps;
  r.seconds = seconds;
  r.searchSeconds = seconds / 2;
  r.states = 10 * steps;
  r.planLength = planLength;
  r.nodes = 3 * learning;
  r.learning = learning;
  r.checks = 100 * steps;
  return r;
}

TEST(BenchReport, MedianOfOddAndEvenCounts) {
  EXPECT_EQ(median({}), 0.0);
  EXPECT_EQ(median({3, 1, 2}), 2.0);
  EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
}

TEST(BenchReport, SummaryIsOverTheSolvedRunsOnly) {
  const BenchSummary s =
      summarize({run(1, true, 100, 2.0, 10, 20), run(2, false, 999, 60.0, 0, 500), run(3, true, 300, 4.0, 12, 40)});
  EXPECT_EQ(s.runs, 3u);
  EXPECT_EQ(s.solved, 2u);
  EXPECT_EQ(s.steps, 200.0);
  EXPECT_EQ(s.seconds, 3.0);
  EXPECT_EQ(s.planLength, 11.0);
  EXPECT_EQ(s.learning, 30.0);
  EXPECT_EQ(s.floor, 41.0);  // (30 + 52) / 2
  EXPECT_EQ(s.nodes, 90.0);
  EXPECT_EQ(s.checks, 20000.0);
  const BenchSummary none = summarize({run(1, false, 5, 1.0, 0, 1)});
  EXPECT_EQ(none.solved, 0u);
  EXPECT_EQ(none.steps, 0.0);
}

TEST(BenchReport, TheTableHasOneRowPerConfiguration) {
  const std::vector<BenchConfiguration> configs{{"hybrid-learning", true, true, "auto"},
                                                {"none-learning", false, true, "auto"}};
  const std::vector<BenchSummary> summaries{summarize({run(1, true, 100, 2.0, 10, 20), run(2, true, 300, 4.0, 12, 40)}),
                                            summarize({run(1, true, 400, 8.0, 10, 50), run(2, false, 1, 1.0, 0, 0)})};
  EXPECT_EQ(benchTable(configs, summaries),
            "| configuration | solved | median steps | median time (s) | median plan length | median states | "
            "median learning actions | median roadmap nodes | median collision checks |\n"
            "|---|---|---|---|---|---|---|---|---|\n"
            "| hybrid-learning | 2/2 (100%) | 200 | 3.000 | 11 | 2000 | 30 | 90 | 20000 |\n"
            "| none-learning | 1/2 (50%) | 400 | 8.000 | 10 | 4000 | 50 | 150 | 40000 |\n"
            "(medians over the solved runs; time = set-up + static roadmaps + search)\n");
  EXPECT_THROW(benchTable(configs, {}), std::invalid_argument);
}

TEST(BenchReport, GainLinesPairAHeuristicWithAComparableConfigurationWithout) {
  const std::vector<BenchConfiguration> configs{{"hybrid-learning", true, true, "auto"},
                                                {"none-learning", false, true, "auto"},
                                                {"none-learning-uniform", false, true, "uniform"},
                                                {"none-learning-plan", false, true, "plan"},
                                                {"hybrid-static", true, false, "auto"},
                                                {"none-static", false, false, "auto"}};
  std::vector<BenchSummary> s(configs.size());
  s[0].steps = 200, s[0].floor = 50;
  s[1].steps = 300;
  s[2].steps = 500;
  s[3].steps = 250;  // a strategy other than the heuristic run's, and not uniform: no gain line
  s[4].steps = 100, s[4].floor = 20;
  s[5].steps = 150;
  EXPECT_EQ(benchGainLines(configs, s),
            "gain in median steps, none-learning over hybrid-learning: 1.50x (at most 6.00x with hybrid-learning's "
            "learning actions and plan steps alone, median 50)\n"
            "gain in median steps, none-learning-uniform over hybrid-learning: 2.50x (at most 10.00x with "
            "hybrid-learning's learning actions and plan steps alone, median 50)\n"
            "gain in median steps, none-static over hybrid-static: 1.50x\n");
  s[1].steps = 0;  // nothing solved: no line
  EXPECT_EQ(benchGainLines(configs, s).find("none-learning over"), std::string::npos);
}

TEST(BenchReport, TheSettingsLineAndTheCsvRows) {
  BenchSettings b{"problem1.links.yaml", 20, 1, 60.0, "auto", 120, {}, {}};
  EXPECT_EQ(benchSettingsLine(b),
            "problem1.links.yaml: 20 runs per configuration (seeds 1..20), time limit 60 s, strategy auto (unless a "
            "configuration names one), static roadmaps: 120 learning actions per unit\n");
  b.notes = {"40 PRM steps per learning action", "resolution 0.05 m"};
  EXPECT_NE(benchSettingsLine(b).find("per unit, 40 PRM steps per learning action, resolution 0.05 m\n"),
            std::string::npos);
  EXPECT_EQ(benchCsvHeader(),
            "problem,configuration,seed,solved,steps,seconds,search_seconds,states,plan_length,learning_actions,"
            "roadmap_nodes,collision_checks,post_seconds,fine_check_ok,cpu_seconds,commit,machine\n");
  const Provenance at{"abc1234", "Some CPU @ 2.20GHz, 2 cores, 24 GiB"};
  EXPECT_EQ(benchCsvRow("p.links.yaml", "none-static", run(7, true, 12, 1.5, 4, 2), at),
            "p.links.yaml,none-static,7,1,12,1.500000,0.750000,120,4,2,6,1200,,,0.000000,abc1234,"
            "\"Some CPU @ 2.20GHz, 2 cores, 24 GiB\"\n");
  BenchRun post = run(7, true, 12, 1.5, 4, 2);
  post.postSeconds = 0.25;
  post.fineCheckOk = false;
  post.cpuSeconds = 1.125;
  EXPECT_EQ(benchCsvRow("p.links.yaml", "none-static", post, at),
            "p.links.yaml,none-static,7,1,12,1.500000,0.750000,120,4,2,6,1200,0.250000,0,1.125000,abc1234,"
            "\"Some CPU @ 2.20GHz, 2 cores, 24 GiB\"\n");
  // With the provenance, it comes first.
  b.provenance = at;
  EXPECT_EQ(benchSettingsLine(b).rfind("asymov at commit abc1234 on Some CPU @ 2.20GHz, 2 cores, 24 GiB\n"
                                       "problem1.links.yaml: 20 runs",
                                       0),
            0u);
}

TEST(BenchReport, TheWholeReportIsTheSettingsTheTableAndTheGains) {
  const BenchSettings b{"p.links.yaml", 1, 5, 30.0, "auto", 120, {}, {}};
  const std::vector<BenchConfiguration> configs{{"hybrid-static", true, false, "auto"},
                                                {"none-static", false, false, "auto"}};
  const std::vector<std::vector<BenchRun>> runs{{run(5, true, 10, 1.0, 4, 0)}, {run(5, true, 30, 2.0, 4, 0)}};
  const std::string text = formatBenchReport(b, configs, runs);
  EXPECT_EQ(text.rfind("p.links.yaml: 1 runs per configuration (seeds 5..5), time limit 30 s", 0), 0u) << text;
  EXPECT_NE(text.find("| none-static | 1/1 (100%) | 30 |"), std::string::npos) << text;
  EXPECT_NE(text.find("gain in median steps, none-static over hybrid-static: 3.00x\n"), std::string::npos) << text;
  EXPECT_THROW(formatBenchReport(b, configs, {}), std::invalid_argument);
}

}  // namespace
}  // namespace asymov::post
