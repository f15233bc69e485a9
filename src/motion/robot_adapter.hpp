#pragma once
// The glue between the geometry layer and the motion layer: a geometry robot (or composed
// robot) as a configuration space and a validity checker, and the other robots and objects as
// keyed obstacles for lazy validation.
//
//   auto world = io::loadWorld("examples/worlds/forklift-room.yaml");
//   geometry::ComposedRobot forklift(*world->findRobot("forklift-1"));
//   auto space = robotSpace(*world, forklift);          // base.x base.y base.yaw lift
//   RobotChecker checker(world, forklift);              // self + static world, FCL
//   MotionValidator validator(*space, checker, 0.02);
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "geometry/collision.hpp"
#include "geometry/composed_robot.hpp"
#include "geometry/world.hpp"
#include "motion/certify.hpp"
#include "motion/config_space.hpp"
#include "motion/lazy_validation.hpp"
#include "motion/validity.hpp"

namespace asymov::motion {

struct RobotSpaceOptions {
  double linearWeight = 1.0;
  // Metric weight of every angle coordinate (metres per radian). When <= 0 each angle gets the
  // largest distance of a point of the links it moves (and of the loads they hold) from its
  // axis, at the neutral configuration, but at least minAngleWeight.
  double angleWeight = 0.0;
  double minAngleWeight = 0.05;
  // Per configuration value: free besides the group the robot moves (World::movingVariables),
  // such as the reach groups of its compositions; empty: none.
  std::vector<bool> alsoMoving = {};
};

// One coordinate per configuration value of the robot, same order and names ("base.x", ...):
// lengths and bounded angles are real coordinates, continuous angles wrap; a value outside the
// joint group the robot moves (World::movingVariables) is a coordinate of one value, its
// initial one. Throws std::invalid_argument for a robot without configuration values.
std::shared_ptr<const ConfigurationSpace> robotSpace(const geometry::World& world, const geometry::ComposedRobot& robot,
                                                     const RobotSpaceOptions& options = {});

// The angle weights robotSpace would choose (one per configuration value; 0 for lengths).
std::vector<double> automaticAngleWeights(const geometry::World& world, const geometry::ComposedRobot& robot);

// Valid = no self-collision and no collision with the static world (the robot alone, as
// roadmaps are built), and optionally none with an obstacle set (the other robots and objects).
// With a clearance > 0 the static world must also be at least that far (FCL distance: slower;
// use it to certify paths against a finer re-check).
class RobotChecker final : public ValidityChecker {
 public:
  RobotChecker(std::shared_ptr<const geometry::World> world, geometry::ComposedRobot robot, double clearance = 0.0);

  bool isValid(const Config& q) override;

  // Also check against these (not owned; null to stop). They must not contain the robot.
  void setObstacles(const geometry::ObstacleSet* obstacles) { obstacles_ = obstacles; }
  double clearance() const { return clearance_; }
  const geometry::ComposedRobot& robot() const { return robot_; }
  geometry::CollisionChecker& collisionChecker() { return checker_; }
  // What q collides with, one line per pair ("robot vs static: forklift-1/chassis:body -- wall").
  std::vector<std::string> explain(const Config& q);

 private:
  geometry::CollisionChecker checker_;
  geometry::ComposedRobot robot_;
  double clearance_;
  const geometry::ObstacleSet* obstacles_ = nullptr;
};

// The clearance of the robot (distance to the static world, and to the obstacle set when one is
// given), for the segment certifier; -1 on self-collision. Self-collision is checked at the
// queried configurations only (link-to-link distance is not certified).
class RobotClearance final : public ClearanceFunction {
 public:
  RobotClearance(std::shared_ptr<const geometry::World> world, geometry::ComposedRobot robot);
  double clearance(const Config& q) override;
  void setObstacles(const geometry::ObstacleSet* obstacles) { obstacles_ = obstacles; }

 private:
  geometry::CollisionChecker checker_;
  geometry::ComposedRobot robot_;
  const geometry::ObstacleSet* obstacles_ = nullptr;
};

// A bound kappa such that no point of the robot (and of its loads) moves more than kappa times
// the metric distance of `space` between two configurations joined by interpolation, whatever
// the configurations: for CertifierOptions::displacementBound. Uses, for each joint, the
// largest distance from its origin of a point it moves (joint offsets and lift travel summed
// along the chain), and the Cauchy-Schwarz inequality over the joints.
double displacementBound(const geometry::World& world, const geometry::ComposedRobot& robot,
                         const ConfigurationSpace& space);

// Per configuration value of the robot: how far a point of the robot (or of its loads) moves at
// most per unit change of that value alone (metres per metre or per radian; a mimic joint's
// points counted with its leader), by the same reach as displacementBound. A straight-line
// change dq moves no point more than  sum_i factor_i |dq_i|  (the free joint's rotation
// values taken as a rotation vector).
std::vector<double> displacementFactors(const geometry::World& world, const geometry::ComposedRobot& robot);

// A key for lazy validation that identifies a thing and where it is: equal keys for equal
// (id, configuration) pairs, different keys otherwise (64-bit hash of the exact bits).
std::uint64_t obstacleKey(const geometry::ComposedRobot& thing, std::span<const double> q);
std::uint64_t obstacleKey(geometry::RobotId object, const Eigen::Isometry3d& pose);

// One other robot (composed or not) at a configuration, or one object at a pose, as an
// obstacle for `robot`: checks only `robot` against it. Keeps a reference to `checker`, which
// must outlive it (share the robot's own CollisionChecker).
class BodyObstacle final : public ValidityChecker {
 public:
  BodyObstacle(geometry::CollisionChecker& checker, geometry::ComposedRobot robot, const geometry::ComposedRobot& other,
               std::span<const double> otherConfig);
  // A resting object: the robot may touch it only as the approaches of its grasps allow
  // (geometry/contact.hpp).
  BodyObstacle(geometry::CollisionChecker& checker, geometry::ComposedRobot robot, geometry::RobotId object,
               const Eigen::Isometry3d& pose);

  bool isValid(const Config& q) override;
  // With a sweep test set (setSweepTest): true when the robot's bounds, at k + 1 evenly spaced
  // configurations of the segment and grown by `margin`, all miss the obstacle's bounds, k
  // chosen so that kappa * (length / k) / 2 <= margin (no point of the robot moves more than
  // kappa times the metric distance, so every configuration between two samples lies within
  // the margin of the nearer one). Far obstacles then cost a few bounds instead of a check per
  // resolution step.
  bool segmentClear(const Config& a, const Config& b) override;
  // kappa: displacementBound(world, robot, space); space must outlive this object.
  void setSweepTest(const ConfigurationSpace& space, double kappa, double margin = 0.25);
  // For LazyValidator; valid while this object lives.
  Obstacle obstacle() { return Obstacle{key_, this, name_}; }
  std::uint64_t key() const { return key_; }
  const std::string& name() const { return name_; }

 private:
  geometry::CollisionChecker* checker_;
  geometry::ComposedRobot robot_;
  geometry::ObstacleSet set_;
  std::uint64_t key_ = 0;
  std::string name_;
  bool approachable_ = false;  // a resting object with an approach the robot can take
  geometry::RobotId object_;
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> linkPoses_;
  geometry::CollisionReport report_;
  const ConfigurationSpace* sweepSpace_ = nullptr;
  double kappa_ = 0.0, margin_ = 0.0;
  Config sweepScratch_;
};

}  // namespace asymov::motion
