#include "motion/cartesian_path.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace asymov::motion {

LineDeviation deviationFromLine(const KinematicModel& model, const Config& q, const Eigen::Vector3d& from,
                                const Eigen::Vector3d& along, const Eigen::Matrix3d& orientation) {
  const Pose p = model.forward(q);
  const Eigen::Vector3d d = p.translation() - from;
  LineDeviation out;
  out.distance = (d - d.dot(along) * along).norm();
  out.angle = Eigen::AngleAxisd(p.linear() * orientation.transpose()).angle();
  return out;
}

namespace {

// The largest deviation of the frame along the C-space segment a -> b, at `points` - 1 inner
// points and both ends, from the segment of the line [from, to] (beyond its ends counts too).
LineDeviation segmentDeviation(const KinematicModel& model, const ConfigurationSpace& space, const Config& a,
                               const Config& b, int points, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                               const Eigen::Matrix3d& orientation) {
  const Eigen::Vector3d line = to - from;
  const double length = line.norm();
  const Eigen::Vector3d along = line / length;
  LineDeviation worst;
  Config q;
  for (int k = 0; k <= points; ++k) {
    space.interpolate(a, b, static_cast<double>(k) / points, q);
    const Pose p = model.forward(q);
    const Eigen::Vector3d d = p.translation() - from;
    const double s = std::clamp(d.dot(along), 0.0, length);
    worst.distance = std::max(worst.distance, (d - s * along).norm());
    worst.angle = std::max(worst.angle, Eigen::AngleAxisd(p.linear() * orientation.transpose()).angle());
  }
  return worst;
}

}  // namespace

StraightLine followStraightLine(const KinematicModel& model, const ConfigurationSpace& space, const Config& start,
                                const Eigen::Vector3d& displacement, const StraightLineOptions& options) {
  space.checkConfig(start, "straight line: start");
  for (double v : {options.step, options.checkSpacing, options.maxDeviation, options.maxAngleDeviation})
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument("straight line: step, check spacing and deviation bounds must be positive");
  if (!displacement.allFinite()) throw std::invalid_argument("straight line: the displacement is not finite");
  StraightLine out;
  const double length = displacement.norm();
  if (length == 0.0) {
    out.waypoints.push_back(start);
    return out;
  }
  const Pose first = model.forward(start);
  const Eigen::Matrix3d orientation = first.linear();
  const Eigen::Vector3d from = first.translation();
  auto fail = [&](std::string why) {
    out.waypoints.clear();
    out.failure = std::move(why);
    return out;
  };

  // The line in steps, each from the previous solution.
  const int steps = std::max(1, static_cast<int>(std::ceil(length / options.step - 1e-9)));
  std::vector<Config> solved{start};
  for (int k = 1; k <= steps; ++k) {
    Pose target = first;
    target.translation() = from + displacement * (static_cast<double>(k) / steps);
    const IkResult r = solveIk(model, space, target, solved.back(), options.ik);
    // A step that stops short of the IK tolerance but well within the line's own bounds (half
    // of them) is kept: near the edge of an arm's reach, or a joint at its limit, the solver
    // creeps and the line is still followed; the segments are checked against the bounds below.
    const bool closeEnough =
        r.positionError <= options.maxDeviation / 2 && r.orientationError <= options.maxAngleDeviation / 2;
    if (!r.converged && !closeEnough)
      return fail(
          fmt::format("inverse kinematics does not follow the line at {:.3f} m of {:.3f} m (left {:.2g} m, "
                      "{:.2g} rad from it)",
                      length * k / steps, length, r.positionError, r.orientationError));
    solved.push_back(r.q);
  }

  // As few waypoints as the bounds allow: from each waypoint the farthest solution whose segment
  // stays within them, trying the last one, then halving the span.
  const double stepLength = length / steps;
  auto at = [&](int k) { return from + displacement * (static_cast<double>(k) / steps); };
  out.waypoints.push_back(start);
  for (int i = 0; i < steps;) {
    int j = steps;
    for (;;) {
      const int points = std::max(2, static_cast<int>(std::ceil((j - i) * stepLength / options.checkSpacing)));
      const LineDeviation d = segmentDeviation(model, space, solved[static_cast<std::size_t>(i)],
                                               solved[static_cast<std::size_t>(j)], points, at(i), at(j), orientation);
      if (d.distance <= options.maxDeviation && d.angle <= options.maxAngleDeviation) {
        out.deviation = std::max(out.deviation, d.distance);
        out.angleDeviation = std::max(out.angleDeviation, d.angle);
        break;
      }
      if (j == i + 1)
        return fail(fmt::format(
            "the frame leaves the line by {:.2g} m and {:.2g} rad between {:.3f} m and {:.3f} m "
            "of it (bounds {:.2g} m, {:.2g} rad)",
            d.distance, d.angle, i * stepLength, j * stepLength, options.maxDeviation, options.maxAngleDeviation));
      j = i + (j - i) / 2;
    }
    out.waypoints.push_back(solved[static_cast<std::size_t>(j)]);
    i = j;
  }
  return out;
}

}  // namespace asymov::motion
