#pragma once
// Small worlds built in code for the geometry tests (no file loading involved).
#include <memory>
#include <string>
#include <vector>

#include "geometry/pose.hpp"
#include "geometry/world.hpp"

namespace asymov::geometry::testing {

inline Shape box(double sx, double sy, double sz, Eigen::Vector3d at = Eigen::Vector3d::Zero(), std::string name = "") {
  Shape s;
  s.kind = Box{Eigen::Vector3d(sx, sy, sz)};
  s.pose.translation() = at;
  s.name = std::move(name);
  return s;
}

inline Shape sphere(double r, Eigen::Vector3d at = Eigen::Vector3d::Zero()) {
  Shape s;
  s.kind = Sphere{r};
  s.pose.translation() = at;
  return s;
}

inline Shape cylinder(double r, double length, Eigen::Vector3d at = Eigen::Vector3d::Zero()) {
  Shape s;
  s.kind = Cylinder{r, length};
  s.pose.translation() = at;
  return s;
}

inline StaticBody staticBody(std::string name, std::vector<Shape> shapes,
                             Eigen::Vector3d at = Eigen::Vector3d::Zero()) {
  StaticBody b;
  b.name = std::move(name);
  b.shapes = std::move(shapes);
  b.pose.translation() = at;
  return b;
}

// A one-link robot on a planar base (x, y, yaw) in [-10, 10]^2.
inline RobotDescription planarRobot(std::string name, std::vector<Shape> shapes, bool controlled = true) {
  RobotDescription r;
  r.name = std::move(name);
  r.controlled = controlled;
  r.links.push_back(Body{"body", std::move(shapes)});
  Joint j;
  j.name = "base";
  j.type = JointType::kPlanar;
  j.parent = -1;
  j.child = 0;
  j.limits = {{-10, 10}, {-10, 10}};
  r.joints.push_back(j);
  return r;
}

// A one-link object on a free base (x, y, z, roll, pitch, yaw).
inline RobotDescription freeObject(std::string name, std::vector<Shape> shapes) {
  RobotDescription r;
  r.name = name;
  r.controlled = false;
  r.links.push_back(Body{name, std::move(shapes)});
  Joint j;
  j.name = "base";
  j.type = JointType::kFree;
  j.parent = -1;
  j.child = 0;
  j.limits = {{-10, 10}, {-10, 10}, {-10, 10}};
  r.joints.push_back(j);
  return r;
}

// A planar arm of revolute joints about z at height 0, links of the given lengths along x, each a
// box of width `width`; with a "tip" attachment frame at the end of the last link.
inline RobotDescription planarArm(std::string name, std::vector<double> lengths, double width = 0.1,
                                  bool withShapes = true) {
  RobotDescription r;
  r.name = std::move(name);
  r.links.push_back(Body{"base", {}});
  Joint mount;
  mount.name = "mount";
  mount.type = JointType::kFixed;
  mount.parent = -1;
  mount.child = 0;
  r.joints.push_back(mount);
  double previous = 0.0;
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    Body link{"link" + std::to_string(i + 1), {}};
    if (withShapes) link.shapes.push_back(box(lengths[i], width, width, Eigen::Vector3d(lengths[i] / 2, 0, 0)));
    r.links.push_back(link);
    Joint j;
    j.name = "joint" + std::to_string(i + 1);
    j.type = JointType::kRevolute;
    j.parent = static_cast<int>(i);
    j.child = static_cast<int>(i + 1);
    j.origin.translation() = Eigen::Vector3d(previous, 0, 0);
    j.axis = Eigen::Vector3d::UnitZ();
    r.joints.push_back(j);
    previous = lengths[i];
  }
  AttachmentFrame tip;
  tip.name = "tip";
  tip.link = static_cast<int>(lengths.size());
  tip.pose.translation() = Eigen::Vector3d(lengths.back(), 0, 0);
  r.frames.push_back(tip);
  return r;
}

// A small forklift: a 1 m chassis cube on a planar base, a mast fixed at its front (x 0.5 ..
// 0.6), a fork plate on a prismatic lift along z with limits [lower, upper], 0.1 m in front of
// the mast (x 0.7 .. 1.7 at height 0.1 + lift) and a "fork" frame on the plate's top.
inline RobotDescription liftRobot(std::string name, double lower = 0.0, double upper = 1.0) {
  RobotDescription r = planarRobot(std::move(name), {box(1, 1, 1, Eigen::Vector3d(0, 0, 0.5))});
  r.links[0].name = "chassis";
  r.links.push_back(Body{"mast", {box(0.1, 0.8, 2, Eigen::Vector3d(0.05, 0, 1))}});
  r.links.push_back(Body{"forks", {box(1, 0.8, 0.05, Eigen::Vector3d(0.6, 0, 0.025))}});
  auto joint = [](const char* name, JointType type, int parent, Eigen::Vector3d at) {
    Joint j;
    j.name = name;
    j.type = type;
    j.parent = parent;
    j.child = parent + 1;
    j.origin.translation() = at;
    return j;
  };
  r.joints.push_back(joint("mast", JointType::kFixed, 0, Eigen::Vector3d(0.5, 0, 0)));
  r.joints.push_back(joint("lift", JointType::kPrismatic, 1, Eigen::Vector3d(0.1, 0, 0.1)));
  r.joints.back().limits = {{lower, upper}};  // along z, the default axis
  AttachmentFrame fork;
  fork.name = "fork";
  fork.link = 2;
  fork.pose.translation() = Eigen::Vector3d(0.6, 0, 0.05);
  r.frames.push_back(fork);
  return r;
}

inline WorldDescription emptyWorld() {
  WorldDescription d;
  d.name = "test";
  d.workspace = Eigen::AlignedBox3d(Eigen::Vector3d(-10, -10, -10), Eigen::Vector3d(10, 10, 10));
  return d;
}

inline RobotEntry entry(RobotDescription r, std::vector<double> initial = {}) {
  Robot robot(std::move(r));
  if (initial.empty()) initial = robot.neutralConfiguration();
  return RobotEntry{std::move(robot), std::move(initial), {}, {}};
}

}  // namespace asymov::geometry::testing
