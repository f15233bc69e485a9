#pragma once
// Post-processing of a hybrid solution (paper §5: "extract, optimize and coordinate the
// trajectories"): the plan's steps become timed trajectories of every robot and object.
//
//   1. extract each motion's path (plan order);
//   2. shortcut it (motion::shortcutPath) against the static world and the other robots and
//      objects where they are in that step's `before` snapshot; endpoints stay, and so do the
//      straight approaches of grasps at its ends (SolutionStep::keepStart, keepEnd);
//   3. the sequential schedule: steps one after another, a motion lasting length / speed, or, for a
//      robot with limits (PostprocessOptions::limits), what the time parameterisation of its
//      path under them gives (post/time_parameterization.hpp: rest to rest between corners);
//   4. coordination: in plan order, each step starts as early as its robot, the objects it
//      touches, the symbolic effects of the earlier steps (partial-order lifting of the
//      total-order plan) and the timed trajectories already scheduled allow (collisions checked
//      on a fine time grid, every moving thing at the same instant). Starting after everything
//      scheduled before it has ended is always possible, so the coordinated makespan is never
//      longer than the sequential one;
//   5. tracks of every robot and object that moves;
//   6. an independent fine re-check of the tracks (checkTrajectories).
//
// Timing conventions for a step [start, end): a composition's object is held from the
// composition's start, a decomposition's object rests from the decomposition's end; an object
// that a symbolic step removes (a door opened) is an obstacle until that step's end, one that
// it brings back from that step's start. A robot waits at its last configuration. A robot may
// touch a resting object only as the approach of a grasp of it allows, the rule the search
// applies too (the world's Grasp::approach, geometry/contact.hpp; forks slide in under a
// pallet and touch it at the grasp).
//
// A motion under limits follows its path as the time parameterisation's samples say (linear in
// time between samples); coordination, the tracks and the fine check all use those samples.
//
// Fingers (geometry::Grasp::fingers): the search plans with a robot's finger joints (outside
// the group it moves) at their initial values, open for a parallel gripper. Post-processing
// sets them to the grasp's values wherever the robot holds the object by that grasp: a
// composition is then a gripper step, the fingers moving from their values before it to the
// grasp's (closing on the object, which is held from the step's start: the attachment frame's
// touch links may touch it, nothing else may), and a decomposition the step back (opening;
// the object rests from its end). A gripper step follows the straight line between the two
// configurations: timed like a motion (rest to rest) when its robot has limits and one of the
// changing variables is limited, else linear over graspDuration. Every later stage (the tracks,
// coordination, the fine check) sees the fingers where they are; Trajectories::grippers lists
// the gripper steps.
//
// postprocess.cpp runs the steps above; the checked solution is solution_model.hpp, where
// things are under a schedule timeline.hpp, steps 2-5 are in shortcut_motions.cpp,
// coordination.cpp and tracks.cpp (stages.hpp), step 6 in fine_check.cpp.
//
//   auto t = post::postprocess(world, solution);
//   fmt::print("makespan {:.1f} s -> {:.1f} s, fine check {}\n", t.makespanSequential,
//              t.makespanCoordinated, t.check.ok ? "ok" : t.check.collisions.front());
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "geometry/world.hpp"
#include "hybrid/solution.hpp"
#include "post/time_parameterization.hpp"
#include "post/trajectory.hpp"

