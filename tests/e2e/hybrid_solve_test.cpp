// asymov solve and asymov bench on the paper's forklift examples, end to end: plans valid for
// validate-plan, final trajectories collision-free under the independent fine check, the same
// seed the same result, both kinds of solution across seeds, exit codes and explanations.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <algorithm>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/provenance.hpp"
#include "support/run_program.hpp"
#include "support/temp_dir.hpp"

namespace asymov {
namespace {

using testing::runAsymov;
using testing::tempDir;

const std::string kForklifts = std::string(ASYMOV_SOURCE_DIR) + "/examples/forklifts/";

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

struct Solved {
  testing::ProgramResult run;
  std::string dir;
};

Solved solve(const std::string& problem, int seed, const std::string& tag) {
  const std::string dir = tempDir() + "/" + tag + "-" + std::to_string(seed);
  auto r = runAsymov({"solve", kForklifts + problem + ".links.yaml", "--seed", std::to_string(seed), "--time-limit",
                      "60", "--out", dir, "-q"});
  return {r, dir};
}

void expectValidAndFree(const Solved& s, const std::string& domain, const std::string& problem) {
  ASSERT_EQ(s.run.exitCode, 0) << s.run.out << s.run.err;
  EXPECT_TRUE(has(s.run.out, "status: solved")) << s.run.out;
  EXPECT_TRUE(has(s.run.out, "fine check collision-free")) << s.run.out;
  auto v = runAsymov({"validate-plan", kForklifts + domain, kForklifts + problem, s.dir + "/plan.txt"});
  EXPECT_EQ(v.exitCode, 0) << v.out << v.err;
  EXPECT_TRUE(has(v.out, "plan valid")) << v.out;
  EXPECT_TRUE(std::filesystem::exists(s.dir + "/result.json"));
  const std::string result = readFile(s.dir + "/result.json");
  EXPECT_TRUE(has(result, "\"status\": \"solved\""));
  // A trajectory CSV per trajectory of the result, each headed by the time and the variables.
  std::size_t tracks = 0, files = 0;
  for (std::size_t at = result.find("\"variables\": ["); at != std::string::npos;
       at = result.find("\"variables\": [", at + 1))
    ++tracks;
  for (const auto& entry : std::filesystem::directory_iterator(s.dir)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with("trajectory-") || !name.ends_with(".csv")) continue;
    ++files;
    EXPECT_TRUE(readFile(entry.path().string()).starts_with("time,")) << name;
  }
  EXPECT_GT(tracks, 0u);
  EXPECT_EQ(files, tracks);
}

TEST(HybridSolve, ProblemOneAcrossSeedsFindsBothKindsOfSolution) {
  // forklift-2 brings the box through the passage once the big-box is moved, or forklift-1
  // takes it over: from the window sill, or from room B once the passage is clear.
  int byForklift2 = 0, byForklift1 = 0;
  for (int seed : {1, 2, 5, 7}) {
    SCOPED_TRACE(seed);
    Solved s = solve("problem1", seed, "p1");
    expectValidAndFree(s, "domain.pddl", "problem1.pddl");
    const std::string plan = readFile(s.dir + "/plan.txt");
    if (has(plan,
            "(place forklift-2 flat-box forklift-2-with-flat-box forklift-2-with-flat-box-put "
            "forklift-2-at-flat-box flat-box-goal)"))
      ++byForklift2;
    if (has(plan,
            "(place forklift-1 flat-box forklift-1-with-flat-box forklift-1-with-flat-box-put "
            "forklift-1-at-flat-box flat-box-goal)"))
      ++byForklift1;
    if (byForklift2 > 0 && byForklift1 > 0 && seed >= 2) break;
  }
  EXPECT_GT(byForklift2, 0);
  EXPECT_GT(byForklift1, 0);
}

TEST(HybridSolve, SameSeedSamePlanAndResult) {
  Solved a = solve("problem1", 4, "same-a");
  Solved b = solve("problem1", 4, "same-b");
  ASSERT_EQ(a.run.exitCode, 0);
  ASSERT_EQ(b.run.exitCode, 0);
  EXPECT_EQ(readFile(a.dir + "/plan.txt"), readFile(b.dir + "/plan.txt"));
  // The search's step count is in the first line; times differ, steps may not.
  auto steps = [](const std::string& out) { return out.substr(0, out.find(" steps")); };
  EXPECT_EQ(steps(a.run.out), steps(b.run.out));
}

TEST(HybridSolve, TheVariantsForceEachKindOfSolution) {
  {
    // The window walled up: the big-box must be moved out of the passage.
    Solved s = solve("problem1-window-closed", 1, "closed");
    expectValidAndFree(s, "domain.pddl", "problem1-window-closed.pddl");
    const std::string plan = readFile(s.dir + "/plan.txt");
    EXPECT_TRUE(has(plan, "(pick forklift-1 big-box") || has(plan, "(pick forklift-2 big-box")) << plan;
    EXPECT_FALSE(has(plan, "flat-box-on-sill")) << plan;
  }
  {
    // The big-box cannot be picked: the hand-over through the window is the only way.
    Solved s = solve("problem1-big-box-fixed", 2, "fixed");
    expectValidAndFree(s, "domain.pddl", "problem1-big-box-fixed.pddl");
    const std::string plan = readFile(s.dir + "/plan.txt");
    // forklift-2 leaves it in the window (at flat-box-on-sill, or at an `any` placement, which
    // includes the sill) and forklift-1 takes it from there.
    EXPECT_TRUE(has(plan, "(pick forklift-1 flat-box")) << plan;
    EXPECT_FALSE(has(plan, "big-box")) << plan;
  }
}

TEST(HybridSolve, ProblemTwoWithTheDoorAndTheKey) {
  Solved s = solve("problem2", 1, "door");
  expectValidAndFree(s, "domain-door.pddl", "problem2.pddl");
}

TEST(HybridSolve, UnreachableGoalEndsInItsTimeLimitAndSaysWhy) {
  auto r = runAsymov({"solve", kForklifts + "problem1-unreachable.links.yaml", "--time-limit", "2", "-q"});
  EXPECT_EQ(r.exitCode, 11) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "status: limit")) << r.out;
  EXPECT_TRUE(has(r.out, "why: goal (on flat-box flat-box-goal) was never reached")) << r.out;
}

