#include "motion/grasp_sampler.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace asymov::motion {

namespace geo = asymov::geometry;

namespace {

std::span<const double> values(const Config& q) { return {q.data(), static_cast<std::size_t>(q.size())}; }

// The single prismatic joint of a planar-base robot, or -1.
int liftJoint(const geo::Robot& robot) {
  if (robot.baseJoint() < 0 || robot.variableCount() != 4) return -1;
  if (robot.joints()[static_cast<std::size_t>(robot.baseJoint())].type != geo::JointType::kPlanar) return -1;
  int lift = -1;
  for (std::size_t j = 0; j < robot.joints().size(); ++j) {
    const geo::Joint& joint = robot.joints()[j];
    if (static_cast<int>(j) == robot.baseJoint() || joint.type == geo::JointType::kFixed) continue;
    if (joint.type != geo::JointType::kPrismatic || lift >= 0) return -1;
    lift = static_cast<int>(j);
  }
  return lift;
}

// Pose of `frame` for base (0, 0, 0) and the given lift value, in the base link frame.
Eigen::Isometry3d frameInBase(const geo::Robot& robot, int frame, int liftIndex, double lift,
                              const Eigen::Isometry3d& baseOrigin) {
  std::vector<double> q(4, 0.0);
  q[static_cast<std::size_t>(liftIndex)] = lift;
  return baseOrigin.inverse() * robot.framePose(frame, q);
}

}  // namespace

FrameKinematics::FrameKinematics(const geo::Robot& robot, int frame) : robot_(&robot), frame_(frame) {
  poses_.resize(static_cast<std::size_t>(robot.linkCount()));
  for (int link = robot.frame(frame).link; link >= 0;) {
    const int j = robot.parentJoint(link);
    const geo::Joint& joint = robot.joints()[static_cast<std::size_t>(j)];
    if (joint.type == geo::JointType::kFree) analytic_ = false;
    if (joint.type != geo::JointType::kFixed) chain_.push_back(j);
    path_.insert(path_.begin(), j);
    link = joint.parent;
  }
}

Pose FrameKinematics::forward(const Config& q) const {
  // The frame's chain alone: a PR2's gripper is 12 of its 82 joints.
  if (static_cast<std::size_t>(q.size()) != robot_->variables().size())
    throw std::invalid_argument("FrameKinematics: configuration of the wrong size");
  robot_->forwardKinematics(values(q), poses_, path_);
  return robot_->framePose(frame_, poses_);
}

Eigen::MatrixXd FrameKinematics::jacobian(const Config& q) const {
  if (!analytic_) return KinematicModel::jacobian(q);
  if (static_cast<std::size_t>(q.size()) != robot_->variables().size())
    throw std::invalid_argument("FrameKinematics: configuration of the wrong size");
  robot_->forwardKinematics(values(q), poses_, path_);
  const Eigen::Vector3d tip = robot_->framePose(frame_, poses_).translation();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, q.size());
  for (int j : chain_) {
    const geo::Joint& joint = robot_->joints()[static_cast<std::size_t>(j)];
    // The joint frame in the world: the parent's pose times the origin; the child's pose is
    // that frame times the joint's motion.
    const Eigen::Isometry3d parent =
        joint.parent < 0 ? Eigen::Isometry3d::Identity() : poses_[static_cast<std::size_t>(joint.parent)];
    const Eigen::Isometry3d frame = parent * joint.origin;
    int column = robot_->firstVariable(j);
    double scale = 1.0;
    if (column < 0) {  // a mimic: its motion moves its leader's value, times the multiplier
      column = robot_->firstVariable(joint.mimic->joint);
      scale = joint.mimic->multiplier;
    }
    if (joint.type == geo::JointType::kPlanar) {
      const Eigen::Vector3d z = frame.linear().col(2);
      const Eigen::Vector3d origin = poses_[static_cast<std::size_t>(joint.child)].translation();
      J.block<3, 1>(0, column) += frame.linear().col(0);
      J.block<3, 1>(0, column + 1) += frame.linear().col(1);
      J.block<3, 1>(0, column + 2) += z.cross(tip - origin);
      J.block<3, 1>(3, column + 2) += z;
      continue;
    }
    const Eigen::Vector3d axis = frame.linear() * joint.axis;
    if (joint.type == geo::JointType::kPrismatic) {
      J.block<3, 1>(0, column) += scale * axis;
    } else {  // revolute: about the axis through the joint frame's origin
      J.block<3, 1>(0, column) += scale * axis.cross(tip - frame.translation());
      J.block<3, 1>(3, column) += scale * axis;
    }
  }
  return J;
}

