#pragma once
// Sampling the grasp∩placement set of (robot, object) (aSyMov §2.2): configurations where the
// robot holds the object with one of its grasps while the object rests in one of its stable
// placements. A sample draws a placement (a support surface of the object's placement list, a
// point (u, v) of its rectangle, a yaw), a grasp the robot can use, and solves for the robot
// configuration that puts the grasp's attachment frame where the object's pose requires:
//   - in closed form for a planar base with a vertical lift (a forklift: x, y, yaw, lift),
//   - by damped least squares (ik.hpp) for any other chain (an arm). Every other sample then
//     starts from the robot's side instead: a random configuration, the resting pose nearest
//     the object pose it implies (its yaw; its shift when it lies on the surface), and IK from
//     that configuration. A robot whose attachment frame cannot turn (a gantry of prismatic
//     joints) gets nodes that way, where a random yaw almost never fits it.
// The sampler does not check collisions: growers and callers check the candidate with the
// checker they need (the robot alone, or the robot holding the object).
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "geometry/world.hpp"
#include "motion/config_space.hpp"
#include "motion/ik.hpp"
#include "motion/sampler.hpp"

namespace asymov::motion {

// The pose of a robot's attachment frame, as a KinematicModel for the DLS solver. The Jacobian
// is the geometric one, from the axes of the joints between the frame and the world (revolute,
// prismatic, mimic and fixed joints, and the x, y and yaw of a planar joint); a chain with a
// free joint uses the numerical default.
class FrameKinematics final : public KinematicModel {
 public:
  FrameKinematics(const geometry::Robot& robot, int frame);
  Pose forward(const Config& q) const override;
  Eigen::MatrixXd jacobian(const Config& q) const override;

 private:
  const geometry::Robot* robot_;
  int frame_;
  std::vector<int> chain_;  // joints with motion between the frame's link and the world
  std::vector<int> path_;   // every joint from the world to the frame's link, root first
  bool analytic_ = true;
  mutable std::vector<Eigen::Isometry3d> poses_;
};

// Closed-form IK of a planar base (x, y, yaw) carrying a prismatic lift whose axis is vertical:
// the configuration putting attachment frame `frame` at `target`, or nullopt when the target's
// orientation is not reachable (it must differ from the frame's by a rotation about the
// vertical), a value leaves its limits, or the robot does not have that structure.
class PlanarLiftIk {
 public:
  // Throws std::invalid_argument unless the robot is a planar base joint plus one prismatic
  // joint with a vertical axis (other joints fixed). applicable() tells without throwing.
  PlanarLiftIk(const geometry::Robot& robot, int frame);
  static bool applicable(const geometry::Robot& robot, int frame);
  std::optional<Config> solve(const Pose& target, double tolerance = 1e-6) const;

 private:
  const geometry::Robot* robot_;
  int frame_;
  int xIndex_ = 0, liftIndex_ = 0;  // x, y, yaw at xIndex_ .. +2
  Eigen::Isometry3d baseOrigin_;    // the planar joint's frame in the world
  Eigen::Isometry3d frameAtZero_;   // the attachment frame in the base link frame, lift 0
  Eigen::Vector3d liftDirection_;   // d(frame origin)/d(lift), in the base link frame (vertical)
};

struct GraspPlacementSample {
  Config config;
  int grasp = 0;      // index into World::grasps(object)
  int placement = 0;  // index into World::placements(object)
  int surface = 0;    // index into World::surfaces()
  Pose objectPose = Pose::Identity();
};

struct GraspPlacementOptions {
  // Restrict to these surfaces / grasps (indices as above); empty means all.
  std::vector<int> surfaces;
  std::vector<int> grasps;
  IkOptions ik;
  int ikRestarts = 3;  // DLS only
};

// What a sampler has done since it was made (or since resetStats): counters only, no draw
// depends on them.
struct GraspPlacementStats {
  std::uint64_t samples = 0;            // sampleDetailed calls (sample() included)
  std::uint64_t robotFirstSamples = 0;  // of which started from the robot's side
  std::uint64_t samplesFound = 0;       // of which returned a sample
  std::uint64_t configForCalls = 0;
  // IK solves of both calls: DLS runs (each restart counted) and closed-form solves.
  std::uint64_t ikCalls = 0;
  std::uint64_t ikIterations = 0;  // DLS iterations over those runs
  std::uint64_t ikConverged = 0;   // solves that reached the target (before the bounds check)
};

class GraspPlacementSampler final : public Sampler {
 public:
  // `space` is the robot's (robotSpace). Throws std::invalid_argument when the object has no
  // placement on the allowed surfaces or no grasp this robot can use.
  GraspPlacementSampler(std::shared_ptr<const geometry::World> world, geometry::RobotId robot, geometry::RobotId object,
                        std::shared_ptr<const ConfigurationSpace> space, GraspPlacementOptions options = {});

