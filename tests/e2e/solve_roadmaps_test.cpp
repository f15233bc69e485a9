// asymov solve --roadmaps and asymov bench --roadmaps, end to end (docs/roadmaps-format.md): a
// missing file is written, a second run starts from it and its plan passes validate-plan and
// the fine check, bench reads it without writing it, and a file of another world (exit 16), of
// another version (exit 4) or broken (exit 3) is refused, naming the file and leaving it as it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/run_program.hpp"
#include "support/temp_dir.hpp"

namespace asymov {
namespace {

using testing::readFile;
using testing::runAsymov;

const std::string kForklifts = std::string(ASYMOV_SOURCE_DIR) + "/examples/forklifts/";

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

testing::ProgramResult solve(const std::string& problem, const std::string& roadmaps, int seed,
                             const std::string& out = "") {
  std::vector<std::string> args{"solve", kForklifts + problem, "--seed", std::to_string(seed), "--roadmaps", roadmaps};
  if (!out.empty()) args.insert(args.end(), {"--out", out});
  return runAsymov(args);
}

TEST(SolveRoadmaps, AMissingFileIsWrittenAndTheNextRunStartsFromIt) {
  testing::TempDir dir;
  const std::string file = (dir.path() / "forklifts.roadmaps.json").string();
  const auto first = solve("problem1.links.yaml", file, 1);
  ASSERT_EQ(first.exitCode, 0) << first.output();
  EXPECT_TRUE(has(first.out, "kept roadmaps: " + file + " does not exist yet: starting empty")) << first.out;
  EXPECT_TRUE(has(first.out, "kept roadmaps: wrote " + file + " (8 roadmaps: ")) << first.out;
  const auto size = std::filesystem::file_size(file);

  const std::string out = (dir.path() / "out").string();
  const auto second = solve("problem1.links.yaml", file, 3, out);
  ASSERT_EQ(second.exitCode, 0) << second.output();
  EXPECT_TRUE(has(second.out, "kept roadmaps: read " + file)) << second.out;
  EXPECT_TRUE(has(second.out, "every motion certified free of the static world")) << second.out;
  EXPECT_TRUE(has(second.out, "fine check collision-free")) << second.out;
  const auto valid =
      runAsymov({"validate-plan", kForklifts + "domain.pddl", kForklifts + "problem1.pddl", out + "/plan.txt"});
  EXPECT_EQ(valid.exitCode, 0) << valid.output();
  EXPECT_GE(std::filesystem::file_size(file), size);  // grown, or as it was: never less

  // bench starts every run from the file as it is and never writes it.
  const std::string before = readFile(file);
  const auto bench = runAsymov({"bench", kForklifts + "problem1.links.yaml", "--runs", "2", "--configs",
                                "hybrid-learning", "--roadmaps", file, "-q"});
  ASSERT_EQ(bench.exitCode, 0) << bench.output();
  EXPECT_TRUE(has(bench.out, "every run starts from the roadmaps of " + file)) << bench.out;
  EXPECT_TRUE(has(bench.out, "| hybrid-learning | 2/2 (100%) |")) << bench.out;
  EXPECT_EQ(readFile(file), before);
}

TEST(SolveRoadmaps, AFileOfAnotherWorldIsRefusedAndLeftAsItWas) {
  testing::TempDir dir;
  const std::string file = (dir.path() / "forklifts.roadmaps.json").string();
  ASSERT_EQ(solve("problem1.links.yaml", file, 1).exitCode, 0);
  const std::string before = readFile(file);
  // The window walled up: another static world.
  const auto r = solve("problem1-window-closed.links.yaml", file, 1);
  EXPECT_EQ(r.exitCode, 16) << r.output();
  EXPECT_TRUE(has(r.err, file + ": error: these roadmaps were learnt in another world")) << r.err;
  EXPECT_TRUE(has(r.err, "the static world differs")) << r.err;
  EXPECT_EQ(readFile(file), before);
  const auto bench =
      runAsymov({"bench", kForklifts + "problem1-window-closed.links.yaml", "--runs", "1", "--roadmaps", file});
  EXPECT_EQ(bench.exitCode, 16) << bench.output();
  // A coarser resolution changes what the kept verdicts mean.
  const auto coarse = runAsymov(
      {"solve", kForklifts + "problem1.links.yaml", "--roadmaps", file, "--resolution", "0.05", "--time-limit", "1"});
  EXPECT_EQ(coarse.exitCode, 16) << coarse.output();
  EXPECT_TRUE(has(coarse.err, "--resolution")) << coarse.err;
}

TEST(SolveRoadmaps, ABrokenFileOrAnotherVersionIsAClearError) {
  testing::TempDir dir;
  const auto broken = dir.write("broken.json", "{\"asymov_roadmaps\": 1, \"world\": \"forklifts\", \"roadm");
  auto r = solve("problem1.links.yaml", broken.string(), 1);
  EXPECT_EQ(r.exitCode, 3) << r.output();
  EXPECT_TRUE(has(r.err, broken.string() + ":1:")) << r.err;  // the place where the JSON stops
  const auto later = dir.write("later.json", "{\"asymov_roadmaps\": 7}");
  r = solve("problem1.links.yaml", later.string(), 1);
  EXPECT_EQ(r.exitCode, 4) << r.output();
  EXPECT_TRUE(has(r.err, "roadmaps format version 7; this asymov reads version 1 only")) << r.err;
  // bench reads the file and never writes it: a missing one is an error.
  r = runAsymov({"bench", kForklifts + "problem1.links.yaml", "--roadmaps", (dir.path() / "none.json").string()});
  EXPECT_EQ(r.exitCode, 3) << r.output();
  EXPECT_TRUE(has(r.err, "no such roadmaps file")) << r.err;
}

}  // namespace
}  // namespace asymov