TEST(HybridSolve, InputErrorsAreReported) {
  auto missing = runAsymov({"solve", "/no/such/problem.links.yaml"});
  EXPECT_EQ(missing.exitCode, 3);
  EXPECT_TRUE(has(missing.err, "/no/such/problem.links.yaml")) << missing.err;
  // A folder with several links files must be told which one.
  auto several = runAsymov({"solve", kForklifts});
  EXPECT_EQ(several.exitCode, 3);
  EXPECT_TRUE(has(several.err, "several links files")) << several.err;
  auto bad = runAsymov({"solve", kForklifts + "problem1.links.yaml", "--strategy", "greedy"});
  EXPECT_EQ(bad.exitCode, 2);
}

// Validation checks the paths it uses as finely as the final check of the trajectories: with
// a coarse roadmap resolution, runs that skip that (--fine-resolution 0) can hand post-processing
// a path through a wall's corner, which the fine check finds (exit 14, never 0); with it, every
// run is collision-free.
TEST(HybridSolve, PathsAreValidatedAsFinelyAsTheFinalCheck) {
  const std::string problem = kForklifts + "problem1-window-closed.links.yaml";
  int caught = 0;
  for (const char* seed : {"1", "2", "3", "4"}) {
    auto coarse = runAsymov({"solve", problem, "--seed", seed, "--resolution", "0.6", "--fine-resolution", "0"});
    if (has(coarse.out, "fine check FAILED")) {
      ++caught;
      EXPECT_EQ(coarse.exitCode, 14) << coarse.out;
      EXPECT_TRUE(has(coarse.err, "the final trajectories collide")) << coarse.err;
    } else {
      EXPECT_EQ(coarse.exitCode, 0) << coarse.out << coarse.err;
    }
    auto fine = runAsymov({"solve", problem, "--seed", seed, "--resolution", "0.6"});
    EXPECT_EQ(fine.exitCode, 0) << fine.out << fine.err;
    EXPECT_TRUE(has(fine.out, "fine check collision-free")) << fine.out;
  }
  // Else the seeds no longer show the coarse failure and this test proves nothing: pick others.
  EXPECT_GE(caught, 1);
}

