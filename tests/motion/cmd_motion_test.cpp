// End to end: the `asymov motion` subcommand on the bundled example worlds.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/run_program.hpp"

namespace {

using asymov::testing::ProgramResult;

// `asymov motion` with `args`.
ProgramResult motion(std::vector<std::string> args) {
  args.insert(args.begin(), "motion");
  return asymov::testing::runAsymov(args);
}

std::string world(const std::string& name) { return std::string(ASYMOV_SOURCE_DIR) + "/examples/worlds/" + name; }

std::string withoutTimes(const std::string& s) {
  std::string out;
  std::size_t start = 0;
  while (start < s.size()) {
    const std::size_t end = s.find('\n', start);
    const std::string line = s.substr(start, end == std::string::npos ? std::string::npos : end - start + 1);
    if (line.find("solved in") == std::string::npos) out += line;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

TEST(MotionCommand, ForkliftToTheOtherRoomSameSeedSamePath) {
  const std::vector<std::string> args{
      world("forklift-room.yaml"), "--robot", "forklift-1", "--from", "init", "--to", "4,0,3.14,0", "--seed", "3"};
  const ProgramResult a = motion(args), b = motion(args);
  ASSERT_EQ(a.exitCode, 0) << a.output();
  EXPECT_NE(a.output().find("path (base.x base.y base.yaw lift):"), std::string::npos) << a.output();
  EXPECT_NE(a.output().find("-5.0000 0.0000 0.0000 0.0000"), std::string::npos) << a.output();
  EXPECT_NE(a.output().find("4.0000 0.0000 3.1400 0.0000"), std::string::npos) << a.output();
  EXPECT_EQ(withoutTimes(a.output()), withoutTimes(b.output()));
}

TEST(MotionCommand, CarryingTheBoxToTheShelf) {
  const ProgramResult r = motion({world("forklift-room.yaml"), "--robot", "forklift-1", "--holding", "box", "--from",
                                  "-3,-2,0,0.02", "--to", "5.5,-0.5,-1.5708,0.821", "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.output();
  EXPECT_NE(r.output().find("5.5000 -0.5000 -1.5708 0.8210"), std::string::npos) << r.output();
}

TEST(MotionCommand, ArmAvoidsTheBottleWithNamedValues) {
  const ProgramResult r =
      motion({world("arm.yaml"), "--robot", "arm", "--from", "init", "--to", "shoulder=-1.2 elbow=0.5 wrist=-0.3"});
  ASSERT_EQ(r.exitCode, 0) << r.output();
  EXPECT_NE(r.output().find("path (shoulder elbow wrist):"), std::string::npos);
}

TEST(MotionCommand, ErrorsAndCollisionsHaveTheirExitCodes) {
  const std::string arm = world("arm.yaml");
  const ProgramResult unknown = motion({arm, "--robot", "nobody", "--from", "init", "--to", "0,0,0"});
  EXPECT_EQ(unknown.exitCode, 3);
  EXPECT_NE(unknown.output().find("no robot named 'nobody'"), std::string::npos) << unknown.output();
  const ProgramResult size = motion({arm, "--robot", "arm", "--from", "init", "--to", "0,0"});
  EXPECT_EQ(size.exitCode, 3);
  EXPECT_NE(size.output().find("2 values given"), std::string::npos) << size.output();
  const ProgramResult bounds = motion({arm, "--robot", "arm", "--from", "init", "--to", "0,0,9"});
  EXPECT_EQ(bounds.exitCode, 3);
  const ProgramResult collides =
      motion({world("forklift-room.yaml"), "--robot", "forklift-1", "--from", "init", "--to", "5,2,1.57,0"});
  EXPECT_EQ(collides.exitCode, 13);
  EXPECT_NE(collides.output().find("outer-walls:north"), std::string::npos) << collides.output();
  const ProgramResult usage = motion({arm, "--robot", "arm", "--from", "init"});
  EXPECT_EQ(usage.exitCode, 2);
}

TEST(MotionCommand, NoPathWithinTheLimit) {
  // No time to grow the roadmap: start and goal are in different rooms, not directly joined.
  const ProgramResult r = motion({world("forklift-room.yaml"), "--robot", "forklift-1", "--from", "init", "--to",
                                  "4,0,3.14,0", "--time-limit", "0"});
  EXPECT_EQ(r.exitCode, 11) << r.output();
  EXPECT_NE(r.output().find("no path: time limit"), std::string::npos) << r.output();
}

}  // namespace