namespace asymov::post {

struct PostprocessOptions {
  double speed = 0.5;             // metric units per second along a motion (robotSpace metric)
  double graspDuration = 1.0;     // seconds for a composition / decomposition (but a timed gripper step)
  double symbolicDuration = 1.0;  // seconds for a symbolic action (its robot stays still)
  double resolution = 0.01;       // metric resolution of motion checks
  bool shortcut = true;
  bool coordinate = true;
  std::uint64_t seed = 1;  // shortcut randomness (core/rng.hpp Rng)
  // 0: chosen so that no robot point moves more than `resolution` between samples
  // (motion::displacementBound); used by coordination and object keyframes. The fine check
  // uses it when it is set; otherwise it samples each robot's track as its motion needs
  // (checkTrajectoriesAdaptive).
  double fineTimeStep = 0.0;
  // Coordination tries each step at its earliest start, at the end of every step scheduled
  // before it, and every startStep seconds in between (0: not in between).
  double startStep = 0.5;
  std::size_t shortcutAttempts = 200;  // random shortcut attempts per motion
  // Every new shortcut segment proven free by clearance (motion::SegmentCertifier), not only at
  // its sampled points: a shortcut then never cuts a corner that the fine check would find.
  bool certifyShortcuts = true;
  // Clearance queries of shortcut certification allowed per motion (0: no limit): once spent,
  // no further shortcut is tried on that motion. The certifier bounds the motion of every point
  // of a robot by one displacement bound, so an arm's segments near the table split finely: on
  // examples/panda-stack (seed 1) its 14 motions took 2471 to 39050 queries each, 23 s in all;
  // a forklift's motion of examples/forklifts about 800 to 1800.
  std::uint64_t shortcutCertifyQueries = 4000;
  // The velocity and acceleration limits of a robot's variables (Robot::variables() layout), or
  // std::nullopt when it has none; asked once per robot that has a motion. A motion of a robot
  // with limits lasts what timeParameterize gives; one without keeps the constant metric
  // `speed` (an empty function: every robot, exactly as without this option). A robot's limits
  // hold whatever it carries. Fill it from a table with post::variableLimits.
  std::function<std::optional<VariableLimits>(geometry::RobotId)> limits;
  double timingTolerance = 1e-3;  // TimingOptions::tolerance of those motions (m or rad)
};

// Throws std::invalid_argument when the solution does not fit the world (snapshot sizes, path
// sizes, a motion without its robot, ...) or an option is out of range, saying which step.
Trajectories postprocess(std::shared_ptr<const geometry::World> world, const hybrid::Solution& solution,
                         const PostprocessOptions& options = {});

// The independent fine re-check of `t`: at every multiple of `timeStep` up to the coordinated
// makespan (and at the makespan), every robot at its track's configuration (linear between
// keyframes), with the loads it holds at that time, against the static world, itself, every
// other robot and every resting object present at that time. Configurations come from the
// tracks only; who holds what and where resting objects are come from t.coordinated and the
// solution's snapshots by the timing conventions above (the same bookkeeping as coordination).
// It has its own CollisionChecker and checks every pair, where coordination checks only the
// pairs of the step it places, and not against the static world or itself. Only the steps'
// kinds, robots and snapshots of `solution` are used: the original or the shortcut solution.
// Collisions are listed once per pair of parts, at the first time seen, at most 20.
FineCheck checkTrajectories(std::shared_ptr<const geometry::World> world, const hybrid::Solution& solution,
                            const Trajectories& t, double timeStep);
// The same check at the times that keep every point of every robot (and of its loads) within
// `resolution` metres of where it was at the time checked before (motion::displacementFactors
// over each keyframe interval of its track), with every keyframe, step start and end, and the
// makespan. What postprocess runs unless PostprocessOptions::fineTimeStep is set: a robot
// moving slowly (a base) is checked less often than one moving fast (an arm).
FineCheck checkTrajectoriesAdaptive(std::shared_ptr<const geometry::World> world, const hybrid::Solution& solution,
                                    const Trajectories& t, double resolution);

// The tracks of a schedule (one TimedStep per step of `solution`; each robot's steps and each
// object's steps in plan order and not overlapping): each motion follows its path in
// `solution` over [start, end], at constant metric speed, or for a robot with limits in
// `options.limits` as its time parameterisation says (stretched to [start, end]); carried
// objects get a keyframe at least every `timeStep` seconds while they move. postprocess uses it
// with the shortcut paths; tests use it to build deliberately broken schedules.
std::vector<Track> makeTracks(const geometry::World& world, const hybrid::Solution& solution,
                              const std::vector<TimedStep>& schedule, double timeStep,
                              const PostprocessOptions& options = {});

// The fine time step postprocess uses when options.fineTimeStep is 0: resolution divided by
// speed times the largest displacement bound of the solution's movers. With limits, postprocess
// passes as `speed` the larger of options.speed and the fastest metric speed between two
// samples of a timed motion.
double automaticTimeStep(const geometry::World& world, const hybrid::Solution& solution, double speed,
                         double resolution);

}  // namespace asymov::post
