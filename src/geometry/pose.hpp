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

}  // namespace asymov::geometry
