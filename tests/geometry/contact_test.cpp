#include "geometry/contact.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_worlds.hpp"

namespace asymov::geometry {
namespace {

using testing::box;
using testing::entry;

constexpr int kChassis = 0, kMast = 1, kForks = 2;

// A lifter (testing::liftRobot) and a crate resting where the lifter's fork frame is at
// configuration (1, 0, 0, 0), its one grasp with `approach`.
struct ForkAndCrate {
  explicit ForkAndCrate(std::optional<GraspApproach> approach, RobotDescription other = {}) {
    const Robot lifter(testing::liftRobot("lifter"));
    cratePose = lifter.framePose(*lifter.findFrame("fork"), std::vector<double>{1, 0, 0, 0});
    WorldDescription d = testing::emptyWorld();
    d.robots.push_back(entry(testing::liftRobot("lifter")));
    if (!other.name.empty()) d.robots.push_back(entry(std::move(other)));
    RobotEntry crate = entry(testing::freeObject("crate", {box(0.8, 0.8, 0.5, {0.3, 0, 0.25})}));
    crate.initial = crate.robot.configurationForBasePose(cratePose);
    crate.grasps.push_back(Grasp{"under", "fork", RobotId(), Eigen::Isometry3d::Identity(), std::move(approach)});
    d.robots.push_back(std::move(crate));
    world = std::make_shared<const World>(std::move(d));
  }
  std::vector<int> links(std::vector<double> q) const {
    const RobotId robot = *world->findRobot("lifter");
    return approachLinks(*world, robot, world->robot(robot).linkPoses(q), *world->findRobot("crate"), cratePose);
  }
  Eigen::Isometry3d cratePose;
  std::shared_ptr<const World> world;
};

GraspApproach forks() {
  GraspApproach a;
  a.direction = Eigen::Vector3d(-2, 0, 0);
  a.distance = 1.3;
  a.radius = 1.5;
  a.maxAngle = 0.2;
  return a;
}

TEST(Contact, TheTouchLinksMayTouchNearAGraspWithAnApproach) {
  const ForkAndCrate f(forks());
  const RobotId lifter = *f.world->findRobot("lifter"), crate = *f.world->findRobot("crate");
  EXPECT_EQ(f.world->grasps(crate)[0].approach->direction, Eigen::Vector3d(-1, 0, 0));  // normalised
  EXPECT_TRUE(mayApproach(*f.world, lifter, crate));
  // Default touch links: the frame's link (and its touch links: none).
  EXPECT_EQ(f.links({1, 0, 0, 0}), std::vector<int>{kForks});
  EXPECT_EQ(f.links({-0.4, 0, 0, 0}), std::vector<int>{kForks});  // 1.4 m back: within the radius
  EXPECT_TRUE(f.links({-0.6, 0, 0, 0}).empty());                  // 1.6 m back: outside
  EXPECT_TRUE(f.links({1, 0, 0.3, 0}).empty());                   // turned 0.3 rad > 0.2
  GraspApproach mast = forks();
  mast.touchLinks = std::vector<std::string>{"mast", "chassis"};
  EXPECT_EQ(ForkAndCrate(mast).links({1, 0, 0, 0}), (std::vector<int>{kChassis, kMast}));
}

TEST(Contact, NothingMayTouchAGraspWithoutAnApproach) {
  const ForkAndCrate f(std::nullopt);
  EXPECT_FALSE(mayApproach(*f.world, *f.world->findRobot("lifter"), *f.world->findRobot("crate")));
  EXPECT_TRUE(f.links({1, 0, 0, 0}).empty());
}

TEST(Contact, TheWorldRejectsApproachesItCannotHonour) {
  GraspApproach zero = forks();
  zero.direction.setZero();
  EXPECT_THROW(ForkAndCrate{zero}, std::invalid_argument);
  GraspApproach negative = forks();
  negative.distance = -1;
  EXPECT_THROW(ForkAndCrate{negative}, std::invalid_argument);
  GraspApproach unknown = forks();
  unknown.touchLinks = std::vector<std::string>{"wheel"};
  EXPECT_THROW(ForkAndCrate{unknown}, std::invalid_argument);
  // An arm with a frame named "fork" can use the grasp too (its approach is a straight line of
  // the frame): the default touch links resolve to its frame's link, touch links it lacks are
  // an error naming it.
  RobotDescription arm = testing::planarArm("arm", {1});
  arm.frames[0].name = "fork";
  const ForkAndCrate f(forks(), arm);
  const RobotId armId = *f.world->findRobot("arm"), crate = *f.world->findRobot("crate");
  EXPECT_TRUE(mayApproach(*f.world, armId, crate));
  const std::span<const int> armLinks = f.world->approachTouchLinks(armId, crate, 0);
  EXPECT_EQ(std::vector<int>(armLinks.begin(), armLinks.end()), std::vector<int>{1});  // link1
  GraspApproach mast = forks();
  mast.touchLinks = std::vector<std::string>{"mast"};
  try {
    ForkAndCrate g(mast, arm);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("robot 'arm' has no link 'mast'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace asymov::geometry
