#pragma once
// Raw FCL collision checks on a scene's shapes, without our layers: the static boxes in FCL's
// dynamic AABB tree broadphase, the rover's box moved to precomputed transforms. The reference
// rate for the collision checks of our planning loop.
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "scenes.hpp"

namespace asymov::bench {

struct RawRate {
  double checksPerSecond = 0.0;
  double collidingFraction = 0.0;
};

// `poses` are rover poses (world frame); each is checked `repeats` times.
RawRate rawFclRate(const Scene& scene, const std::vector<Eigen::Isometry3d>& poses, int repeats);

}  // namespace asymov::bench
