#pragma once
// Small helpers shared by the geometric model's translation units (geometric_model.cpp,
// geometric_model_placements.cpp); not part of its interface.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

namespace asymov::hybrid::detail {

// The yaw of a pose: the heading of its x axis in the world's xy plane.
inline double yawOf(const Eigen::Isometry3d& pose) {
  Eigen::Vector3d x = pose.linear().col(0);
  return std::atan2(x.y(), x.x());
}

// Is `surface` among `allowed` (empty: every surface is)?
inline bool surfaceAllowed(const std::vector<int>& allowed, int surface) {
  if (allowed.empty()) return true;
  return std::find(allowed.begin(), allowed.end(), surface) != allowed.end();
}

}  // namespace asymov::hybrid::detail
