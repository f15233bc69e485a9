#pragma once
// Private to the geometry layer (included by its .cpp files only): the FCL geometry of every
// shape of a world, built once when the World is built and shared by all CollisionCheckers.
#include <memory>
#include <vector>

#include <fcl/geometry/collision_geometry.h>

#include "geometry/world.hpp"

namespace asymov::geometry::detail {

using FclGeometry = std::shared_ptr<fcl::CollisionGeometryd>;

struct CollisionGeometryCache {
  std::vector<std::vector<FclGeometry>> statics;  // [body][shape]
  std::vector<std::vector<FclGeometry>> robots;   // [robot][flat shape]
};

std::shared_ptr<const CollisionGeometryCache> buildCollisionGeometry(const WorldDescription& d);

}  // namespace asymov::geometry::detail
