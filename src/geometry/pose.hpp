#pragma once
// Small pose helpers shared by the geometry layer and its users.
//
// Orientation convention everywhere in asymov: roll-pitch-yaw about the fixed x, y, z axes,
// applied in that order, i.e. R = Rz(yaw) * Ry(pitch) * Rx(roll) (the URDF convention).
#include <Eigen/Geometry>

namespace asymov::geometry {

Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw);
// Inverse of rotationFromRpy, with pitch in [-pi/2, pi/2] and roll, yaw in [-pi, pi].
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& rotation);

// Translation then rotation: the pose whose origin is `xyz` and orientation is `rpy`.
Eigen::Isometry3d poseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);
Eigen::Isometry3d poseFromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw);
// Pose in the x-y plane: translation (x, y, 0) then rotation yaw about z.
Eigen::Isometry3d planarPose(double x, double y, double yaw);

// Angle wrapped into [-pi, pi).
double wrapAngle(double angle);

// out = a * b for rigid transforms, on the rotation block and the translation only, written
// out on the column-major 4x4 storage (Eigen's Isometry product, and its block products, were
// out-of-line calls: a quarter of the instructions of a collision check once the broadphase
// was cheap). `out` may alias neither input.
inline void composeRigid(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, Eigen::Isometry3d& out) {
  const double* A = a.data();
  const double* B = b.data();
  double* O = out.data();
  for (int c = 0; c < 4; ++c) {
    const double b0 = B[4 * c], b1 = B[4 * c + 1], b2 = B[4 * c + 2];
    for (int r = 0; r < 3; ++r) O[4 * c + r] = A[r] * b0 + A[4 + r] * b1 + A[8 + r] * b2;
    O[4 * c + 3] = 0.0;
  }
  for (int r = 0; r < 3; ++r) O[12 + r] += A[12 + r];
  O[15] = 1.0;
}

}  // namespace asymov::geometry