  bool sample(Rng& rng, Config& out) override;
  std::string name() const override;
  bool constrained() const override { return true; }
  // A sample with what it was made of (the object's pose for that configuration, ...).
  // `surfacePoses`, when given, has one entry per World::surfaces(): where the surface's frame is
  // now (a surface on a movable object moves with it), or nullopt when it is not available (its
  // object is held, or absent); without it, surfaces on objects are where their objects start.
  std::optional<GraspPlacementSample> sampleDetailed(Rng& rng, std::span<const std::optional<Pose>> surfacePoses = {});
  // The configuration holding the object by grasp `grasp` (index into World::grasps) while the
  // object is at `objectPose`, within the space's bounds; nullopt when this robot does not use
  // that grasp or there is no solution. Draws from `rng` only for the DLS solver's restarts.
  // With `seed` (a configuration of the space), the DLS solver starts from it alone, without
  // restarts: a grasp configuration found for a pose near this one gives a solution on the same
  // branch, near it in the joints (the closed-form solver ignores it).
  std::optional<Config> configFor(const Pose& objectPose, int grasp, Rng& rng, const Config* seed = nullptr) const;
  // The grasps this sampler uses, ascending.
  std::vector<int> grasps() const;
  // The last successful sample of either call.
  const GraspPlacementSample& last() const { return last_; }
  // True when the closed-form planar-lift solver is used for every grasp.
  bool closedForm() const;
  const GraspPlacementStats& stats() const { return stats_; }
  void resetStats() { stats_ = {}; }

 private:
  struct Choice {
    int placement;
    int surface;
  };
  struct GraspSolver;
  // IK for the object at `objectPose`: in closed form, or by DLS from random starts (solve), or
  // by DLS from `start` (solveFrom); the result within the space's bounds.
  std::optional<Config> solve(const GraspSolver& solver, const Pose& objectPose, Rng& rng) const;
  std::optional<Config> solveFrom(const GraspSolver& solver, const Pose& objectPose, const Config& start) const;
  std::optional<Config> withinBounds(const Config& q) const;
  Pose nearestRestingPose(const Pose& surfacePose, const Eigen::Vector2d& size, const geometry::Placement& placement,
                          const Pose& implied, Rng& rng) const;
  struct GraspSolver {
    int grasp;
    int frame;
    std::unique_ptr<PlanarLiftIk> closed;
    std::unique_ptr<FrameKinematics> model;
  };
  std::shared_ptr<const geometry::World> world_;
  geometry::RobotId robot_;
  geometry::RobotId object_;
  std::shared_ptr<const ConfigurationSpace> space_;
  GraspPlacementOptions options_;
  std::vector<Choice> choices_;
  std::vector<GraspSolver> grasps_;
  GraspPlacementSample last_;
  bool robotFirst_ = false;  // DLS solvers: the next sample starts from the robot's side
  mutable GraspPlacementStats stats_;
};

}  // namespace asymov::motion
