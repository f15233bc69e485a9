#include "geometry/composed_robot.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "geometry/pose.hpp"
#include "test_worlds.hpp"

namespace asymov::geometry {
namespace {

using testing::box;
using testing::entry;

World makeWorld() {
  WorldDescription d = testing::emptyWorld();
  d.robots.push_back(entry(testing::planarArm("arm", {1, 1})));
  RobotEntry cup = entry(testing::freeObject("cup", {box(0.1, 0.1, 0.2)}), {2, 0, 0, 0, 0, 0});
  cup.grasps.push_back(Grasp{"side", "tip", RobotId(), poseFromXyzRpy(0.05, 0, 0, 0, 0, 0), std::nullopt});
  d.robots.push_back(cup);
  d.robots.push_back(entry(testing::freeObject("plate", {box(0.3, 0.3, 0.02)}), {0, 2, 0, 0, 0, 0}));
  return World(std::move(d));
}

TEST(ComposedRobot, AloneAndWithLoads) {
  World w = makeWorld();
  ComposedRobot alone(RobotId(0));
  EXPECT_FALSE(alone.composed());
  EXPECT_EQ(alone.describe(w), "arm");
  ComposedRobot holding = alone.withGrasp(w, RobotId(1), 0);
  EXPECT_TRUE(holding.composed());
  EXPECT_TRUE(holding.holds(RobotId(1)));
  EXPECT_TRUE(holding.involves(RobotId(0)));
  EXPECT_FALSE(holding.holds(RobotId(2)));
  EXPECT_EQ(holding.describe(w), "arm+cup");
  EXPECT_FALSE(alone.composed());  // with() returns a new value
  EXPECT_EQ(holding, alone.with(w, "tip", RobotId(1), poseFromXyzRpy(0.05, 0, 0, 0, 0, 0)));
  EXPECT_NE(holding, alone.with(w, "tip", RobotId(1), poseFromXyzRpy(0.06, 0, 0, 0, 0, 0)));
  ComposedRobot both = holding.with(w, 0, RobotId(2), Eigen::Isometry3d::Identity());
  EXPECT_EQ(both.attachments().size(), 2u);
  EXPECT_EQ(both.describe(w), "arm+cup+plate");
}

TEST(ComposedRobot, LoadPoseFollowsTheFrame) {
  World w = makeWorld();
  ComposedRobot holding = ComposedRobot(RobotId(0)).withGrasp(w, RobotId(1), 0);
  std::vector<double> q{std::numbers::pi / 2, 0};
  auto poses = w.robot(RobotId(0)).linkPoses(q);
  // The arm points along y; the tip is at (0, 2), the cup 0.05 further.
  EXPECT_TRUE(holding.loadPose(w, 0, poses).translation().isApprox(Eigen::Vector3d(0, 2.05, 0), 1e-12));
}

TEST(ComposedRobot, RejectsBadCompositions) {
  World w = makeWorld();
  ComposedRobot alone(RobotId(0));
  EXPECT_THROW(alone.with(w, "claw", RobotId(1), Eigen::Isometry3d::Identity()), std::invalid_argument);
  EXPECT_THROW(alone.with(w, 3, RobotId(1), Eigen::Isometry3d::Identity()), std::invalid_argument);
  EXPECT_THROW(alone.with(w, 0, RobotId(0), Eigen::Isometry3d::Identity()), std::invalid_argument);
  EXPECT_THROW(alone.with(w, 0, RobotId(9), Eigen::Isometry3d::Identity()), std::invalid_argument);
  ComposedRobot holding = alone.withGrasp(w, RobotId(1), 0);
  EXPECT_THROW(holding.withGrasp(w, RobotId(1), 0), std::invalid_argument);
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad.translation().x() = std::nan("");
  EXPECT_THROW(alone.with(w, 0, RobotId(2), bad), std::invalid_argument);
  EXPECT_THROW(ComposedRobot().with(w, 0, RobotId(2), Eigen::Isometry3d::Identity()), std::invalid_argument);
}

}  // namespace
}  // namespace asymov::geometry
