#pragma once
// A straight line of a robot frame in the workspace (the approach and retreat of a grasp, docs/
// world-format.md "Approach"), followed through inverse kinematics: the frame moves by
// `displacement` (world coordinates) and keeps its orientation. The line is solved in steps of
// `step` metres, each by damped least squares (ik.hpp) seeded with the previous solution (a step
// short of the IK tolerance but within half the deviation bounds is kept), within
// the space's bounds (coordinates the space pins, such as joints outside the group a robot
// moves, keep their value). The solutions are then thinned to as few waypoints as the bound
// allows: two waypoints are joined by a straight C-space segment only when the frame, at points
// along that segment at most `checkSpacing` metres of the line apart, stays within
// `maxDeviation` of the line and `maxAngleDeviation` of the orientation. Collisions are the
// caller's (every segment is checked like any roadmap edge).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "motion/config_space.hpp"
#include "motion/ik.hpp"

namespace asymov::motion {

struct StraightLineOptions {
  double step = 0.005;               // metres of the line between two IK solutions
  double checkSpacing = 0.001;       // metres of the line between two points checked on a segment
  double maxDeviation = 0.001;       // metres: the frame's largest distance from the line
  double maxAngleDeviation = 0.005;  // radians: the frame's largest turn from its start orientation
  IkOptions ik;                      // tolerances of each step (1e-4 m, 1e-3 rad by default)
};

struct StraightLine {
  // From the start configuration (first) to the end of the line (last); empty when it failed.
  std::vector<Config> waypoints;
  double deviation = 0.0;       // metres: the largest distance from the line measured
  double angleDeviation = 0.0;  // radians: the largest turn from the start orientation measured
  std::string failure;          // why there is no line: "IK ... at 0.035 m of 0.08 m", ...
  bool ok() const { return failure.empty(); }
};

// Throws std::invalid_argument for a start of the wrong size or out of bounds, or options that
// are not positive. A zero displacement gives the start alone.
StraightLine followStraightLine(const KinematicModel& model, const ConfigurationSpace& space, const Config& start,
                                const Eigen::Vector3d& displacement, const StraightLineOptions& options = {});

// How far `model`'s frame at `q` is from the line through `from` along the unit vector `along`
// (metres), and how far it is turned from `orientation` (radians).
struct LineDeviation {
  double distance = 0.0;
  double angle = 0.0;
};
LineDeviation deviationFromLine(const KinematicModel& model, const Config& q, const Eigen::Vector3d& from,
                                const Eigen::Vector3d& along, const Eigen::Matrix3d& orientation);

}  // namespace asymov::motion
