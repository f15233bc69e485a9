#include "motion/cartesian_path.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "io/world_loader.hpp"
#include "motion/grasp_sampler.hpp"
#include "motion/robot_adapter.hpp"

namespace asymov::motion {
namespace {

// The Panda of examples/panda-table holding the block from above (grasp `top`) where it starts.
struct PandaAtTheBlock {
  PandaAtTheBlock() {
    world = io::loadWorld(std::string(ASYMOV_SOURCE_DIR) + "/examples/panda-table/world.yaml");
    panda = *world->findRobot("panda");
    block = *world->findRobot("block");
    space = robotSpace(*world, geometry::ComposedRobot(panda));
    const geometry::Robot& b = world->robot(block);
    const Eigen::Isometry3d pose = b.linkPoses(world->initialConfiguration(
        block))[static_cast<std::size_t>(b.joints()[static_cast<std::size_t>(b.baseJoint())].child)];
    GraspPlacementSampler sampler(world, panda, block, space);
    Rng rng(5);
    for (int k = 0; k < 20 && !grasp; ++k) grasp = sampler.configFor(pose, 0, rng);
    frame = *world->graspFrame(panda, block, 0);
  }
  std::shared_ptr<const geometry::World> world;
  geometry::RobotId panda, block;
  std::shared_ptr<const ConfigurationSpace> space;
  std::optional<Config> grasp;
  int frame = -1;
};

// The gripper backs off 8 cm straight up from the grasp: it ends 8 cm above, same orientation,
// and at points 0.5 mm of the line apart along every C-space segment between waypoints it stays
// within the bounds (1 mm, 0.005 rad) of the line; only the arm's joints move.
TEST(CartesianPath, ThePandasGripperBacksOffAlongAStraightLine) {
  const PandaAtTheBlock p;
  ASSERT_TRUE(p.grasp) << "no IK solution for the grasp";
  const FrameKinematics kinematics(p.world->robot(p.panda), p.frame);
  const Pose start = kinematics.forward(*p.grasp);
  // The grasp's approach, [0, 0, -1] in the gripper frame (whose z points down): up in the world.
  const Eigen::Vector3d direction = start.linear() * Eigen::Vector3d(0, 0, -1);
  ASSERT_GT(direction.z(), 0.999);
  const Eigen::Vector3d displacement = 0.08 * direction;
  const StraightLineOptions options;
  const StraightLine line = followStraightLine(kinematics, *p.space, *p.grasp, displacement, options);
  ASSERT_TRUE(line.ok()) << line.failure;
  ASSERT_GE(line.waypoints.size(), 2u);
  EXPECT_EQ(line.waypoints.front(), *p.grasp);
  const Pose end = kinematics.forward(line.waypoints.back());
  EXPECT_LT((end.translation() - (start.translation() + displacement)).norm(), 2e-4);
  EXPECT_LT(Eigen::AngleAxisd(end.linear() * start.linear().transpose()).angle(), 2e-3);
  const std::vector<bool> moving = p.world->movingVariables(p.panda);
  double worst = 0.0, worstAngle = 0.0;
  for (std::size_t k = 1; k < line.waypoints.size(); ++k) {
    const Config& a = line.waypoints[k - 1];
    const Config& b = line.waypoints[k];
    for (int i = 0; i < a.size(); ++i)
      if (!moving[static_cast<std::size_t>(i)]) {
        EXPECT_EQ(a[i], b[i]) << p.space->coordinateName(i);
      }
    EXPECT_TRUE(p.space->satisfiesBounds(b));
    const double length = (kinematics.forward(b).translation() - kinematics.forward(a).translation()).norm();
    const int points = std::max(2, static_cast<int>(length / 0.0005));
    for (int s = 0; s <= points; ++s) {
      const LineDeviation d = deviationFromLine(kinematics, p.space->interpolate(a, b, static_cast<double>(s) / points),
                                                start.translation(), direction, start.linear());
      worst = std::max(worst, d.distance);
      worstAngle = std::max(worstAngle, d.angle);
    }
  }
  EXPECT_LE(worst, options.maxDeviation + 1e-4);
  EXPECT_LE(worstAngle, options.maxAngleDeviation + 1e-4);
  EXPECT_LE(line.deviation, options.maxDeviation);
  std::cout << "[          ] " << line.waypoints.size() << " waypoints, deviation " << worst * 1000 << " mm, "
            << worstAngle << " rad\n";
  // A much tighter bound needs more waypoints, a line out of reach (3 m up) fails with a reason.
  StraightLineOptions tight = options;
  tight.maxDeviation = 1e-5;
  tight.maxAngleDeviation = 1e-4;
  const StraightLine fine = followStraightLine(kinematics, *p.space, *p.grasp, displacement, tight);
  if (fine.ok()) {
    EXPECT_GT(fine.waypoints.size(), line.waypoints.size());
  } else {
    EXPECT_NE(fine.failure.find("leaves the line"), std::string::npos) << fine.failure;
  }
  const StraightLine far = followStraightLine(kinematics, *p.space, *p.grasp, 3.0 * direction, options);
  EXPECT_FALSE(far.ok());
  EXPECT_TRUE(far.waypoints.empty());
  EXPECT_NE(far.failure.find("inverse kinematics does not follow the line at"), std::string::npos) << far.failure;
}

// A step whose IK stops short of its own tolerance is kept when it is within half the line's
// bounds (near the edge of an arm's reach the solver creeps): with a tolerance no DLS step
// reaches in two iterations the line is still followed, and within its bounds; with bounds
// tighter than what two iterations leave it is not.
TEST(CartesianPath, AStepShortOfTheIkToleranceButOnTheLineIsKept) {
  const PandaAtTheBlock p;
  ASSERT_TRUE(p.grasp) << "no IK solution for the grasp";
  const FrameKinematics kinematics(p.world->robot(p.panda), p.frame);
  const Eigen::Vector3d displacement = 0.08 * (kinematics.forward(*p.grasp).linear() * Eigen::Vector3d(0, 0, -1));
  StraightLineOptions creeping;
  creeping.ik.positionTolerance = 1e-12;
  creeping.ik.orientationTolerance = 1e-12;
  creeping.ik.maxIterations = 2;
  const StraightLine line = followStraightLine(kinematics, *p.space, *p.grasp, displacement, creeping);
  ASSERT_TRUE(line.ok()) << line.failure;
  EXPECT_LE(line.deviation, creeping.maxDeviation);
  EXPECT_LE(line.angleDeviation, creeping.maxAngleDeviation);
  StraightLineOptions tight = creeping;
  tight.maxDeviation = 1e-13;
  tight.maxAngleDeviation = 1e-13;
  const StraightLine refused = followStraightLine(kinematics, *p.space, *p.grasp, displacement, tight);
  EXPECT_FALSE(refused.ok());
  EXPECT_NE(refused.failure.find("inverse kinematics does not follow the line"), std::string::npos) << refused.failure;
}

// A grasp configuration from a seed (GraspPlacementSampler::configFor's `seed`, the hybrid
// planner's graspSeeds): for the block 2 cm away, DLS from the grasp found where it starts ends
// near that grasp in the joints, holds the block there, and draws nothing from the generator.
TEST(CartesianPath, AGraspFromASeedStaysOnItsBranch) {
  const PandaAtTheBlock p;
  ASSERT_TRUE(p.grasp) << "no IK solution for the grasp";
  GraspPlacementSampler sampler(p.world, p.panda, p.block, p.space);
  const geometry::Robot& b = p.world->robot(p.block);
  const Eigen::Isometry3d start = b.linkPoses(p.world->initialConfiguration(
      p.block))[static_cast<std::size_t>(b.joints()[static_cast<std::size_t>(b.baseJoint())].child)];
  const Eigen::Isometry3d moved = Eigen::Translation3d(0.02, 0.0, 0.0) * start;
  Rng one(1), two(2);
  const std::optional<Config> a = sampler.configFor(moved, 0, one, &*p.grasp);
  const std::optional<Config> c = sampler.configFor(moved, 0, two, &*p.grasp);
  ASSERT_TRUE(a && c);
  EXPECT_EQ(*a, *c);
  EXPECT_LT(p.space->distance(*a, *p.grasp), 0.2);
  const FrameKinematics kinematics(p.world->robot(p.panda), p.frame);
  const Pose held = kinematics.forward(*a) * p.world->grasps(p.block)[0].frameToObject;
  EXPECT_LT((held.translation() - moved.translation()).norm(), 1e-3);
}

TEST(CartesianPath, RejectsBadArguments) {
  const PandaAtTheBlock p;
  ASSERT_TRUE(p.grasp);
  const FrameKinematics kinematics(p.world->robot(p.panda), p.frame);
  StraightLineOptions zero;
  zero.step = 0.0;
  EXPECT_THROW(followStraightLine(kinematics, *p.space, *p.grasp, Eigen::Vector3d::UnitZ() * 0.01, zero),
               std::invalid_argument);
  EXPECT_THROW(followStraightLine(kinematics, *p.space, Config::Zero(3), Eigen::Vector3d::UnitZ() * 0.01),
               std::invalid_argument);
  // No displacement: the start alone.
  const StraightLine none = followStraightLine(kinematics, *p.space, *p.grasp, Eigen::Vector3d::Zero());
  ASSERT_TRUE(none.ok());
  ASSERT_EQ(none.waypoints.size(), 1u);
}

}  // namespace
}  // namespace asymov::motion
