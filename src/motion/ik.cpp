#include "motion/ik.hpp"

#include <Eigen/Cholesky>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace asymov::motion {

Eigen::MatrixXd MaskedKinematics::jacobian(const Config& q) const {
  Eigen::MatrixXd j = model_->jacobian(q);
  for (Eigen::Index c = 0; c < j.cols(); ++c)
    if (static_cast<std::size_t>(c) >= moving_.size() || !moving_[static_cast<std::size_t>(c)]) j.col(c).setZero();
  return j;
}

Eigen::MatrixXd KinematicModel::jacobian(const Config& q) const {
  const int n = static_cast<int>(q.size());
  Eigen::MatrixXd J(6, n);
  constexpr double h = 1e-6;
  Config qp = q, qm = q;
  for (int i = 0; i < n; ++i) {
    qp[i] = q[i] + h;
    qm[i] = q[i] - h;
    const Pose fp = forward(qp), fm = forward(qm);
    J.block<3, 1>(0, i) = (fp.translation() - fm.translation()) / (2 * h);
    // Angular velocity from the relative rotation fp * fm^-1 (world frame).
    const Eigen::AngleAxisd aa(fp.linear() * fm.linear().transpose());
    J.block<3, 1>(3, i) = aa.axis() * aa.angle() / (2 * h);
    qp[i] = qm[i] = q[i];
  }
  return J;
}

Vector6 poseError(const Pose& target, const Pose& current) {
  Vector6 e;
  e.head<3>() = target.translation() - current.translation();
  const Eigen::AngleAxisd aa(target.linear() * current.linear().transpose());
  e.tail<3>() = aa.axis() * aa.angle();
  return e;
}

IkResult solveIk(const KinematicModel& model, const ConfigurationSpace& space, const Pose& target, const Config& start,
                 const IkOptions& options) {
  if (start.size() != space.dimension()) throw std::invalid_argument("IK: start configuration has the wrong size");
  if (!(options.damping >= 0.0) || options.maxIterations < 0 || !(options.maxStep > 0.0))
    throw std::invalid_argument("IK: damping must be >= 0, maxIterations >= 0 and maxStep > 0");
  const Vector6 w = options.taskWeights;
  IkResult r;
  r.q = start;
  space.enforceBounds(r.q);
  const double lambda2 = options.damping * options.damping;
  double best = std::numeric_limits<double>::infinity();
  int bestAt = 0;
  for (int it = 0;; ++it) {
    const Vector6 e = poseError(target, model.forward(r.q)).cwiseProduct(w);
    r.positionError = e.head<3>().norm();
    r.orientationError = e.tail<3>().norm();
    r.iterations = it;
    r.totalIterations = it;
    if (r.positionError <= options.positionTolerance && r.orientationError <= options.orientationTolerance) {
      r.converged = true;
      return r;
    }
    if (it >= options.maxIterations) return r;
    const double error = r.positionError + r.orientationError;
    if (error < 0.99 * best) {
      best = error;
      bestAt = it;
    } else if (options.stallIterations > 0 && it - bestAt >= options.stallIterations) {
      return r;
    }
    const Eigen::MatrixXd J = w.asDiagonal() * model.jacobian(r.q);
    Eigen::Matrix<double, 6, 6> A = J * J.transpose();
    A.diagonal().array() += lambda2;
    // Directions with zero weight have zero rows: regularise them so that A stays invertible.
    for (int k = 0; k < 6; ++k)
      if (w[k] == 0.0) A(k, k) += 1.0;
    Eigen::VectorXd dq = J.transpose() * A.ldlt().solve(e);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > options.maxStep) dq *= options.maxStep / largest;
    r.q += dq;
    space.enforceBounds(r.q);
  }
}

IkResult solveIkWithRestarts(const KinematicModel& model, const ConfigurationSpace& space, const Pose& target,
                             const Config& start, Rng& rng, int restarts, const IkOptions& options) {
  IkResult best = solveIk(model, space, target, start, options);
  int attempts = 1, iterations = best.iterations;
  for (int i = 0; i < restarts && !best.converged; ++i) {
    IkResult r = solveIk(model, space, target, space.sample(rng), options);
    ++attempts;
    iterations += r.iterations;
    if (r.converged || r.positionError + r.orientationError < best.positionError + best.orientationError)
      best = std::move(r);
  }
  best.attempts = attempts;
  best.totalIterations = iterations;
  return best;
}

PoseTargetSampler::PoseTargetSampler(const ConfigurationSpace& space, const KinematicModel& model, TargetFn targets,
                                     IkOptions options, int restarts, std::string name)
    : space_(&space),
      model_(&model),
      targets_(std::move(targets)),
      options_(options),
      restarts_(restarts),
      name_(std::move(name)) {
  if (!targets_) throw std::invalid_argument("pose-target sampler: no target generator");
  if (restarts_ < 0) throw std::invalid_argument("pose-target sampler: restarts must be >= 0");
}

bool PoseTargetSampler::sample(Rng& rng, Config& out) {
  const std::optional<Pose> target = targets_(rng);
  if (!target) return false;
  IkResult r = solveIkWithRestarts(*model_, *space_, *target, space_->sample(rng), rng, restarts_, options_);
  if (!r.converged) return false;
  out = std::move(r.q);
  return true;
}

}  // namespace asymov::motion
