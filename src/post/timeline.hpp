#pragma once
// Internal to post-processing (postprocess.hpp): which robot and object is where under a
// (partial) schedule of the solution model (solution_model.hpp), everything at one instant
// (Scene) and the approach rule's collision queries on it. Coordination, the tracks and the
// fine check all read these.
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "geometry/collision.hpp"
#include "geometry/contact.hpp"
#include "geometry/world.hpp"
#include "post/solution_model.hpp"
#include "post/trajectory.hpp"

namespace asymov::post::detail {

namespace geo = asymov::geometry;
using hybrid::ActionKind;
using motion::Config;

// Throws (fail) unless `schedule` has one entry per step in step order, each robot's steps and
// each object's changing steps not overlapping.
void checkSchedule(const Model& m, const std::vector<TimedStep>& schedule);

// The configuration of `object` resting at `pose` (a planar-base object lifted off its plane
// keeps its x, y and yaw).
std::vector<double> objectConfig(const geo::Robot& object, const Eigen::Isometry3d& pose);

// Which things are where under a (partial) schedule. Steps are added in plan order; each
// robot's steps and each object's changing steps must not overlap (coordination's constraints).
class Timeline {
 public:
  explicit Timeline(const Model& m) : m_(&m), robotSteps_(m.robots.size()), objectSteps_(m.objects.size()) {}

  void add(std::size_t step, double start, double end);
  void removeLast();
  const std::vector<TimedStep>& scheduled() const { return times_; }
  double horizon() const;

  // Robot r at time t: its composition, and its configuration into q.
  const geo::ComposedRobot& robotAt(std::size_t r, double t, Config& q) const;
  // Robot r's composition at time t (no configuration).
  const geo::ComposedRobot& compositionAt(std::size_t r, double t) const;
  ObjectState objectAt(std::size_t o, double t) const;

  // The configuration at fraction f of step s's path (a motion's, or a gripper step's): by arc
  // length, or for a timed one at fraction f of its duration (linear between its samples).
  static void pathPoint(const StepModel& s, double f, Config& q);

 private:
  static void timedPoint(const StepModel& s, double f, Config& q);

  const Model* m_;
  std::vector<TimedStep> times_;
  std::vector<std::vector<std::size_t>> robotSteps_;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> objectSteps_;
};

// Everything at one instant.
struct Scene {
  std::vector<const geo::ComposedRobot*> robots;
  std::vector<Config> configs;
  std::vector<std::vector<Eigen::Isometry3d>> linkPoses;
  std::vector<ObjectState> objects;
};

// The link poses of every robot at its configuration in `scene`.
void poseRobots(const Model& m, Scene& scene);
// Everything at time t under the schedule of `tl`.
void sceneAt(const Model& m, const Timeline& tl, double t, Scene& scene);

// The links of robot r that may touch resting object o in `scene`: the touch links of a grasp's
// approach that r is near (the world's rule, the search's too: geometry/contact.hpp); empty
// when none may.
std::vector<int> approachLinks(const Model& m, const Scene& scene, std::size_t r, std::size_t o);

// Robot r (with its loads) against resting object o alone, when some of r's links may touch it:
// true, with the forbidden pairs added to `report`, when anything else touches.
bool approachCollides(const Model& m, const Scene& scene, std::size_t r, std::size_t o, std::span<const int> links,
                      geo::CollisionChecker& checker, geo::ObstacleSet& set, geo::CollisionReport* report);

}  // namespace asymov::post::detail