bool PlanarLiftIk::applicable(const geo::Robot& robot, int frame) {
  const int lift = liftJoint(robot);
  if (lift < 0 || frame < 0 || frame >= static_cast<int>(robot.frames().size())) return false;
  const int liftIndex = robot.firstVariable(lift);
  const Eigen::Isometry3d origin = robot.joints()[static_cast<std::size_t>(robot.baseJoint())].origin;
  const Eigen::Isometry3d c0 = frameInBase(robot, frame, liftIndex, 0.0, origin);
  const Eigen::Isometry3d c1 = frameInBase(robot, frame, liftIndex, 1.0, origin);
  const Eigen::Vector3d d = c1.translation() - c0.translation();
  return d.head<2>().norm() < 1e-9 && std::abs(d.z()) > 1e-9 && c0.linear().isApprox(c1.linear(), 1e-12);
}

PlanarLiftIk::PlanarLiftIk(const geo::Robot& robot, int frame) : robot_(&robot), frame_(frame) {
  if (!applicable(robot, frame))
    throw std::invalid_argument(
        fmt::format("robot '{}': closed-form IK needs a planar base and one vertical prismatic lift", robot.name()));
  xIndex_ = robot.firstVariable(robot.baseJoint());
  liftIndex_ = robot.firstVariable(liftJoint(robot));
  baseOrigin_ = robot.joints()[static_cast<std::size_t>(robot.baseJoint())].origin;
  frameAtZero_ = frameInBase(robot, frame, liftIndex_, 0.0, baseOrigin_);
  liftDirection_ = frameInBase(robot, frame, liftIndex_, 1.0, baseOrigin_).translation() - frameAtZero_.translation();
}

std::optional<Config> PlanarLiftIk::solve(const Pose& target, double tolerance) const {
  // target = origin * planar(x, y, yaw) * C(lift), C(lift) = C(0) shifted by lift * direction.
  const Eigen::Isometry3d t = baseOrigin_.inverse() * target;
  const Eigen::Matrix3d yawRotation = t.linear() * frameAtZero_.linear().transpose();
  if (std::abs(yawRotation(2, 2) - 1.0) > tolerance || std::abs(yawRotation(0, 2)) > tolerance ||
      std::abs(yawRotation(1, 2)) > tolerance)
    return std::nullopt;  // the target is tilted with respect to what the lift can reach
  const double yaw = std::atan2(yawRotation(1, 0), yawRotation(0, 0));
  const double lift = (t.translation().z() - frameAtZero_.translation().z()) / liftDirection_.z();
  const Eigen::Vector3d inBase = frameAtZero_.translation() + lift * liftDirection_;
  const Eigen::Vector3d rotated = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * inBase;
  Config q(4);
  q[xIndex_] = t.translation().x() - rotated.x();
  q[xIndex_ + 1] = t.translation().y() - rotated.y();
  q[xIndex_ + 2] = yaw;
  q[liftIndex_] = lift;
  if (!robot_->withinLimits(values(q))) return std::nullopt;
  // Guards the derivation: the frame must land on the target.
  const Eigen::Isometry3d reached = robot_->framePose(frame_, values(q));
  if ((reached.translation() - target.translation()).norm() > 1e3 * tolerance + 1e-9 ||
      !reached.linear().isApprox(target.linear(), 1e3 * tolerance + 1e-9))
    return std::nullopt;
  return q;
}