// Post-processing steps can be left out: no shortcut keeps the path length, no coordination
// keeps the sequential makespan.
TEST(HybridSolve, PostProcessingStepsCanBeLeftOut) {
  const std::string problem = kForklifts + "problem1-window-closed.links.yaml";
  auto numbers = [](const std::string& out, const std::string& before, const std::string& mid) {
    const auto a = out.find(before);
    const auto b = out.find(mid, a);
    if (a == std::string::npos || b == std::string::npos) return std::pair{-1.0, -2.0};
    return std::pair{std::stod(out.substr(a + before.size())), std::stod(out.substr(b + mid.size()))};
  };
  auto all = runAsymov({"solve", problem, "--seed", "3"});
  auto plain = runAsymov({"solve", problem, "--seed", "3", "--no-shortcut", "--no-coordination"});
  ASSERT_EQ(all.exitCode, 0) << all.err;
  ASSERT_EQ(plain.exitCode, 0) << plain.err;
  const auto [lenBefore, lenAfter] = numbers(all.out, "path length ", "-> ");
  EXPECT_LT(lenAfter, lenBefore) << all.out;  // else the flags below would prove nothing
  const auto [plainBefore, plainAfter] = numbers(plain.out, "path length ", "-> ");
  EXPECT_DOUBLE_EQ(plainBefore, plainAfter) << plain.out;
  EXPECT_DOUBLE_EQ(plainBefore, lenBefore);  // the same search
  const auto [seq, coord] = numbers(all.out, "makespan ", "sequential, ");
  EXPECT_LT(coord, seq) << all.out;
  const auto [plainSeq, plainCoord] = numbers(plain.out, "makespan ", "sequential, ");
  EXPECT_DOUBLE_EQ(plainSeq, plainCoord) << plain.out;
  EXPECT_TRUE(has(plain.out, "fine check collision-free")) << plain.out;
}

TEST(HybridBench, PrintsTheTableAndOneCsvRowPerRun) {
  const std::string csv = tempDir() + "/bench.csv";
  auto r = runAsymov({"bench", kForklifts + "problem1-window-closed.links.yaml", "--runs", "2", "--configs",
                      "hybrid-learning,none-learning", "--time-limit", "30", "--csv", csv, "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "| hybrid-learning | 2/2 (100%) |")) << r.out;
  EXPECT_TRUE(has(r.out, "| none-learning |")) << r.out;
  const std::string rows = readFile(csv);
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 5);  // header + 2 configurations x 2 runs
  // Every figure says where it comes from: the build's commit and the machine, first line and
  // every row.
  const std::string provenance = "asymov at commit " + std::string(buildCommit()) + " on ";
  EXPECT_EQ(r.out.rfind(provenance, 0), 0u) << r.out;
  EXPECT_TRUE(has(r.out.substr(0, r.out.find('\n')), " cores")) << r.out;
  EXPECT_TRUE(has(rows, ",cpu_seconds,commit,machine\n")) << rows;
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '"'), 2 * 4) << rows;  // the machine, quoted, in each row
  EXPECT_TRUE(has(rows, "," + std::string(buildCommit()) + ",\"")) << rows;
  auto bad = runAsymov({"bench", kForklifts + "problem1.links.yaml", "--configs", "fast-learning"});
  EXPECT_EQ(bad.exitCode, 2);
}

