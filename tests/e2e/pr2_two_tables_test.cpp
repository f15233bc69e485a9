// asymov solve on examples/pr2-two-tables end to end: the PR2 takes box-a with its right arm,
// box-b with its left while the right holds box-a, drives through the doorway and leaves both
// on table-2. The plan is valid for validate-plan, both boxes are held at once, they end on
// table-2, the fine check finds the trajectories free, and along the exported trajectory the
// base and the arms never move together (an arm reaches with the base still).
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_program.hpp"
#include "support/temp_dir.hpp"

namespace asymov {
namespace {

using testing::readFile;
using testing::runAsymov;
using testing::tempDir;

const std::string kExample = std::string(ASYMOV_SOURCE_DIR) + "/examples/pr2-two-tables/";

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  }
};

Csv readCsv(const std::string& file) {
  Csv csv;
  std::istringstream in(readFile(file));
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    std::string cell;
    std::vector<double> row;
    while (std::getline(cells, cell, ',')) {
      if (first) {
        csv.header.push_back(cell);
      } else {
        row.push_back(std::stod(cell));
      }
    }
    if (!first) csv.rows.push_back(std::move(row));
    first = false;
  }
  return csv;
}

TEST(Pr2TwoTables, CarriesBothBoxesToTheFarTableOneGroupMovingAtATime) {
  const std::string dir = tempDir() + "/pr2-two-tables";
  auto r = runAsymov({"solve", kExample + "problem.links.yaml", "--seed", "1", "--time-limit", "60", "--out", dir, "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.output();
  auto v = runAsymov({"validate-plan", kExample + "domain.pddl", kExample + "problem.pddl", dir + "/plan.txt"});
  EXPECT_EQ(v.exitCode, 0) << v.output();
  const std::string plan = readFile(dir + "/plan.txt");
  EXPECT_NE(plan.find("(pick pr2-a box-b pr2-ab"), std::string::npos) << "box-b never taken while box-a is held:\n"
                                                                       << plan;
  const std::string result = readFile(dir + "/result.json");
  EXPECT_TRUE(std::regex_search(result, std::regex("\"fine_check\": \\{\\s*\"ok\": true"))) << dir;

  // Both boxes end on table-2 (its top: x 1.35 .. 1.85, y -0.05 .. 0.85, at 0.70 m).
  for (const std::string box : {"box-a", "box-b"}) {
    const Csv c = readCsv(dir + "/trajectory-" + box + ".csv");
    ASSERT_FALSE(c.rows.empty()) << box;
    const auto& last = c.rows.back();
    EXPECT_GT(last[static_cast<std::size_t>(c.column("base.x"))], 1.35) << box;
    EXPECT_LT(last[static_cast<std::size_t>(c.column("base.x"))], 1.85) << box;
    EXPECT_GT(last[static_cast<std::size_t>(c.column("base.y"))], -0.05) << box;
    EXPECT_LT(last[static_cast<std::size_t>(c.column("base.y"))], 0.85) << box;
    EXPECT_NEAR(last[static_cast<std::size_t>(c.column("base.z"))], 0.701, 0.005) << box;
  }

  // Between two keyframes of the robot's trajectory, the base moves or an arm does, never both.
  const Csv pr2 = readCsv(dir + "/trajectory-pr2.csv");
  std::vector<int> base, arms;
  for (const char* j : {"x", "y", "theta"}) base.push_back(pr2.column(j));
  for (std::size_t i = 0; i < pr2.header.size(); ++i)
    if ((pr2.header[i].rfind("r_", 0) == 0 || pr2.header[i].rfind("l_", 0) == 0) &&
        pr2.header[i].find("gripper") == std::string::npos)
      arms.push_back(static_cast<int>(i));
  ASSERT_EQ(arms.size(), 14u);
  int armMotions = 0, baseMotions = 0;
  for (std::size_t k = 1; k < pr2.rows.size(); ++k) {
    auto moved = [&](const std::vector<int>& cols) {
      double d = 0.0;
      for (int c : cols) d += std::abs(pr2.rows[k][static_cast<std::size_t>(c)] - pr2.rows[k - 1][static_cast<std::size_t>(c)]);
      return d > 1e-9;
    };
    const bool b = moved(base), a = moved(arms);
    EXPECT_FALSE(a && b) << "keyframe " << k << " moves the base and an arm";
    armMotions += a;
    baseMotions += b;
  }
  EXPECT_GE(armMotions, 8);  // two takes and two leaves, each down and up at least
  EXPECT_GE(baseMotions, 2);
}

}  // namespace
}  // namespace asymov
