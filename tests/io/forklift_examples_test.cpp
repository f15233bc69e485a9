// Geometric sanity of the forklift examples (examples/forklifts): the facts the problems rely
// on, checked with the collision layer on deterministic grids and straight-line sweeps.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "geometry/collision.hpp"
#include "geometry/composed_robot.hpp"
#include "io/links.hpp"
#include "io/links_loader.hpp"
#include "io/world_loader.hpp"

namespace asymov::io {
namespace {

using namespace asymov::geometry;
constexpr double kPi = std::numbers::pi;

std::string example(const std::string& name) { return std::string(ASYMOV_SOURCE_DIR) + "/examples/forklifts/" + name; }

class ForkliftExamples : public ::testing::Test {
 protected:
  void SetUp() override {
    world_ = loadWorld(example("world.yaml"));
    checker_ = std::make_unique<CollisionChecker>(world_);
    f1_ = *world_->findRobot("forklift-1");
    f2_ = *world_->findRobot("forklift-2");
    flat_ = *world_->findRobot("flat-box");
    big_ = *world_->findRobot("big-box");
  }
  int grasp(const std::string& name) const {
    auto g = world_->grasps(flat_);
    for (int i = 0; i < static_cast<int>(g.size()); ++i)
      if (g[static_cast<std::size_t>(i)].name == name) return i;
    ADD_FAILURE() << "no grasp " << name;
    return 0;
  }
  // Does a straight line (base x from x0 to x1 at y, yaw, lift) stay free, 1 cm steps?
  bool sweepFree(const ComposedRobot& robot, double x0, double x1, double y, double yaw, double lift,
                 const ObstacleSet* obstacles) {
    int steps = static_cast<int>(std::ceil(std::abs(x1 - x0) / 0.01));
    for (int i = 0; i <= steps; ++i) {
      std::vector<double> q{x0 + (x1 - x0) * i / steps, y, yaw, lift};
      bool hit = obstacles ? checker_->inCollision(robot, q, *obstacles) : checker_->inCollision(robot, q);
      if (hit) return false;
    }
    return true;
  }
  std::shared_ptr<const World> world_;
  std::unique_ptr<CollisionChecker> checker_;
  RobotId f1_, f2_, flat_, big_;
};

TEST_F(ForkliftExamples, BasePlanarReadsTheBaseLinkPose) {
  // x, y and heading of the base link: the same as the full forward kinematics gives, for the
  // forklift (planar base, lift below) and for the flat-box (free base).
  for (RobotId id : {f1_, flat_}) {
    const Robot& robot = world_->robot(id);
    std::vector<double> q = robot.neutralConfiguration();
    for (int trial = 0; trial < 50; ++trial) {
      for (std::size_t i = 0; i < q.size(); ++i) {
        const auto& v = robot.variables()[i];
        const double lo = v.kind == VariableKind::kWrappingAngle ? -kPi : v.lower;
        const double hi = v.kind == VariableKind::kWrappingAngle ? kPi : v.upper;
        q[i] = lo + (hi - lo) * ((trial * 37 + static_cast<int>(i) * 11) % 101) / 100.0;
      }
      if (robot.isObject()) q[3] = q[4] = 0.0;  // upright: the heading is the yaw
      const auto poses = robot.linkPoses(q);
      const Eigen::Isometry3d& base =
          poses[static_cast<std::size_t>(robot.joints()[static_cast<std::size_t>(robot.baseJoint())].child)];
      const Eigen::Vector3d b = basePlanar(robot, q);
      EXPECT_NEAR(b.x(), base.translation().x(), 1e-12);
      EXPECT_NEAR(b.y(), base.translation().y(), 1e-12);
      EXPECT_NEAR(std::remainder(b.z() - std::atan2(base.linear()(1, 0), base.linear()(0, 0)), 2 * kPi), 0.0, 1e-12);
    }
    EXPECT_THROW(basePlanar(robot, std::vector<double>{1.0}), std::invalid_argument);
  }
}

TEST_F(ForkliftExamples, AForkliftCannotStandInTheWindow) {
  // Any base position in the wall's plane within the window's width collides, whatever the
  // heading and the lift: the window is no way through for a forklift.
  ComposedRobot f1(f1_);
  int configurations = 0;
  for (double x = -0.6; x <= 0.6001; x += 0.1)
    for (double y = -2.5; y <= -0.9999; y += 0.1)
      for (double yaw = -kPi; yaw < kPi; yaw += kPi / 12)
        for (double lift : {0.0, 0.7, 1.4}) {
          std::vector<double> q{x, y, yaw, lift};
          EXPECT_TRUE(checker_->inCollision(f1, q)) << x << " " << y << " " << yaw << " " << lift;
          ++configurations;
        }
  EXPECT_GT(configurations, 1000);
}

TEST_F(ForkliftExamples, ThePassageIsFreeWithoutTheBigBoxAndBlockedWithIt) {
  ComposedRobot f1(f1_);
  auto carrying = ComposedRobot(f1_).withGrasp(*world_, flat_, grasp("end-a"));
  ObstacleSet none(*world_);
  ObstacleSet bigBox(*world_);
  bigBox.addObject(big_, world_->robot(big_).linkPoses(world_->initialConfiguration(big_))[0]);
  // Room A to room B through the passage (y = 2.25), heading +x.
  EXPECT_TRUE(sweepFree(f1, -3.0, 2.0, 2.25, 0.0, 0.0, &none));
  EXPECT_TRUE(sweepFree(carrying, -3.5, 1.5, 2.25, 0.0, 0.3, &none));
  EXPECT_TRUE(sweepFree(carrying, 3.5, -1.5, 2.25, kPi, 0.3, &none));  // forklift-2's way
  EXPECT_FALSE(sweepFree(f1, -3.0, 2.0, 2.25, 0.0, 0.0, &bigBox));
  EXPECT_FALSE(sweepFree(carrying, 3.5, -1.5, 2.25, kPi, 0.3, &bigBox));
  // Blocked for any lane of the passage: the big-box leaves 0.25 m on each side.
  for (double y = 1.9; y <= 2.61; y += 0.05) EXPECT_FALSE(sweepFree(carrying, 3.5, -1.5, y, kPi, 0.3, &bigBox)) << y;
}

TEST_F(ForkliftExamples, TheFlatBoxCanBeHandedOverOnTheSill) {
  // forklift-2 (room B, heading -x) holds the flat-box by end-b, forklift-1 (room A, heading +x)
  // by end-a, both with the box resting on the sill at the middle of the window.
  int sill = *world_->findSurface("window-sill/top");
  const auto& surface = world_->surfaces()[static_cast<std::size_t>(sill)];
  const auto& placements = world_->placements(flat_);
  int onSill = -1;
  for (int p = 0; p < static_cast<int>(placements.size()); ++p)
    for (int s : placements[static_cast<std::size_t>(p)].surfaces)
      if (s == sill) onSill = p;
  ASSERT_GE(onSill, 0);
  struct Side {
    RobotId robot;
    const char* grasp;
    double x, yaw;
  };
  for (const Side& side : {Side{f1_, "end-a", -1.6, 0.0}, Side{f2_, "end-b", 1.6, kPi}, Side{f1_, "end-b", -1.6, 0.0},
                           Side{f2_, "end-a", 1.6, kPi}}) {
    SCOPED_TRACE(std::string(world_->robot(side.robot).name()) + " " + side.grasp);
    // Lift so that the fork frame (z = 0.15 + lift) is where the grasp needs it.
    const Grasp& g = world_->grasps(flat_)[static_cast<std::size_t>(grasp(side.grasp))];
    Eigen::Isometry3d rest = restingPose(surface, placements[static_cast<std::size_t>(onSill)], 0, 0,
                                         side.yaw + (std::string(side.grasp) == "end-b" ? kPi : 0.0));
    double lift = rest.translation().z() - g.frameToObject.translation().z() - 0.15;
    std::vector<double> q{side.x, -1.75, side.yaw, lift};
    ComposedRobot alone(side.robot);
    auto holding = alone.withGrasp(*world_, flat_, grasp(side.grasp));
    Eigen::Isometry3d held = holding.loadPose(*world_, 0, world_->robot(side.robot).linkPoses(q));
    EXPECT_LT((held.translation() - rest.translation()).norm(), 1e-9);
    EXPECT_LT(Eigen::AngleAxisd(held.linear().transpose() * rest.linear()).angle(), 1e-9);
    CollisionReport report;
    EXPECT_FALSE(checker_->inCollision(alone, q, &report)) << report.describe(*world_).front();
    EXPECT_FALSE(checker_->inCollision(holding, q, &report)) << report.describe(*world_).front();
    // The other forklift's grasp end sticks out on the other side of the wall.
    std::vector<double> box = world_->robot(flat_).configurationForBasePose(rest);
    EXPECT_FALSE(checker_->inCollision(ComposedRobot(flat_), box));
  }
}

TEST_F(ForkliftExamples, TheFlatBoxCanBePickedWhereItStartsAndPutAtItsGoal) {
  auto holding = ComposedRobot(f2_).withGrasp(*world_, flat_, grasp("end-a"));
  // Initially at (3.0, -2.6) with yaw 0: forklift-2 heading -x, 1.6 m behind the box's centre.
  std::vector<double> start{3.0 + 1.6, -2.6, kPi, 0.0};
  // end-a held heading -x puts the box at yaw pi: the box is symmetric, so its shape is the same.
  EXPECT_FALSE(checker_->inCollision(holding, start));
  EXPECT_FALSE(checker_->inCollision(ComposedRobot(f2_), start));
  // The goal area of problem 1 (x -4.6 .. -3.4, y -3.0 .. -2.0): put by forklift-1 heading -x
  // after crossing the passage, or heading +x after the hand-over.
  auto f1holding = ComposedRobot(f1_).withGrasp(*world_, flat_, grasp("end-a"));
  EXPECT_FALSE(checker_->inCollision(f1holding, std::vector<double>{-4.0 - 1.6, -2.5, 0.0, 0.0}));
  EXPECT_FALSE(checker_->inCollision(holding, std::vector<double>{-4.0 + 1.6, -2.5, kPi, 0.0}));
}

TEST_F(ForkliftExamples, TheBigBoxCanBeTakenFromThePassageAndPutAside) {
  auto holding = ComposedRobot(f1_).withGrasp(*world_, big_, 0);
  std::vector<double> take{-1.35, 2.25, 0.0, 0.0};  // fork frame under the big-box's centre
  EXPECT_FALSE(checker_->inCollision(holding, take));
  EXPECT_FALSE(checker_->inCollision(ComposedRobot(f1_), take));
  EXPECT_TRUE(sweepFree(holding, -1.35, -4.0, 2.25, 0.0, 0.2, nullptr));  // backing out with it
}

TEST_F(ForkliftExamples, TheClosetOfTheUnreachableGoalHasNoWayIn) {
  // The unreachable goal pose is free for the box itself, but no forklift holding the box there
  // is free, whatever its heading.
  auto problem = loadLinkedProblem(example("problem1-unreachable.links.yaml"));
  const LinksPosition* goal = problem.links.findPosition("flat-box-goal");
  ASSERT_NE(goal, nullptr);
  ASSERT_EQ(goal->at.kind, PositionSpec::Kind::kPose);
  Eigen::Vector3d c = goal->at.pose.translation();
  EXPECT_FALSE(
      checker_->inCollision(ComposedRobot(flat_), world_->robot(flat_).configurationForBasePose(goal->at.pose)));
  for (const char* g : {"end-a", "end-b"}) {
    auto holding = ComposedRobot(f1_).withGrasp(*world_, flat_, grasp(g));
    for (double yaw = -kPi; yaw < kPi; yaw += kPi / 36) {
      std::vector<double> q{c.x() - 1.6 * std::cos(yaw), c.y() - 1.6 * std::sin(yaw), yaw, 0.0};
      EXPECT_TRUE(checker_->inCollision(holding, q)) << g << " " << yaw;
    }
  }
}

TEST_F(ForkliftExamples, KeyAndDoorPositionsAreFree) {
  auto world = loadWorld(example("world-door.yaml"));
  CollisionChecker checker(world);
  auto problem = loadLinkedProblem(example("problem2.links.yaml"));
  for (const char* name : {"forklift-1-at-key", "forklift-1-at-door", "forklift-2-at-door"}) {
    SCOPED_TRACE(name);
    const LinksPosition* p = problem.links.findPosition(name);
    ASSERT_NE(p, nullptr);
    ASSERT_TRUE(p->at.region.has_value());
    const auto& r = *p->at.region;
    // The middle of the yaw interval: 0, or pi for an interval through pi (lo > hi).
    double yaw = r.yaw && r.yaw->first > r.yaw->second ? kPi : 0.0;
    EXPECT_TRUE(r.contains(0.5 * (r.min.x() + r.max.x()), 0.5 * (r.min.y() + r.max.y()), yaw));
    std::vector<double> q{0.5 * (r.min.x() + r.max.x()), 0.5 * (r.min.y() + r.max.y()), yaw, 0.0};
    ComposedRobot robot(problem.links.findEntity(p->entity)->world);
    EXPECT_FALSE(checker.inCollision(robot, q));
    // The closed door (an object at its initial pose) stands in the way from door-position to
    // the other room; without it the way is free.
    ObstacleSet door(*world);
    const auto doorId = *world->findRobot("door-1");
    door.addObject(doorId, world->robot(doorId).linkPoses(world->initialConfiguration(doorId))[0]);
    double towards = q[0] < 0 ? 2.0 : -2.0;
    bool blocked = false, blockedWithout = false;
    for (double x = q[0]; std::abs(x - towards) > 0.005; x += (towards > q[0] ? 0.01 : -0.01)) {
      std::vector<double> s{x, 2.25, q[2], 0.0};
      if (checker.inCollision(robot, s, door)) blocked = true;
      if (checker.inCollision(robot, s)) blockedWithout = true;
    }
    if (std::string(name).find("door") != std::string::npos) {
      EXPECT_TRUE(blocked);
      EXPECT_FALSE(blockedWithout);
    }
  }
}

// Every grasp of the forklift worlds states the approach the search and the fine check used
// to hard-code: back off 1.3 m along the fork frame's -x (the tines point along +x), the forks
// may touch the load within 1.5 m and 0.2 rad of the grasp.
TEST(ForkliftWorlds, EveryGraspStatesTheForkApproach) {
  for (const char* file : {"world.yaml", "world-no-window.yaml", "world-door.yaml"}) {
    SCOPED_TRACE(file);
    auto world = loadWorld(example(file));
    int grasps = 0;
    for (RobotId object : world->objectIds()) {
      for (std::size_t g = 0; g < world->grasps(object).size(); ++g) {
        const Grasp& grasp = world->grasps(object)[g];
        SCOPED_TRACE(grasp.name);
        ASSERT_TRUE(grasp.approach.has_value());
        EXPECT_EQ(grasp.approach->direction, Eigen::Vector3d(-1, 0, 0));
        EXPECT_EQ(grasp.approach->distance, 1.3);
        EXPECT_EQ(grasp.approach->radius, 1.5);
        EXPECT_EQ(grasp.approach->maxAngle, 0.2);
        for (RobotId robot : world->robotIds()) {
          const auto links = world->approachTouchLinks(robot, object, static_cast<int>(g));
          ASSERT_EQ(links.size(), 1u);
          EXPECT_EQ(links[0], *world->robot(robot).findLink("forks"));
        }
        ++grasps;
      }
    }
    EXPECT_GE(grasps, 3);  // the flat-box's two ends, the big-box
  }
}

}  // namespace
}  // namespace asymov::io
