#include "fcl_raw.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>

#include <memory>
#include <stdexcept>
#include <variant>

#include "core/timer.hpp"

namespace asymov::bench {

namespace {
struct CallbackData {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  bool collided = false;
};

bool stopAtFirst(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* raw) {
  auto* data = static_cast<CallbackData*>(raw);
  data->result.clear();
  fcl::collide(a, b, data->request, data->result);
  if (data->result.isCollision()) data->collided = true;
  return data->collided;
}

std::shared_ptr<fcl::Boxd> fclBox(const geometry::Shape& s) {
  const auto* b = std::get_if<geometry::Box>(&s.kind);
  if (!b) throw std::invalid_argument("raw FCL bench: only boxes");
  return std::make_shared<fcl::Boxd>(b->size.x(), b->size.y(), b->size.z());
}
}  // namespace

RawRate rawFclRate(const Scene& scene, const std::vector<Eigen::Isometry3d>& poses, int repeats) {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> statics;
  std::vector<fcl::CollisionObjectd*> raw;
  for (const geometry::StaticBody& body : scene.world->staticBodies()) {
    if (!body.collides) continue;
    for (const geometry::Shape& s : body.shapes) {
      statics.push_back(std::make_unique<fcl::CollisionObjectd>(fclBox(s), body.pose * s.pose));
      raw.push_back(statics.back().get());
    }
  }
  fcl::DynamicAABBTreeCollisionManagerd manager;
  manager.registerObjects(raw);
  manager.setup();
  const geometry::Shape& roverShape = scene.world->robot(scene.rover).link(0).shapes.front();
  fcl::CollisionObjectd rover(fclBox(roverShape));
  const Eigen::Isometry3d local = roverShape.pose;
  RawRate rate;
  std::uint64_t colliding = 0, checks = 0;
  const Timer timer;
  for (int r = 0; r < repeats; ++r)
    for (const Eigen::Isometry3d& pose : poses) {
      rover.setTransform(pose * local);
      rover.computeAABB();
      CallbackData data;
      manager.collide(&rover, &data, &stopAtFirst);
      colliding += data.collided;
      ++checks;
    }
  rate.checksPerSecond = static_cast<double>(checks) / timer.seconds();
  rate.collidingFraction = static_cast<double>(colliding) / static_cast<double>(checks);
  return rate;
}

}  // namespace asymov::bench
