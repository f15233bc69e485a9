#include "geometry/pose.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace asymov::geometry {

Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& r) {
  // R = Rz(y) Ry(p) Rx(r): r(2,0) = -sin(p), r(0,0) = cos(p)cos(y), r(1,0) = cos(p)sin(y).
  // atan2 keeps full precision near pitch = +-pi/2, where asin would not.
  double cp = std::hypot(r(0, 0), r(1, 0));
  double pitch = std::atan2(-r(2, 0), cp);
  double roll = 0.0;
  double yaw = 0.0;
  if (cp > 1e-12) {
    roll = std::atan2(r(2, 1), r(2, 2));
    yaw = std::atan2(r(1, 0), r(0, 0));
  } else {
    // Gimbal lock: only roll - yaw (or roll + yaw) is defined; put it all in yaw.
    yaw = std::atan2(-r(0, 1), r(1, 1));
  }
  return {roll, pitch, yaw};
}

Eigen::Isometry3d poseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotationFromRpy(rpy.x(), rpy.y(), rpy.z());
  pose.translation() = xyz;
  return pose;
}

Eigen::Isometry3d poseFromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw) {
  return poseFromXyzRpy(Eigen::Vector3d(x, y, z), Eigen::Vector3d(roll, pitch, yaw));
}

Eigen::Isometry3d planarPose(double x, double y, double yaw) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double c = std::cos(yaw);
  double s = std::sin(yaw);
  pose.linear() << c, -s, 0, s, c, 0, 0, 0, 1;
  pose.translation() = Eigen::Vector3d(x, y, 0.0);
  return pose;
}

double wrapAngle(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(angle + std::numbers::pi, kTwoPi);
  if (wrapped < 0) wrapped += kTwoPi;
  return wrapped - std::numbers::pi;
}

}  // namespace asymov::geometry
