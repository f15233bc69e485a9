// asymov solve on examples/panda-stack end to end: the Panda builds the tower a, b, c where c
// starts on a, so c must be taken off first. The plan is valid for validate-plan, every block
// ends where the goal wants it (the last placements of the plan: b on a, c on b), and the fine
// check of the trajectories finds them free.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "support/generated_example.hpp"
#include "support/run_program.hpp"
#include "support/temp_dir.hpp"

namespace asymov {
namespace {

using testing::readFile;
using testing::runAsymov;
using testing::tempDir;

const std::string kExample = std::string(ASYMOV_SOURCE_DIR) + "/examples/panda-stack/";

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

TEST(PandaStack, BuildsTheTowerWithAValidPlan) {
  const int seed = 2;
  const std::string dir = tempDir() + "/panda-stack";
  auto r = runAsymov(
      {"solve", kExample + "problem.links.yaml", "--seed", std::to_string(seed), "--time-limit", "60", "--out", dir, "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.output();
  auto v = runAsymov({"validate-plan", kExample + "domain.pddl", kExample + "problem.pddl", dir + "/plan.txt"});
  EXPECT_EQ(v.exitCode, 0) << v.output();
  EXPECT_TRUE(has(v.out, "plan valid")) << v.out;
  const std::string plan = readFile(dir + "/plan.txt");
  // The generated domain is the stacking one (c starts on a: it is taken by pick-from).
  EXPECT_TRUE(has(readFile(kExample + "domain.pddl"), "(define (domain asymov-stack)"));
  // c rests on a at first: a cannot be taken before c has been.
  const auto firstPickC = plan.find("(pick-from panda block-c");
  const auto firstPickA = plan.find(" panda block-a ");
  ASSERT_NE(firstPickC, std::string::npos) << plan;
  ASSERT_NE(firstPickA, std::string::npos) << plan;
  EXPECT_LT(firstPickC, firstPickA) << plan;
  // The last place of b puts it on a, the last of c on b.
  const auto lastB = plan.rfind("(place-on panda block-b panda-with-block-b panda-with-block-b-put panda-at-block-b "
                                "block-b-goal block-a)");
  const auto lastC = plan.rfind("(place-on panda block-c panda-with-block-c panda-with-block-c-put panda-at-block-c "
                                "block-c-goal block-b)");
  ASSERT_NE(lastB, std::string::npos) << plan;
  ASSERT_NE(lastC, std::string::npos) << plan;
  EXPECT_GT(lastC, lastB) << plan;
  EXPECT_EQ(plan.find("block-b", plan.find('\n', lastC)), std::string::npos) << "b moved after c was put on it:\n"
                                                                          << plan;
  const std::string result = readFile(dir + "/result.json");
  EXPECT_TRUE(std::regex_search(result, std::regex("\"fine_check\": \\{\\s*\"ok\": true"))) << dir;
  EXPECT_TRUE(std::regex_search(result, std::regex("\"collisions\": \\[\\]"))) << dir;
  // Same seed, same plan and trajectories.
  const std::string again = tempDir() + "/panda-stack-again";
  auto r2 = runAsymov(
      {"solve", kExample + "problem.links.yaml", "--seed", std::to_string(seed), "--time-limit", "60", "--out", again, "-q"});
  ASSERT_EQ(r2.exitCode, 0) << r2.output();
  EXPECT_EQ(readFile(again + "/plan.txt"), plan);
  EXPECT_EQ(readFile(again + "/trajectory-panda.csv"), readFile(dir + "/trajectory-panda.csv"));
}

// The committed files are what `asymov generate meta.yaml` writes.
TEST(PandaStack, GeneratedFilesAreUpToDate) { testing::expectGeneratedFilesUpToDate(kExample, "panda-stack-generate"); }

}  // namespace
}  // namespace asymov
