// The test runner of the program (support/run_program.hpp): arguments as they are, both streams,
// the working directory and the timeout.
#include "support/run_program.hpp"

#include <gtest/gtest.h>

#include <string>

#include "support/temp_dir.hpp"

namespace asymov::testing {
namespace {

const std::string kArm = std::string(ASYMOV_SOURCE_DIR) + "/examples/worlds/arm.yaml";

TEST(RunProgram, SeparatesTheStreamsAndKeepsTheExitCode) {
  const ProgramResult ok = runAsymov({"check", kArm});
  EXPECT_EQ(ok.exitCode, 0) << ok.output();
  EXPECT_FALSE(ok.timedOut);
  EXPECT_NE(ok.out.find("object bottle"), std::string::npos) << ok.output();
  EXPECT_EQ(ok.err, "");
  const ProgramResult usage = runAsymov({"no-such-command"});
  EXPECT_EQ(usage.exitCode, 2);
  EXPECT_NE(usage.err, "");
  EXPECT_EQ(usage.output(), usage.out + usage.err);
}

TEST(RunProgram, PassesAnArgumentWithSpacesAndQuotesAsOne) {
  const ProgramResult r = runAsymov({"check", "no such 'world'.yaml"});
  EXPECT_EQ(r.exitCode, 3) << r.output();
  EXPECT_NE(r.err.find("no such 'world'.yaml: error: file not found"), std::string::npos) << r.err;
}

TEST(RunProgram, RunsInTheWorkingDirectoryGiven) {
  const TempDir dir;
  writeFile(dir.path() / "here.yaml", readFile(kArm));
  EXPECT_EQ(runAsymov({"check", "here.yaml"}, {.workingDir = dir.path()}).exitCode, 0);
  EXPECT_EQ(runAsymov({"check", "here.yaml"}).exitCode, 3);  // not in the test's own directory
}

TEST(RunProgram, KillsTheProgramAfterItsTimeout) {
  // Without a time limit of its own, the search on an unreachable goal runs until it is stopped.
  const std::string problem = std::string(ASYMOV_SOURCE_DIR) + "/examples/forklifts/problem1-unreachable.links.yaml";
  const ProgramResult r = runAsymov({"solve", problem, "--time-limit", "600", "-q"}, {.timeoutSeconds = 0.5});
  EXPECT_TRUE(r.timedOut);
  EXPECT_EQ(r.exitCode, 128 + 9);  // SIGKILL
}

}  // namespace
}  // namespace asymov::testing