// bench takes solve's planner options (one mapping for both) and says in its first line the ones
// not at their defaults; --static-learning still works, with a warning, for old scripts.
TEST(HybridBench, TakesThePlannerOptionsOfSolve) {
  const std::string problem = kForklifts + "problem1-window-closed.links.yaml";
  auto r = runAsymov({"bench", problem, "--runs", "1", "--configs", "none-learning,none-static", "--step-limit", "20",
                      "--resolution", "0.03", "--fine-resolution", "0.015", "--connection-distance", "5", "--certify",
                      "--static", "2", "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out,
                  "static roadmaps: 2 learning actions per unit, step limit 20, resolution 0.03 m, fine "
                  "resolution 0.015 m, connection distance 5, roadmap edges certified\n"))
      << r.out;
  EXPECT_TRUE(has(r.out, "| none-learning |")) << r.out;
  auto old = runAsymov({"bench", problem, "--runs", "1", "--configs", "none-static", "--step-limit", "5",
                        "--static-learning", "2", "-q"});
  ASSERT_EQ(old.exitCode, 0) << old.err;
  EXPECT_TRUE(has(old.err, "warning: --static-learning is deprecated; use --static 2\n")) << old.err;
  EXPECT_TRUE(has(old.out, "static roadmaps: 2 learning actions per unit")) << old.out;
  EXPECT_EQ(runAsymov({"bench", problem, "--static", "0"}).exitCode, 2);
  EXPECT_EQ(runAsymov({"bench", problem, "--heuristic", "none"}).exitCode, 2);  // --configs says it
}

// A configuration may name its learning strategy; its runs are then those of `solve` with that
// strategy, and the table says the gain of every heuristic configuration over every one without.
TEST(HybridBench, AConfigurationNamesItsStrategyAndTheGainIsPrinted) {
  const std::string problem = kForklifts + "problem1-window-closed.links.yaml";
  const std::string csv = tempDir() + "/bench-strategy.csv";
  auto r = runAsymov({"bench", problem, "--runs", "1", "--configs", "hybrid-learning,none-learning-uniform",
                      "--time-limit", "30", "--csv", csv, "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto stepsOf = [](const std::string& solveOut) {
    const auto at = solveOut.find("search: ");
    return at == std::string::npos ? -1L : std::stol(solveOut.substr(at + 8));
  };
  // The CSV row of a configuration's run, split at commas.
  auto rowOf = [&](const std::string& config) {
    std::istringstream rows(readFile(csv));
    for (std::string row; std::getline(rows, row);) {
      std::vector<std::string> f;
      std::istringstream fields(row);
      for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
      if (f.size() > 9 && f[1] == config) return f;
    }
    return std::vector<std::string>(10, "-2");
  };
  auto stepsIn = [&](const std::string& config) { return std::stol(rowOf(config)[4]); };
  // A run's learning actions plus its plan length (columns 10 and 9).
  auto floorIn = [&](const std::string& config) {
    const auto f = rowOf(config);
    return std::stol(f[9]) + std::stol(f[8]);
  };
  auto uniform = runAsymov({"solve", problem, "--seed", "1", "--heuristic", "none", "--strategy", "uniform"});
  auto autoNone = runAsymov({"solve", problem, "--seed", "1", "--heuristic", "none"});
  auto hybrid = runAsymov({"solve", problem, "--seed", "1"});
  ASSERT_EQ(uniform.exitCode, 0) << uniform.err;
  ASSERT_NE(stepsOf(uniform.out), stepsOf(autoNone.out));  // else this test could not tell them apart
  EXPECT_EQ(stepsIn("none-learning-uniform"), stepsOf(uniform.out));
  EXPECT_EQ(stepsIn("hybrid-learning"), stepsOf(hybrid.out));
  const double gain = static_cast<double>(stepsOf(uniform.out)) / static_cast<double>(stepsOf(hybrid.out));
  EXPECT_TRUE(
      has(r.out, fmt::format("gain in median steps, none-learning-uniform over hybrid-learning: {:.2f}x", gain)))
      << r.out;
  // The cap: the same steps without heuristic over the heuristic run's learning and plan steps.
  const double cap = static_cast<double>(stepsOf(uniform.out)) / static_cast<double>(floorIn("hybrid-learning"));
  EXPECT_GT(cap, gain);
  EXPECT_TRUE(has(r.out, fmt::format("(at most {:.2f}x with hybrid-learning's learning actions and plan steps alone, "
                                     "median {}",
                                     cap, floorIn("hybrid-learning"))))
      << r.out;
  auto bad = runAsymov({"bench", problem, "--configs", "none-learning-greedy"});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_TRUE(has(bad.err, "none-learning-greedy")) << bad.err;
}

}  // namespace
}  // namespace asymov
