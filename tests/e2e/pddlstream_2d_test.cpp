// asymov solve on examples/pddlstream-2d end to end: PDDLStream's 2D problems (tight, blocked,
// dual, mirror) with a gantry. Each plan is valid for validate-plan, the fine check of its
// trajectories finds them free, the blocks end where the goal wants them and the gantries where
// they started (read from the last row of the trajectory files), and the same seed gives the same
// plan. The committed generated files are what `asymov generate meta.yaml` writes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/generated_example.hpp"
#include "support/run_program.hpp"
#include "support/temp_dir.hpp"

namespace asymov {
namespace {

using testing::readFile;
using testing::runAsymov;
using testing::tempDir;

const std::string kExamples = std::string(ASYMOV_SOURCE_DIR) + "/examples/pddlstream-2d/";

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

// Solves examples/pddlstream-2d/NAME with `seed` (and `extra` options) into a fresh folder,
// checks the exit code, the plan and the fine check; returns the folder.
std::string solveAndCheck(const std::string& name, int seed, const std::vector<std::string>& extra = {}) {
  const std::string folder = kExamples + name + "/";
  static int run = 0;
  const std::string out = tempDir() + "/pddlstream-2d-" + name + "-" + std::to_string(seed) + "-" + std::to_string(++run);
  std::vector<std::string> args{"solve", folder + "problem.links.yaml", "--seed", std::to_string(seed), "--out", out,
                                "-q"};
  args.insert(args.end(), extra.begin(), extra.end());
  auto r = runAsymov(args);
  EXPECT_EQ(r.exitCode, 0) << r.output();
  EXPECT_TRUE(has(r.out, "fine check collision-free")) << r.out;
  auto v = runAsymov({"validate-plan", folder + "domain.pddl", folder + "problem.pddl", out + "/plan.txt"});
  EXPECT_EQ(v.exitCode, 0) << v.output();
  EXPECT_TRUE(has(v.out, "plan valid")) << v.out;
  EXPECT_TRUE(std::regex_search(readFile(out + "/result.json"), std::regex("\"fine_check\": \\{\\s*\"ok\": true")));
  return out;
}

// The values of the last row of DIR/trajectory-NAME.csv (time first); empty when it did not move.
std::vector<double> finalRow(const std::string& dir, const std::string& name) {
  const std::string file = dir + "/trajectory-" + name + ".csv";
  if (!std::filesystem::exists(file)) return {};
  std::istringstream in(readFile(file));
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::vector<double> values;
  std::istringstream row(last);
  for (std::string cell; std::getline(row, cell, ',');) values.push_back(std::stod(cell));
  return values;
}

// A block's final frame: x (its bottom centre; `start` when it never moved), and its yaw (the
// gantry cannot turn it).
double finalX(const std::string& dir, const std::string& block, double start) {
  const std::vector<double> row = finalRow(dir, block);  // time, x, y, z, roll, pitch, yaw
  if (row.empty()) return start;
  EXPECT_EQ(row.size(), 7u) << block;
  if (row.size() != 7u) return NAN;
  EXPECT_NEAR(row[6], 0.0, 1e-6) << block << " turned";
  return row[1];
}

// A gantry ends at its start (x, z), or never moved.
void expectBackAtStart(const std::string& dir, const std::string& robot, double x) {
  const std::vector<double> row = finalRow(dir, robot);  // time, x, z
  if (row.empty()) return;
  ASSERT_EQ(row.size(), 3u) << robot;
  EXPECT_NEAR(row[1], x, 1e-6) << robot;
  EXPECT_NEAR(row[2], 0.6, 1e-6) << robot;
}

// Wholly inside [lo, hi] for a block 0.2 m wide whose frame is at `x`.
void expectInside(double x, double lo, double hi, const std::string& what) {
  EXPECT_GE(x - 0.1, lo - 1e-6) << what << " at " << x;
  EXPECT_LE(x + 0.1, hi + 1e-6) << what << " at " << x;
}

void expectApart(double x1, double x2) { EXPECT_GE(std::abs(x1 - x2), 0.2 - 1e-6) << x1 << " and " << x2 << " overlap"; }

TEST(Pddlstream2d, TightPutsBothBlocksIntoRed) {
  const std::string dir = solveAndCheck("tight", 3);
  const double a = finalX(dir, "a", 0), b = finalX(dir, "b", -0.3);
  expectInside(a, 0.5, 1.0, "a");
  expectInside(b, 0.5, 1.0, "b");
  expectApart(a, b);
  expectBackAtStart(dir, "r0", -0.5);
  EXPECT_EQ(readFile(solveAndCheck("tight", 3) + "/plan.txt"), readFile(dir + "/plan.txt"));  // same seed, same plan
}

// b stands in red where a must go: it is taken before a is put down for the last time.
TEST(Pddlstream2d, BlockedMovesBFirst) {
  const std::vector<std::string> uniform{"--strategy", "uniform"};  // as in the README
  const std::string dir = solveAndCheck("blocked", 4, uniform);
  const double a = finalX(dir, "a", 0), b = finalX(dir, "b", 0.75), c = finalX(dir, "c", -0.9);
  expectInside(a, 0.5, 1.0, "a");
  expectApart(a, b);
  expectApart(a, c);
  expectApart(b, c);
  expectBackAtStart(dir, "r0", -0.5);
  const std::string plan = readFile(dir + "/plan.txt");
  const auto pickB = plan.find("(pick r0 b ");
  ASSERT_NE(pickB, std::string::npos) << plan;
  EXPECT_LT(pickB, plan.rfind("(place r0 a ")) << plan;
  EXPECT_EQ(readFile(solveAndCheck("blocked", 4, uniform) + "/plan.txt"), plan);
}

// Red is narrower than a block: the generator leaves that option out, and both end in green.
TEST(Pddlstream2d, DualEndsInGreen) {
  const std::string problem = readFile(kExamples + "dual/problem.pddl");
  EXPECT_TRUE(has(problem, "; a-goal-red left out: its region (meta.yaml:")) << problem;
  EXPECT_FALSE(has(problem, "(on a a-goal-red)")) << problem;
  EXPECT_TRUE(has(problem, "(on a a-goal-green)")) << problem;
  const std::string dir = solveAndCheck("dual", 1);
  const double a = finalX(dir, "a", 0), b = finalX(dir, "b", -0.3);
  expectInside(a, 0.5, 1.0, "a");
  expectInside(b, 0.5, 1.0, "b");
  expectApart(a, b);
  expectBackAtStart(dir, "r0", -0.5);
  EXPECT_EQ(readFile(solveAndCheck("dual", 1) + "/plan.txt"), readFile(dir + "/plan.txt"));
}

// Two gantries on one rail (the fine check sees them never overlap); a ends at its mirror image.
TEST(Pddlstream2d, MirrorMovesTheBlockToItsMirrorImage) {
  for (int seed : {1, 2}) {
    SCOPED_TRACE(seed);
    const std::string dir = solveAndCheck("mirror", seed);
    EXPECT_NEAR(finalX(dir, "a", -0.2), 0.2, 1e-3);
    expectBackAtStart(dir, "r0", -0.5);
    expectBackAtStart(dir, "r1", 0.5);
    EXPECT_EQ(readFile(solveAndCheck("mirror", seed) + "/plan.txt"), readFile(dir + "/plan.txt"));
  }
}

TEST(Pddlstream2d, GeneratedFilesAreUpToDate) {
  for (const char* name : {"tight", "blocked", "dual", "mirror"}) {
    SCOPED_TRACE(name);
    testing::expectGeneratedFilesUpToDate(kExamples + name + "/", std::string("pddlstream-2d-generate-") + name);
  }
}

}  // namespace
}  // namespace asymov
