#pragma once
// What the hybrid search hands to post-processing (src/post) and to the result writer: the plan
// as a sequence of steps with their geometry resolved, in plan order, and where every robot and
// object of the world is before each step. Pure data; no search state.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "geometry/composed_robot.hpp"
#include "geometry/world.hpp"
#include "hybrid/action_kind.hpp"

namespace asymov::hybrid {

// Where a movable object is while a step runs: resting at `pose`, or held by `holder` (whose
// ComposedRobot in the step's `before` holds it with grasp `grasp`).
struct ObjectWhere {
  geometry::RobotId object;
  bool present = true;  // false: not an obstacle now (an open door); never false when held
  bool held = false;
  geometry::RobotId holder;                                // when held
  int grasp = -1;                                          // when held: index into World::grasps(object)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // when resting
};

// Where everything is: every controlled robot with what it holds and its configuration, and
// every object of the world, resting or held. An object that is an obstacle only while a
// symbolic fact holds (links `effects`: a closed door) is `present == false` while it is not.
struct Snapshot {
  struct RobotWhere {
    geometry::ComposedRobot robot;  // the robot with its loads
    std::vector<double> config;     // Robot::variables() layout of robot.robot()
  };
  std::vector<RobotWhere> robots;    // one per World::robotIds(), same order
  std::vector<ObjectWhere> objects;  // one per World::objectIds(), same order
};

struct SolutionStep {
  std::string label;  // the grounded action, "(goto forklift-1 a b transit)"
  int op = -1;        // operator index in the Task
  ActionKind kind = ActionKind::kSymbolic;
  // The world robot that acts (motion, composition, decomposition); invalid for a symbolic
  // action. For a symbolic action whose arguments name a robot, `robot` is that robot (it
  // stays where it is during the step).
  geometry::RobotId robot;
  // Motion: the robot with its loads, and the path of its configurations (>= 2 waypoints,
  // first = where it was, last = where it ends), a roadmap path validated against the others
  // as they are in `before` at the validation resolution of the search.
  geometry::ComposedRobot mover;
  std::vector<std::vector<double>> path;
  // Motion: the straight approach of a grasp at either end of `path` (docs/world-format.md
  // "Approach"; an arm's way out of a grasp node, roadmap approach nodes): path[0 .. keepStart]
  // and path[size - 1 - keepEnd .. size - 1] are on it, and post-processing keeps them as they
  // are (0: no approach at that end).
  std::size_t keepStart = 0, keepEnd = 0;
  // Composition / decomposition: the object taken or left, the grasp, and its resting pose
  // (where it was taken from / where it is left).
  geometry::RobotId object;
  int grasp = -1;
  Eigen::Isometry3d objectPose = Eigen::Isometry3d::Identity();
  // Symbolic effects for the ordering constraints of coordination: fact ids of the Task.
  std::vector<std::uint32_t> preconditions, adds, deletes;
  Snapshot before;  // where everything is when the step starts (plan order)
};

struct Solution {
  std::vector<SolutionStep> steps;  // the task's internal actions (task::Task::isInternal) left out
  Snapshot final;  // after the last step
};

}  // namespace asymov::hybrid
