// What `asymov solve` and `asymov plan` write for two cases the examples of
// examples/pddlstream-2d brought up:
// - a disjunctive goal that reaches the planners (dual with a red region wide enough for a block,
//   so that `asymov generate` keeps both options of `any-of`): the grounder reaches it with an
//   internal action, which no plan output lists (printed plan, plan.txt, result.json), so that
//   `validate-plan` accepts the plan;
// - mirror, seed 1, with the viewer page: its tracks' times never decrease where a motion ends
//   and the pick starts (the page's check refused them: "times decrease at keyframe 11");
// - and what the search did over and over in every one of them: the gantry back at r0-goal, which
//   is its start's configuration, tried `(goto r0 r0-goal r0-start transit)` at every merge of its
//   roadmap, though r0-start's only node is where it stands.
#include <gtest/gtest.h>

#include <filesystem>

#include <sstream>
#include <string>
#include <vector>

#include "support/run_program.hpp"
#include "support/temp_dir.hpp"

namespace asymov {
namespace {

using testing::readFile;
using testing::runAsymov;
using testing::TempDir;

const std::string kExamples = std::string(ASYMOV_SOURCE_DIR) + "/examples/pddlstream-2d/";

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

// dual's meta.yaml with red x -1.0 .. -0.6 (a frame within -0.9 .. -0.7) instead of -1.0 .. -0.85.
std::string wideRedDual() {
  std::string meta = readFile(kExamples + "dual/meta.yaml");
  const std::string narrow = "max: [-0.95, 0.01]", wide = "max: [-0.7, 0.01]";
  int replaced = 0;
  for (auto at = meta.find(narrow); at != std::string::npos; at = meta.find(narrow, at)) {
    meta.replace(at, narrow.size(), wide);
    ++replaced;
  }
  EXPECT_EQ(replaced, 2);  // a's and b's red
  return meta;
}

TEST(Pddlstream2dOutputs, DisjunctiveGoalPlansListNoInternalAction) {
  TempDir dir;
  dir.write("meta.yaml", wideRedDual());
  dir.write("world.yaml", readFile(kExamples + "dual/world.yaml"));
  const std::string d = dir.path().string();
  auto g = runAsymov({"generate", d + "/meta.yaml"});
  ASSERT_EQ(g.exitCode, 0) << g.output();
  const std::string problem = readFile(d + "/problem.pddl");
  ASSERT_TRUE(has(problem, "(or (on a a-goal-red) (on a a-goal-green))")) << problem;

  // The hybrid planner.
  auto s = runAsymov({"solve", d + "/problem.links.yaml", "--seed", "1", "--out", d + "/out", "-q"});
  ASSERT_EQ(s.exitCode, 0) << s.output();
  EXPECT_TRUE(has(s.out, "plan (")) << s.out;
  EXPECT_FALSE(has(s.out, "asymov-internal")) << s.out;
  const std::string plan = readFile(d + "/out/plan.txt");
  ASSERT_FALSE(plan.empty());
  EXPECT_FALSE(has(plan, "asymov-internal")) << plan;
  const std::string result = readFile(d + "/out/result.json");
  ASSERT_FALSE(result.empty());
  EXPECT_FALSE(has(result, "asymov-internal"));
  // Every printed action is in plan.txt, in order, and the plan ends with the gantry's way home.
  std::istringstream lines(plan);
  std::vector<std::string> steps;
  for (std::string line; std::getline(lines, line);)
    if (!line.empty() && line[0] == '(') steps.push_back(line);
  ASSERT_FALSE(steps.empty());
  EXPECT_TRUE(has(s.out, "plan (" + std::to_string(steps.size()) + " actions)")) << s.out;
  EXPECT_TRUE(steps.back().starts_with("(goto r0 ")) << steps.back();
  auto v = runAsymov({"validate-plan", d + "/domain.pddl", d + "/problem.pddl", d + "/out/plan.txt"});
  EXPECT_EQ(v.exitCode, 0) << v.output();
  EXPECT_TRUE(has(v.out, "plan valid: " + std::to_string(steps.size()) + " steps")) << v.out;

  // The classical planner on the same problem.
  auto p = runAsymov({"plan", d + "/domain.pddl", d + "/problem.pddl", "--plan-file", d + "/classical.txt", "-q"});
  ASSERT_EQ(p.exitCode, 0) << p.output();
  EXPECT_FALSE(has(p.out, "asymov-internal")) << p.out;
  auto vc = runAsymov({"validate-plan", d + "/domain.pddl", d + "/problem.pddl", d + "/classical.txt"});
  EXPECT_EQ(vc.exitCode, 0) << vc.output();
  EXPECT_TRUE(has(vc.out, "plan valid")) << vc.out;
}

TEST(Pddlstream2dOutputs, MirrorSeed1WritesTheViewerPage) {
  TempDir dir;
  const std::string d = dir.path().string();
  auto s = runAsymov({"solve", kExamples + "mirror/problem.links.yaml", "--seed", "1", "--out", d + "/out", "--html",
                      d + "/view.html", "-q"});
  ASSERT_EQ(s.exitCode, 0) << s.output();
  EXPECT_FALSE(readFile(d + "/view.html").empty());
  // The CSV rows' times increase strictly (a repeated configuration at the same time is written once).
  // One robot carries a (which one depends on the seed's search); the other may stay.
  std::vector<std::string> csvs;
  for (const auto& e : std::filesystem::directory_iterator(d + "/out"))
    if (e.path().extension() == ".csv") csvs.push_back(e.path().string());
  EXPECT_GE(csvs.size(), 2u);  // a and the robot that carries it
  EXPECT_TRUE(std::filesystem::exists(d + "/out/trajectory-a.csv"));
  for (const std::string& csv : csvs) {
    SCOPED_TRACE(csv);
    std::istringstream in(readFile(csv));
    std::string line;
    ASSERT_TRUE(std::getline(in, line));  // the header
    double previous = -1.0;
    int rows = 0;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      const double t = std::stod(line.substr(0, line.find(',')));
      EXPECT_GT(t, previous) << "row " << rows + 2 << ": " << line;
      previous = t;
      ++rows;
    }
  }
}

// Stopped after 60 steps (blocked seed 1 solves in 76): before, the explanation named
// "r0/transit: no node of r0-start connected to where it is (14 times)".
TEST(Pddlstream2dOutputs, TheMoveToWhereTheGantryStandsIsNotRetried) {
  auto s = runAsymov({"solve", kExamples + "blocked/problem.links.yaml", "--seed", "1", "--step-limit", "60"});
  ASSERT_EQ(s.exitCode, 11) << s.output();
  EXPECT_TRUE(has(s.output(), "why: ")) << s.output();
  EXPECT_FALSE(has(s.output(), "no node of r0-start connected to where it is")) << s.output();
}

}  // namespace
}  // namespace asymov
