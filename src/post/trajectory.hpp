#pragma once
// The timed trajectories post-processing makes from a hybrid::Solution (postprocess.hpp), as
// the result writer and the viewer read them. Pure data.
#include <cstddef>
#include <string>
#include <vector>

#include "geometry/world.hpp"

namespace asymov::post {

// The motion of one robot or object: its configuration at increasing times (seconds; equal
// times allowed). Robots: Robot::variables() layout; objects: the layout of their base joint
// (Robot::configurationForBasePose). A carried object has keyframes dense enough that
// interpolating its configuration linearly stays within the fine-check resolution of the truth.
struct Track {
  geometry::RobotId thing;
  std::vector<double> times;
  std::vector<std::vector<double>> configs;
};

// When a step of the solution runs.
struct TimedStep {
  std::size_t step = 0;  // index into Solution::steps
  double start = 0.0;
  double end = 0.0;
};

// The independent re-check of the final timed trajectories: every robot and object at every
// sample time, against the static world, each other and themselves, with a collision checker
// of its own (not the search's).
struct FineCheck {
  bool ok = false;
  double timeStep = 0.0;                // seconds between samples (adaptive: the finest any motion needed)
  double resolution = 0.0;              // adaptive: metres a point moves at most between samples; 0: uniform
  std::size_t samples = 0;              // time samples checked
  std::size_t configurations = 0;       // robot configurations checked (samples x robots)
  std::vector<std::string> collisions;  // "t=3.20 s: forklift-1/chassis -- big-box", at most 20
};

// A time during which an object is not an obstacle (links `effects`: a door opened), by the
// timing conventions of postprocess.hpp: from the end of the step that removes it to the start
// of the step that brings it back; `to` is +infinity when nothing brings it back.
struct Absence {
  geometry::RobotId thing;
  double from = 0.0;
  double to = 0.0;
};

// A gripper step (postprocess.hpp): a composition closing its robot's fingers on the object (to
// the grasp's Grasp::fingers values), or a decomposition opening them (back to the values from
// before); only the variables that change.
struct GripperStep {
  std::size_t step = 0;          // index into Solution::steps
  bool close = false;            // a composition's
  std::vector<int> variables;    // indices into Robot::variables() of the step's robot
  std::vector<double> from, to;  // their values at the step's start and at its end
};

struct Trajectories {
  std::vector<TimedStep> sequential;   // one per step, one after the other (before coordination)
  std::vector<TimedStep> coordinated;  // one per step, after coordination
  double makespanSequential = 0.0;
  double makespanCoordinated = 0.0;
  double pathLengthBefore = 0.0;  // sum of the motions' metric lengths before shortcutting
  double pathLengthAfter = 0.0;   // and after
  std::vector<Track> tracks;      // coordinated; one per robot and object that moves
  std::vector<Absence> absences;  // coordinated; per object in time order
  // One per step: the path the motion follows (after shortcutting; Robot::variables() layout of
  // the step's robot), empty for the other kinds.
  std::vector<std::vector<std::vector<double>>> paths;
  std::vector<GripperStep> grippers;  // in step order
  FineCheck check;
  // What did not go as designed, for the user: a step coordination could not fit anywhere
  // collision-free on its fine grid (it then starts after everything before it, as in the
  // sequential schedule).
  std::vector<std::string> notes;
};

}  // namespace asymov::post
