#include "geometry/world.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "geometry/pose.hpp"
#include "test_worlds.hpp"

namespace asymov::geometry {
namespace {

using testing::box;
using testing::entry;

WorldDescription sample() {
  WorldDescription d = testing::emptyWorld();
  d.statics.push_back(testing::staticBody("table", {box(1, 1, 0.1, {0, 0, 0.7})}, {2, 0, 0}));
  SupportSurface top;
  top.name = "table/top";
  top.body = BodyId(0);
  top.pose = poseFromXyzRpy(2, 0, 0.75, 0, 0, 0);
  top.size = Eigen::Vector2d(1, 1);
  d.surfaces.push_back(top);
  RobotDescription arm = testing::planarArm("arm", {1, 1});
  d.robots.push_back(entry(arm));
  RobotEntry cup = entry(testing::freeObject("cup", {box(0.1, 0.1, 0.2)}), {2, 0, 0.85, 0, 0, 0});
  cup.grasps.push_back(Grasp{"side", "tip", RobotId(), poseFromXyzRpy(0.05, 0, 0, 0, 0, 0), std::nullopt});
  cup.placements.push_back(Placement{{0}, poseFromXyzRpy(0, 0, 0.1, 0, 0, 0)});
  d.robots.push_back(cup);
  return d;
}

TEST(World, LookupsAndIds) {
  World w(sample());
  EXPECT_EQ(w.robotIds(), std::vector<RobotId>{RobotId(0)});
  EXPECT_EQ(w.objectIds(), std::vector<RobotId>{RobotId(1)});
  EXPECT_EQ(w.findRobot("cup"), RobotId(1));
  EXPECT_FALSE(w.findRobot("nobody"));
  EXPECT_EQ(w.findStatic("table"), BodyId(0));
  EXPECT_EQ(w.findSurface("table/top"), 0);
  EXPECT_TRUE(w.robot(RobotId(1)).isObject());
  auto state = w.initialState();
  ASSERT_EQ(state.configurations.size(), 2u);
  EXPECT_EQ(state.configurations[1], (std::vector<double>{2, 0, 0.85, 0, 0, 0}));
  EXPECT_EQ(w.graspFrame(RobotId(0), RobotId(1), 0), 0);
  EXPECT_THROW(w.graspFrame(RobotId(0), RobotId(1), 1), std::out_of_range);
}

TEST(World, RestingPoseOnASurface) {
  World w(sample());
  const SupportSurface& top = w.surfaces()[0];
  const Placement& p = w.placements(RobotId(1))[0];
  Eigen::Isometry3d pose = restingPose(top, p, 0.2, -0.1, std::numbers::pi / 2);
  EXPECT_TRUE(pose.translation().isApprox(Eigen::Vector3d(2.2, -0.1, 0.85), 1e-12));
  EXPECT_TRUE((pose.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

TEST(World, RejectsInconsistentDescriptions) {
  {
    auto d = sample();
    d.statics[0].name = "arm";
    EXPECT_THROW(World{d}, std::invalid_argument);
  }
  {
    auto d = sample();
    d.robots[1].initial = {2, 0, 100, 0, 0, 0};  // outside the free joint's z limits
    EXPECT_THROW(World{d}, std::invalid_argument);
  }
  {
    auto d = sample();
    d.robots[1].grasps[0].frame = "gripper";
    EXPECT_THROW(World{d}, std::invalid_argument);
  }
  {
    auto d = sample();
    d.robots[1].placements[0].surfaces = {3};
    EXPECT_THROW(World{d}, std::invalid_argument);
  }
  {
    auto d = sample();
    d.robots[0].grasps = d.robots[1].grasps;  // a robot with grasps
    EXPECT_THROW(World{d}, std::invalid_argument);
  }
  {
    auto d = sample();
    d.workspace = Eigen::AlignedBox3d();
    EXPECT_THROW(World{d}, std::invalid_argument);
  }
}

TEST(World, GraspForOneRobotOnly) {
  auto d = sample();
  RobotDescription other = testing::planarArm("other", {1});
  d.robots.push_back(entry(other));
  d.robots[1].grasps[0].robot = RobotId(2);
  World w(d);
  EXPECT_FALSE(w.graspFrame(RobotId(0), RobotId(1), 0));
  EXPECT_EQ(w.graspFrame(RobotId(2), RobotId(1), 0), 0);
}

}  // namespace
}  // namespace asymov::geometry
