// End to end: `asymov generate META.yaml` writes the domain, problem and links file of a basic
// problem, `asymov solve` accepts what it wrote, and bad input gives exit code 3 and the place.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/run_program.hpp"
#include "support/temp_dir.hpp"

namespace asymov {
namespace {

using testing::ProgramResult;
using testing::readFile;
using testing::runAsymov;
using testing::TempDir;

const std::string kForklifts = std::string(ASYMOV_SOURCE_DIR) + "/examples/forklifts/";

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

// The bundled problem 1's meta-description, the world named by its absolute path and the
// outputs in `out/` beside the meta file.
std::string problemOneMeta() {
  return "asymov_meta: 1\nname: forklifts-problem1\nworld: " + kForklifts +
         "world.yaml\n"
         "domain: out/domain.pddl\nproblem: out/problem1.pddl\nlinks: out/problem1.links.yaml\n"
         "robots: [forklift-1, forklift-2]\n"
         "objects:\n"
         "  - name: flat-box\n"
         "    goal: {region: {min: [-4.6, -3.0], max: [-3.4, -2.0]}, on: floor}\n"
         "    placements:\n"
         "      - {name: flat-box-on-sill, at: {on: window-sill/top}}\n"
         "  - name: big-box\n";
}

// The text after the first line (a comment naming the meta file the text came from).
std::string withoutFirstLine(const std::string& text) { return text.substr(text.find('\n') + 1); }

TEST(GenerateCommand, WritesTheThreeFilesThatSolveThenAccepts) {
  const TempDir dir;
  const std::string meta = dir.write("meta.yaml", problemOneMeta()).string();
  const ProgramResult r = runAsymov({"generate", meta});
  ASSERT_EQ(r.exitCode, 0) << r.output();
  const std::filesystem::path out = dir.path() / "out";
  for (const char* name : {"domain.pddl", "problem1.pddl", "problem1.links.yaml"})
    EXPECT_TRUE(has(r.out, "wrote " + (out / name).string() + "\n")) << r.out;
  // The same meta-description as the bundled problem 1 gives the same domain and problem.
  EXPECT_EQ(readFile(out / "domain.pddl"), readFile(kForklifts + "domain.pddl"));
  EXPECT_EQ(withoutFirstLine(readFile(out / "problem1.pddl")),
            withoutFirstLine(readFile(kForklifts + "problem1.pddl")));
  EXPECT_TRUE(has(readFile(out / "problem1.links.yaml"), "flat-box-on-sill")) << readFile(out / "problem1.links.yaml");

  const ProgramResult solved = runAsymov({"solve", (out / "problem1.links.yaml").string(), "--seed", "1",
                                          "--time-limit", "60", "--out", (dir.path() / "result").string(), "-q"});
  ASSERT_EQ(solved.exitCode, 0) << solved.output();
  EXPECT_TRUE(has(solved.out, "status: solved")) << solved.out;
  const ProgramResult valid = runAsymov({"validate-plan", (out / "domain.pddl").string(),
                                         (out / "problem1.pddl").string(), (dir.path() / "result/plan.txt").string()});
  EXPECT_EQ(valid.exitCode, 0) << valid.output();
  EXPECT_TRUE(has(valid.out, "plan valid")) << valid.out;
}

TEST(GenerateCommand, DryRunChecksAndWritesNothing) {
  const TempDir dir;
  const std::string meta = dir.write("meta.yaml", problemOneMeta()).string();
  const ProgramResult r = runAsymov({"generate", "--dry-run", meta});
  ASSERT_EQ(r.exitCode, 0) << r.output();
  EXPECT_TRUE(has(r.out, "would write " + (dir.path() / "out" / "problem1.links.yaml").string())) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out"));
}

TEST(GenerateCommand, AMalformedMetaDescriptionExitsWith3AndSaysWhere) {
  const TempDir dir;
  // A YAML syntax error: the flow sequence of line 3 is never closed, which shows where the input ends.
  const std::string syntax = dir.write("syntax.yaml", "asymov_meta: 1\nname: x\nworld: [unclosed\n").string();
  const ProgramResult bad = runAsymov({"generate", syntax});
  EXPECT_EQ(bad.exitCode, 3) << bad.output();
  EXPECT_TRUE(has(bad.err, syntax + ":4:1: error: YAML syntax")) << bad.err;
  // A robot the world does not have: the line and column of the name.
  std::string text = problemOneMeta();
  text.replace(text.find("forklift-2]"), 10, "nobody");
  const std::string unknown = dir.write("unknown.yaml", text).string();
  const ProgramResult robot = runAsymov({"generate", unknown});
  EXPECT_EQ(robot.exitCode, 3) << robot.output();
  EXPECT_TRUE(has(robot.err, unknown + ":7:22: error: ")) << robot.err;
  EXPECT_TRUE(has(robot.err, "has no robot named 'nobody'")) << robot.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out"));  // nothing written
}

TEST(GenerateCommand, AMissingOrUnwritableFileExitsWith3) {
  const TempDir dir;
  const std::string none = (dir.path() / "none.yaml").string();
  const ProgramResult missing = runAsymov({"generate", none});
  EXPECT_EQ(missing.exitCode, 3) << missing.output();
  EXPECT_TRUE(has(missing.err, none + ": error: file not found")) << missing.err;
  // An output below a plain file cannot be written.
  dir.write("out", "a file, not a folder\n");
  const std::string meta = dir.write("meta.yaml", problemOneMeta()).string();
  const ProgramResult blocked = runAsymov({"generate", meta});
  EXPECT_EQ(blocked.exitCode, 3) << blocked.output();
  EXPECT_TRUE(has(blocked.err, (dir.path() / "out" / "domain.pddl").string() + ": error: cannot create its folder"))
      << blocked.err;
}

TEST(GenerateCommand, HelpAndUsage) {
  const ProgramResult help = runAsymov({"generate", "--help"});
  EXPECT_EQ(help.exitCode, 0) << help.output();
  EXPECT_TRUE(has(help.out, "meta-description")) << help.out;
  EXPECT_TRUE(has(help.out, "--dry-run")) << help.out;
  const ProgramResult none = runAsymov({"generate"});
  EXPECT_EQ(none.exitCode, 2) << none.output();
  const ProgramResult two = runAsymov({"generate", "a.yaml", "b.yaml"});
  EXPECT_EQ(two.exitCode, 2) << two.output();
}

}  // namespace
}  // namespace asymov
