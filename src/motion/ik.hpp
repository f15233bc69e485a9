#pragma once
// Inverse kinematics by damped least squares, over any kinematic model that gives the pose of
// an end frame (and optionally its Jacobian) for a configuration; and a constrained sampler
// that turns sampled target poses (placement x grasp) into robot configurations with it.
//
//   dq = Jw^T (Jw Jw^T + lambda^2 I)^-1 ew,   Jw = diag(w) J,  ew = diag(w) e
//
// e is the 6D pose error (position, then rotation vector) in the world frame and w the task
// weights, IkOptions::taskWeights (0 drops a direction: a planar arm uses x, y and yaw only).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "motion/config_space.hpp"
#include "motion/sampler.hpp"

namespace asymov::motion {

using Pose = Eigen::Isometry3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;

class KinematicModel {
 public:
  virtual ~KinematicModel() = default;
  // The pose of the end frame in the world for configuration q (of the model's space).
  virtual Pose forward(const Config& q) const = 0;
  // 6 x dimension Jacobian of the end frame: rows 0-2 linear velocity of its origin, rows 3-5
  // angular velocity, both in world coordinates. The default differentiates forward()
  // numerically (central differences; angles are plain coordinates for this).
  virtual Eigen::MatrixXd jacobian(const Config& q) const;
};

// Another model with only some configuration values moving: the Jacobian's other columns are
// zero, so that damped least squares leaves those values where they are (an arm following a
// line with the mobile base still).
class MaskedKinematics final : public KinematicModel {
 public:
  // `moving`: one flag per configuration value. Keeps a reference to `model`.
  MaskedKinematics(const KinematicModel& model, std::vector<bool> moving) : model_(&model), moving_(std::move(moving)) {}
  Pose forward(const Config& q) const override { return model_->forward(q); }
  Eigen::MatrixXd jacobian(const Config& q) const override;

 private:
  const KinematicModel* model_;
  std::vector<bool> moving_;
};

struct IkOptions {
  double damping = 0.05;  // lambda
  int maxIterations = 300;
  double positionTolerance = 1e-4;     // metres
  double orientationTolerance = 1e-3;  // radians
  Vector6 taskWeights = Vector6::Ones();
  double maxStep = 0.3;  // largest coordinate change per iteration
  // Gives up when the weighted error has not fallen below 99% of its best value for this many
  // iterations (a target out of reach, or a joint pressed against its limit); 0: never.
  int stallIterations = 30;
};

struct IkResult {
  Config q;
  bool converged = false;
  int iterations = 0;
  double positionError = 0.0;  // weighted directions only
  double orientationError = 0.0;
  // solveIkWithRestarts: the solveIk runs it made (restarts included) and their iterations.
  int attempts = 1;
  int totalIterations = 0;
};

// Pose error of `current` with respect to `target`: position difference then rotation vector,
// in world coordinates.
Vector6 poseError(const Pose& target, const Pose& current);

// Iterates from `start`, keeping the configuration within the space's bounds.
IkResult solveIk(const KinematicModel& model, const ConfigurationSpace& space, const Pose& target, const Config& start,
                 const IkOptions& options = {});
// Starts from `start`, then from up to `restarts` uniform random configurations, until one
// converges; returns the converged result or the best one.
IkResult solveIkWithRestarts(const KinematicModel& model, const ConfigurationSpace& space, const Pose& target,
                             const Config& start, Rng& rng, int restarts, const IkOptions& options = {});

// A constrained sampler: draws a target pose (e.g. a placement of the object on a support
// composed with a grasp from its grasp set), then solves IK for it from a random start. It
// fails when the target generator fails or IK does not converge within `restarts` tries.
class PoseTargetSampler final : public Sampler {
 public:
  using TargetFn = std::function<std::optional<Pose>(Rng&)>;
  PoseTargetSampler(const ConfigurationSpace& space, const KinematicModel& model, TargetFn targets,
                    IkOptions options = {}, int restarts = 3, std::string name = "pose-target");
  bool sample(Rng& rng, Config& out) override;
  std::string name() const override { return name_; }
  bool constrained() const override { return true; }

 private:
  const ConfigurationSpace* space_;
  const KinematicModel* model_;
  TargetFn targets_;
  IkOptions options_;
  int restarts_;
  std::string name_;
};

}  // namespace asymov::motion