GraspPlacementSampler::GraspPlacementSampler(std::shared_ptr<const geo::World> world, geo::RobotId robot,
                                             geo::RobotId object, std::shared_ptr<const ConfigurationSpace> space,
                                             GraspPlacementOptions options)
    : world_(std::move(world)), robot_(robot), object_(object), space_(std::move(space)), options_(std::move(options)) {
  const geo::Robot& r = world_->robot(robot);
  const geo::Robot& o = world_->robot(object);
  if (space_->dimension() != r.variableCount())
    throw std::invalid_argument(fmt::format("grasp∩placement sampler: the space does not fit robot '{}'", r.name()));
  auto allowed = [](const std::vector<int>& only, int i) {
    return only.empty() || std::find(only.begin(), only.end(), i) != only.end();
  };
  const auto placements = world_->placements(object);
  for (std::size_t p = 0; p < placements.size(); ++p)
    for (int s : placements[p].surfaces)
      if (allowed(options_.surfaces, s)) choices_.push_back({static_cast<int>(p), s});
  if (choices_.empty())
    throw std::invalid_argument(
        fmt::format("grasp∩placement sampler: object '{}' has no placement on the allowed surfaces", o.name()));
  const auto grasps = world_->grasps(object);
  for (std::size_t g = 0; g < grasps.size(); ++g) {
    if (!allowed(options_.grasps, static_cast<int>(g))) continue;
    const std::optional<int> frame = world_->graspFrame(robot, object, static_cast<int>(g));
    if (!frame) continue;
    GraspSolver solver;
    solver.grasp = static_cast<int>(g);
    solver.frame = *frame;
    if (PlanarLiftIk::applicable(r, *frame))
      solver.closed = std::make_unique<PlanarLiftIk>(r, *frame);
    else
      solver.model = std::make_unique<FrameKinematics>(r, *frame);
    grasps_.push_back(std::move(solver));
  }
  if (grasps_.empty())
    throw std::invalid_argument(
        fmt::format("grasp∩placement sampler: robot '{}' can use no grasp of '{}'", r.name(), o.name()));
}

std::string GraspPlacementSampler::name() const {
  return fmt::format("grasp∩placement {} {}", world_->robot(robot_).name(), world_->robot(object_).name());
}

bool GraspPlacementSampler::closedForm() const {
  return std::all_of(grasps_.begin(), grasps_.end(), [](const GraspSolver& g) { return g.closed != nullptr; });
}

std::optional<GraspPlacementSample> GraspPlacementSampler::sampleDetailed(Rng& rng,
                                                                      std::span<const std::optional<Pose>> surfacePoses) {
  // The surfaces' frames now: given, or where everything starts.
  auto surfacePose = [&](int i) -> std::optional<Pose> {
    if (!surfacePoses.empty()) return surfacePoses[static_cast<std::size_t>(i)];
    const geo::SupportSurface& surface = world_->surfaces()[static_cast<std::size_t>(i)];
    if (!surface.onObject()) return surface.pose;
    const geo::Robot& holder = world_->robot(surface.object);
    return surface.worldPose(holder.basePose(world_->initialConfiguration(surface.object)));
  };
  const Choice* drawn = nullptr;
  if (surfacePoses.empty() || std::all_of(choices_.begin(), choices_.end(), [&](const Choice& c) {
        return surfacePoses[static_cast<std::size_t>(c.surface)].has_value();
      })) {
    drawn = &choices_[rng.below(choices_.size())];
  } else {
    std::vector<const Choice*> available;
    for (const Choice& c : choices_)
      if (surfacePoses[static_cast<std::size_t>(c.surface)]) available.push_back(&c);
    if (available.empty()) return std::nullopt;
    drawn = available[rng.below(available.size())];
  }
  const Choice& choice = *drawn;
  const geo::SupportSurface& surface = world_->surfaces()[static_cast<std::size_t>(choice.surface)];
  const Pose surfaceNow = *surfacePose(choice.surface);
  const geo::Placement& placement = world_->placements(object_)[static_cast<std::size_t>(choice.placement)];
  ++stats_.samples;
  GraspPlacementSample s;
  s.placement = choice.placement;
  s.surface = choice.surface;
  std::optional<Config> q;
  if (grasps_.front().closed == nullptr && (robotFirst_ = !robotFirst_)) {
    // From the robot's side: a random configuration, the resting pose nearest the object's pose
    // it implies, and inverse kinematics from that configuration.
    ++stats_.robotFirstSamples;
    const GraspSolver& solver = grasps_[rng.below(grasps_.size())];
    s.grasp = solver.grasp;
    const Config start = space_->sample(rng);
    const geo::Grasp& grasp = world_->grasps(object_)[static_cast<std::size_t>(solver.grasp)];
    const Pose implied = solver.model->forward(start) * grasp.frameToObject;
    s.objectPose = nearestRestingPose(surfaceNow, surface.size, placement, implied, rng);
    q = solveFrom(solver, s.objectPose, start);
  } else {
    const double u = rng.uniform(-surface.size.x() / 2, surface.size.x() / 2);
    const double v = rng.uniform(-surface.size.y() / 2, surface.size.y() / 2);
    const double yaw = rng.uniform(-std::numbers::pi, std::numbers::pi);
    s.objectPose = geo::restingPose(surfaceNow, placement, u, v, yaw);
    const GraspSolver& solver = grasps_[rng.below(grasps_.size())];
    s.grasp = solver.grasp;
    q = solve(solver, s.objectPose, rng);
  }
  if (!q) return std::nullopt;
  ++stats_.samplesFound;
  s.config = std::move(*q);
  last_ = s;
  return s;
}

