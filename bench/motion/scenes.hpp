#pragma once
// The benchmark's scenes: a 10 x 10 m room with a rectangular rover (0.6 x 0.4 x 0.3 m) on a
// planar base (x, y, yaw), checked by the geometry layer (FCL).
//   open       the empty room
//   cluttered  twelve boxes of furniture
//   narrow     a wall across x = 5 whose only gap is 0.48 m wide: 1.2 times the rover's width
#include <memory>
#include <string>
#include <vector>

#include "geometry/world.hpp"
#include "motion/config_space.hpp"

namespace asymov::bench {

struct Scene {
  std::string name;
  std::shared_ptr<const geometry::World> world;
  geometry::RobotId rover;
  motion::Config start;
  motion::Config goal;
};

inline geometry::Shape box(double sx, double sy, double sz, double x, double y, double z = -1) {
  geometry::Shape s;
  s.kind = geometry::Box{Eigen::Vector3d(sx, sy, sz)};
  s.pose.translation() = Eigen::Vector3d(x, y, z < 0 ? sz / 2 : z);
  return s;
}

inline motion::Config se2(double x, double y, double yaw) {
  motion::Config q(3);
  q << x, y, yaw;
  return q;
}

inline constexpr double kRoverLength = 0.6;
inline constexpr double kRoverWidth = 0.4;

inline Scene makeScene(const std::string& name) {
  geometry::WorldDescription d;
  d.name = name;
  d.workspace = Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 10, 2));
  geometry::StaticBody walls;
  walls.name = "outer-walls";
  walls.shapes = {box(10.4, 0.2, 1, 5, -0.1), box(10.4, 0.2, 1, 5, 10.1), box(0.2, 10, 1, -0.1, 5),
                  box(0.2, 10, 1, 10.1, 5)};
  d.statics.push_back(walls);
  Scene scene;
  scene.name = name;
  scene.start = se2(1, 1, 0);
  scene.goal = se2(9, 9, 1.5707963267948966);
  if (name == "cluttered") {
    geometry::StaticBody furniture;
    furniture.name = "furniture";
    furniture.shapes = {box(1.5, 0.6, 0.8, 2.5, 2.2), box(0.6, 2.0, 0.8, 1.5, 5.5), box(2.0, 0.6, 0.8, 5.0, 1.2),
                        box(0.8, 0.8, 0.8, 4.5, 4.0), box(1.2, 1.2, 0.8, 7.5, 3.0), box(0.6, 2.5, 0.8, 3.3, 7.5),
                        box(2.5, 0.6, 0.8, 6.0, 6.2), box(0.8, 0.8, 0.8, 8.8, 5.5), box(1.0, 1.0, 0.8, 5.2, 8.8),
                        box(0.6, 1.8, 0.8, 7.6, 8.3), box(1.4, 0.5, 0.8, 1.2, 8.8), box(0.5, 0.5, 0.8, 9.2, 1.2)};
    d.statics.push_back(furniture);
  } else if (name == "narrow") {
    const double gap = 1.2 * kRoverWidth, low = 5 - gap / 2, high = 5 + gap / 2;
    geometry::StaticBody wall;
    wall.name = "wall";
    wall.shapes = {box(0.2, low, 1, 5, low / 2), box(0.2, 10 - high, 1, 5, (10 + high) / 2)};
    d.statics.push_back(wall);
  } else if (name != "open") {
    throw std::invalid_argument("unknown scene " + name);
  }
  geometry::RobotDescription rover;
  rover.name = "rover";
  rover.links.push_back(geometry::Body{"chassis", {box(kRoverLength, kRoverWidth, 0.3, 0, 0, 0.15)}});
  geometry::Joint base;
  base.name = "base";
  base.type = geometry::JointType::kPlanar;
  base.parent = -1;
  base.child = 0;
  base.limits = {{0, 10}, {0, 10}};
  rover.joints.push_back(base);
  d.robots.push_back(geometry::RobotEntry{geometry::Robot(rover), {1, 1, 0}, {}, {}});
  scene.world = std::make_shared<const geometry::World>(std::move(d));
  scene.rover = *scene.world->findRobot("rover");
  return scene;
}

}  // namespace asymov::bench
