// End to end: the `asymov check` program on the bundled examples and on broken worlds.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "temp_dir.hpp"

namespace {

using asymov::testing::TempDir;

struct CommandRun {
  int exitCode = -1;
  std::string output;  // stdout and stderr
};

CommandRun runCheck(const std::string& arguments) {
  std::string command = std::string("'") + ASYMOV_BINARY + "' check " + arguments + " 2>&1";
  CommandRun run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer;
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.output.append(buffer.data(), n);
  int status = ::pclose(pipe);
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

std::string example(const std::string& name) {
  return std::string("'") + ASYMOV_SOURCE_DIR + "/examples/worlds/" + name + "'";
}

TEST(CheckCommand, ExamplesHaveNoInitialCollision) {
  CommandRun forklift = runCheck(example("forklift-room.yaml"));
  EXPECT_EQ(forklift.exitCode, 0) << forklift.output;
  EXPECT_NE(forklift.output.find("world 'forklift-room'"), std::string::npos) << forklift.output;
  EXPECT_NE(forklift.output.find("robot forklift-1: 3 links, 3 joints, 4 configuration values"), std::string::npos)
      << forklift.output;
  EXPECT_NE(forklift.output.find("initial state: no collision"), std::string::npos) << forklift.output;
  CommandRun arm = runCheck(example("arm.yaml"));
  EXPECT_EQ(arm.exitCode, 0) << arm.output;
  EXPECT_NE(arm.output.find("object bottle: free base, 1 shape, 1 grasp, 1 placement"), std::string::npos)
      << arm.output;
  CommandRun quiet = runCheck("--quiet " + example("arm.yaml"));
  EXPECT_EQ(quiet.exitCode, 0);
  EXPECT_EQ(quiet.output, "");
}

TEST(CheckCommand, CollisionsInTheInitialStateExitWith13) {
  TempDir dir;
  auto file = dir.write("collide.yaml", R"(asymov_world: 1
name: crowded
workspace: {min: [-5, -5, 0], max: [5, 5, 3]}
static:
  - name: wall
    shapes: [{name: left, box: {size: [1, 4, 2]}, pose: {xyz: [-1, 0, 1]}}]
models:
  - name: cart
    links: [{name: body, shapes: [{box: {size: [1, 1, 1]}, pose: {xyz: [0, 0, 0.5]}}]}]
    joints: [{name: base, type: planar, parent: world, child: body}]
robots:
  - {name: c1, model: cart, initial: {base: [-0.6, 0, 0]}}
  - {name: c2, model: cart, initial: {base: [0.3, 0, 0]}}
  - {name: c3, model: cart, initial: {base: [3, 3, 0]}}
objects:
  - {name: crate, shapes: [{box: {size: [0.5, 0.5, 0.5]}}], pose: {xyz: [3, 3.5, 0.5]}}
)");
  CommandRun run = runCheck("'" + file.string() + "'");
  EXPECT_EQ(run.exitCode, 13) << run.output;
  EXPECT_NE(run.output.find("initial state: 3 collisions"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("robot vs static: c1/body -- wall:left"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("robot vs robot: c1/body -- c2/body"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("robot vs object: c3/body -- crate"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("c2/body -- wall"), std::string::npos) << run.output;
}

TEST(CheckCommand, InputErrorsExitWith3AndNameTheLine) {
  TempDir dir;
  auto file = dir.write("broken.yaml",
                        "asymov_world: 1\nworkspace: {min: [0, 0, 0], max: [1, 1, 1]}\n"
                        "static:\n  - name: s\n    shapes: [{sphere: {radius: -1}}]\n");
  CommandRun run = runCheck("'" + file.string() + "'");
  EXPECT_EQ(run.exitCode, 3) << run.output;
  EXPECT_NE(run.output.find(file.string() + ":5:"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("sphere radius must be positive, got -1"), std::string::npos) << run.output;
  CommandRun missing = runCheck("'" + (dir.path() / "none.yaml").string() + "'");
  EXPECT_EQ(missing.exitCode, 3) << missing.output;
  EXPECT_NE(missing.output.find("none.yaml: error: file not found"), std::string::npos) << missing.output;
  auto garbage = dir.write("garbage.yaml", "{{{{ ]]] :::\n\x01\x02");
  CommandRun bad = runCheck("'" + garbage.string() + "'");
  EXPECT_EQ(bad.exitCode, 3) << bad.output;
  EXPECT_NE(bad.output.find("garbage.yaml:1:"), std::string::npos) << bad.output;
}

TEST(CheckCommand, UsageErrors) {
  CommandRun run = runCheck("");
  EXPECT_EQ(run.exitCode, 2) << run.output;
}

}  // namespace
