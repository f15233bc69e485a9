// End to end: the `asymov check` program on the bundled examples and on broken worlds.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/run_program.hpp"
#include "support/temp_dir.hpp"

namespace {

using asymov::testing::TempDir;

using asymov::testing::ProgramResult;

// `asymov check` with `args`.
ProgramResult runCheck(std::vector<std::string> args) {
  args.insert(args.begin(), "check");
  return asymov::testing::runAsymov(args);
}

std::string example(const std::string& name) { return std::string(ASYMOV_SOURCE_DIR) + "/examples/worlds/" + name; }

TEST(CheckCommand, ExamplesHaveNoInitialCollision) {
  ProgramResult forklift = runCheck({example("forklift-room.yaml")});
  EXPECT_EQ(forklift.exitCode, 0) << forklift.output();
  EXPECT_NE(forklift.output().find("world 'forklift-room'"), std::string::npos) << forklift.output();
  EXPECT_NE(forklift.output().find("robot forklift-1: 3 links, 3 joints, 4 configuration values"), std::string::npos)
      << forklift.output();
  EXPECT_NE(forklift.output().find("initial state: no collision"), std::string::npos) << forklift.output();
  ProgramResult arm = runCheck({example("arm.yaml")});
  EXPECT_EQ(arm.exitCode, 0) << arm.output();
  EXPECT_NE(arm.output().find("object bottle: free base, 1 shape, 1 grasp, 1 placement"), std::string::npos)
      << arm.output();
  ProgramResult quiet = runCheck({"--quiet", example("arm.yaml")});
  EXPECT_EQ(quiet.exitCode, 0);
  EXPECT_EQ(quiet.output(), "");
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
  ProgramResult run = runCheck({file.string()});
  EXPECT_EQ(run.exitCode, 13) << run.output();
  EXPECT_NE(run.output().find("initial state: 3 collisions"), std::string::npos) << run.output();
  EXPECT_NE(run.output().find("robot vs static: c1/body -- wall:left"), std::string::npos) << run.output();
  EXPECT_NE(run.output().find("robot vs robot: c1/body -- c2/body"), std::string::npos) << run.output();
  EXPECT_NE(run.output().find("robot vs object: c3/body -- crate"), std::string::npos) << run.output();
  EXPECT_EQ(run.output().find("c2/body -- wall"), std::string::npos) << run.output();
}

TEST(CheckCommand, InputErrorsExitWith3AndNameTheLine) {
  TempDir dir;
  auto file = dir.write("broken.yaml",
                        "asymov_world: 1\nworkspace: {min: [0, 0, 0], max: [1, 1, 1]}\n"
                        "static:\n  - name: s\n    shapes: [{sphere: {radius: -1}}]\n");
  ProgramResult run = runCheck({file.string()});
  EXPECT_EQ(run.exitCode, 3) << run.output();
  EXPECT_NE(run.output().find(file.string() + ":5:"), std::string::npos) << run.output();
  EXPECT_NE(run.output().find("sphere radius must be positive, got -1"), std::string::npos) << run.output();
  ProgramResult missing = runCheck({(dir.path() / "none.yaml").string()});
  EXPECT_EQ(missing.exitCode, 3) << missing.output();
  EXPECT_NE(missing.output().find("none.yaml: error: file not found"), std::string::npos) << missing.output();
  auto garbage = dir.write("garbage.yaml", "{{{{ ]]] :::\n\x01\x02");
  ProgramResult bad = runCheck({garbage.string()});
  EXPECT_EQ(bad.exitCode, 3) << bad.output();
  EXPECT_NE(bad.output().find("garbage.yaml:1:"), std::string::npos) << bad.output();
}

TEST(CheckCommand, UsageErrors) {
  ProgramResult run = runCheck({});
  EXPECT_EQ(run.exitCode, 2) << run.output();
}

}  // namespace