// The resting pose of `placement` on `surface` nearest `implied`: its yaw about the surface's
// normal, and its shift when that lies within the rectangle (a random shift otherwise).
Pose GraspPlacementSampler::nearestRestingPose(const Pose& surfacePose, const Eigen::Vector2d& size,
                                               const geo::Placement& placement, const Pose& implied, Rng& rng) const {
  const Pose local = surfacePose.inverse() * implied * placement.offset.inverse();
  const double yaw = std::atan2(local.linear()(1, 0), local.linear()(0, 0));
  double u = local.translation().x(), v = local.translation().y();
  if (std::abs(u) > size.x() / 2 || std::abs(v) > size.y() / 2) {
    u = rng.uniform(-size.x() / 2, size.x() / 2);
    v = rng.uniform(-size.y() / 2, size.y() / 2);
  }
  return geo::restingPose(surfacePose, placement, u, v, yaw);
}

std::optional<Config> GraspPlacementSampler::solveFrom(const GraspSolver& solver, const Pose& objectPose,
                                                       const Config& start) const {
  const geo::Grasp& grasp = world_->grasps(object_)[static_cast<std::size_t>(solver.grasp)];
  IkResult r = solveIk(*solver.model, *space_, objectPose * grasp.frameToObject.inverse(), start, options_.ik);
  ++stats_.ikCalls;
  stats_.ikIterations += static_cast<std::uint64_t>(r.iterations);
  if (!r.converged) return std::nullopt;
  ++stats_.ikConverged;
  return withinBounds(r.q);
}

std::optional<Config> GraspPlacementSampler::solve(const GraspSolver& solver, const Pose& objectPose, Rng& rng) const {
  const geo::Grasp& grasp = world_->grasps(object_)[static_cast<std::size_t>(solver.grasp)];
  const Pose target = objectPose * grasp.frameToObject.inverse();
  Config q;
  if (solver.closed) {
    std::optional<Config> closed = solver.closed->solve(target);
    ++stats_.ikCalls;
    if (!closed) return std::nullopt;
    ++stats_.ikConverged;
    q = std::move(*closed);
  } else {
    IkResult r =
        solveIkWithRestarts(*solver.model, *space_, target, space_->sample(rng), rng, options_.ikRestarts, options_.ik);
    stats_.ikCalls += static_cast<std::uint64_t>(r.attempts);
    stats_.ikIterations += static_cast<std::uint64_t>(r.totalIterations);
    if (!r.converged) return std::nullopt;
    ++stats_.ikConverged;
    q = std::move(r.q);
  }
  return withinBounds(q);
}

std::optional<Config> GraspPlacementSampler::withinBounds(const Config& q) const {
  // Rounding leaves a value at its limit a hair outside it (a lift of -3e-17 for a load on the
  // floor): bring back what is within 1e-9 of the bounds, reject the rest.
  Config clamped = q;
  space_->enforceBounds(clamped);
  if (space_->distance(clamped, q) > 1e-9) return std::nullopt;
  return clamped;
}

std::optional<Config> GraspPlacementSampler::configFor(const Pose& objectPose, int grasp, Rng& rng,
                                                       const Config* seed) const {
  ++stats_.configForCalls;
  for (const GraspSolver& solver : grasps_) {
    if (solver.grasp != grasp) continue;
    if (seed && !solver.closed && seed->size() == space_->dimension()) return solveFrom(solver, objectPose, *seed);
    return solve(solver, objectPose, rng);
  }
  return std::nullopt;
}

std::vector<int> GraspPlacementSampler::grasps() const {
  std::vector<int> out;
  for (const GraspSolver& solver : grasps_) out.push_back(solver.grasp);
  std::sort(out.begin(), out.end());
  return out;
}

bool GraspPlacementSampler::sample(Rng& rng, Config& out) {
  std::optional<GraspPlacementSample> s = sampleDetailed(rng);
  if (!s) return false;
  out = s->config;
  return true;
}

}  // namespace asymov::motion
