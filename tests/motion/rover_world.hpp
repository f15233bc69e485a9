#pragma once
// A geometry world built in code for the motion-geometry glue tests: a 10 x 6 m room with a
// wall across x = 5 and a door in it, a rectangular rover (0.6 x 0.4 m) on a planar base, and a
// movable crate.
#include <memory>
#include <string>
#include <vector>

#include "geometry/world.hpp"

namespace asymov::motion::test {

inline geometry::Shape box(double sx, double sy, double sz, double x, double y, double z) {
  geometry::Shape s;
  s.kind = geometry::Box{Eigen::Vector3d(sx, sy, sz)};
  s.pose.translation() = Eigen::Vector3d(x, y, z);
  return s;
}

// Door half-width `door / 2` around y = 3.
inline std::shared_ptr<const geometry::World> roverWorld(double door = 1.0) {
  geometry::WorldDescription d;
  d.name = "rover-room";
  d.workspace = Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 6, 2));
  geometry::StaticBody walls;
  walls.name = "walls";
  walls.shapes = {box(10, 0.2, 1, 5, -0.1, 0.5), box(10, 0.2, 1, 5, 6.1, 0.5), box(0.2, 6, 1, -0.1, 3, 0.5),
                  box(0.2, 6, 1, 10.1, 3, 0.5)};
  geometry::StaticBody wall;
  wall.name = "middle-wall";
  const double low = 3 - door / 2, high = 3 + door / 2;
  wall.shapes = {box(0.2, low, 1, 5, low / 2, 0.5), box(0.2, 6 - high, 1, 5, (6 + high) / 2, 0.5)};
  d.statics = {walls, wall};

  geometry::RobotDescription rover;
  rover.name = "rover";
  rover.links.push_back(geometry::Body{"chassis", {box(0.6, 0.4, 0.3, 0, 0, 0.15)}});
  geometry::Joint base;
  base.name = "base";
  base.type = geometry::JointType::kPlanar;
  base.parent = -1;
  base.child = 0;
  base.limits = {{0, 10}, {0, 6}};
  rover.joints.push_back(base);
  geometry::AttachmentFrame front;  // where a carried crate is held: ahead of the chassis
  front.name = "front";
  front.link = 0;
  front.pose.translation() = Eigen::Vector3d(0.3, 0, 0.3);
  rover.frames.push_back(front);
  geometry::RobotEntry roverEntry{geometry::Robot(rover), {1, 1, 0}, {}, {}};

  geometry::RobotDescription crate;
  crate.name = "crate";
  crate.controlled = false;
  crate.links.push_back(geometry::Body{"crate", {box(0.5, 0.5, 0.5, 0, 0, 0.25)}});
  geometry::Joint free;
  free.name = "base";
  free.type = geometry::JointType::kFree;
  free.parent = -1;
  free.child = 0;
  free.limits = {{0, 10}, {0, 6}, {0, 2}};
  crate.joints.push_back(free);
  geometry::RobotEntry crateEntry{geometry::Robot(crate), {8, 5, 0, 0, 0, 0}, {}, {}};
  d.robots = {roverEntry, crateEntry};
  return std::make_shared<const geometry::World>(std::move(d));
}

}  // namespace asymov::motion::test
