#pragma once
// Internal to post: a hybrid solution checked against its world and precomputed once for the
// scheduling, the tracks and the fine check of postprocess.cpp (every step's robot, its
// compositions, its path with arc lengths, and the objects it changes, takes or leaves).
#include <map>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "geometry/composed_robot.hpp"
#include "geometry/world.hpp"
#include "hybrid/solution.hpp"
#include "motion/config_space.hpp"

namespace asymov::post::detail {

motion::Config toConfig(const std::vector<double>& v);
std::vector<double> toVector(const motion::Config& q);
std::span<const double> span(const motion::Config& q);

// Where an object is, reduced to what the timelines need.
struct ObjectState {
  enum class Kind { kAbsent, kResting, kHeld } kind = Kind::kResting;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // resting (or absent: where it would be)
  int holder = -1;                                         // robot index when held
};

bool operator==(const ObjectState& a, const ObjectState& b);

// One step of the solution, with what the timelines need precomputed.
struct StepModel {
  hybrid::ActionKind kind = hybrid::ActionKind::kSymbolic;
  std::string label;
  int robot = -1;  // index into World::robotIds(), -1 for none
  // The robot's composition during [start, end) and after, and its configuration (motions
  // follow `path`; every other step keeps `config`).
  geometry::ComposedRobot during, after;
  motion::Config config, configAfter;
  // Motions: the mover's space, the path, cumulative arc lengths. A composition or
  // decomposition whose grasp has fingers (Grasp::fingers) that change the robot's configuration
  // is a gripper step: its path is {config, configAfter} (the fingers closing on the object, or
  // opening), followed in time as a motion is.
  std::shared_ptr<const motion::ConfigurationSpace> space;
  std::vector<motion::Config> path;
  std::vector<double> arc;
  double length = 0.0;
  // Motions of a robot with limits: the samples of the path's time parameterisation (times from
  // the step's start, configurations on the path, linear in time between them); empty for the
  // others, which follow the path at constant metric speed.
  struct Timing {
    std::vector<double> times;
    std::vector<motion::Config> configs;
  } timing;
  // Objects whose state the step changes.
  struct Change {
    int object = 0;
    ObjectState during, after;
  };
  std::vector<Change> changes;
  std::set<int> touched;  // objects the step changes, carries, takes or leaves
  const hybrid::SolutionStep* source = nullptr;

  bool gripper = false;

  bool moves() const { return (kind == hybrid::ActionKind::kMotion || gripper) && length > 0.0; }
  bool timed() const { return !timing.times.empty(); }
};

// The solution checked against the world and precomputed once. Configurations are the
// solution's with the fingers of the grasps held set (withFingers): the search plans with the
// fingers at their initial values, the trajectories hold the object with the grasp's.
struct Model {
  const geometry::World* world = nullptr;
  std::vector<geometry::RobotId> robots, objects;
  std::map<geometry::RobotId, int> robotIndex, objectIndex;
  std::vector<geometry::ComposedRobot> initialRobots;
  std::vector<motion::Config> initialConfigs;
  std::vector<ObjectState> initialObjects;
  std::vector<StepModel> steps;
};

// Throws std::invalid_argument("postprocess: " + what).
[[noreturn]] void fail(const std::string& what);
// "step i (label)" for messages.
std::string stepName(std::size_t i, const hybrid::SolutionStep& s);

// The grasp of the object that `robot`'s attachment `a` holds it by (the first grasp of the
// object whose frame and transform are the attachment's), or nullptr when none is.
const geometry::Grasp* graspOf(const geometry::World& world, const geometry::ComposedRobot& robot,
                               const geometry::Attachment& a);
// `q` (a configuration of robot.robot()) with the finger values (Grasp::fingers) of the grasps
// `robot` holds its loads by.
motion::Config withFingers(const geometry::World& world, const geometry::ComposedRobot& robot, motion::Config q);

// Checks `solution` against `world` (snapshot sizes, path sizes, a motion without its robot, a
// load changed by a step that does not hold it, ...; fail() saying which step) and builds its model.
Model buildModel(const geometry::World& world, const hybrid::Solution& solution);

}  // namespace asymov::post::detail
