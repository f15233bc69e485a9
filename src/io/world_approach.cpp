#include "io/world_approach.hpp"

#include <sstream>
#include <string>
#include <vector>

namespace asymov::io::detail {

namespace {

using geometry::GraspApproach;
using geometry::Robot;

double notNegative(const yaml::Document& doc, const YAML::Node& n, const std::string& what) {
  const double v = doc.number(n, what);
  if (v < 0) {
    std::ostringstream got;
    got << v;
    doc.fail(n, what + " must not be negative, got " + got.str());
  }
  return v;
}

std::string linkList(const Robot& robot) {
  std::string list;
  for (const auto& l : robot.links()) list += (list.empty() ? "" : ", ") + l.name;
  return list;
}

// Every robot that can use `grasp` must have the touch links named.
void checkRobots(const yaml::Document& doc, const yaml::Map& m, const GraspApproach& a, const geometry::Grasp& grasp,
                 std::span<const geometry::RobotEntry> robots) {
  const std::string what = "grasp '" + grasp.name + "' approach";
  const std::vector<YAML::Node> linkNodes = doc.sequence(m.get("touch_links"), what + " touch_links", true);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const Robot& robot = robots[i].robot;
    if (!robot.controlled() || (grasp.robot.valid() && grasp.robot.index() != i)) continue;
    if (!robot.findFrame(grasp.frame)) continue;
    for (std::size_t k = 0; k < linkNodes.size(); ++k)
      if (!robot.findLink((*a.touchLinks)[k]))
        doc.fail(linkNodes[k], what + " touch_links names link '" + (*a.touchLinks)[k] + "' which robot '" +
                                   robot.name() + "' does not have (its links: " + linkList(robot) + ")");
  }
}

}  // namespace

GraspApproach readApproach(const yaml::Document& doc, const yaml::Map& graspMap, const Units& units,
                           const geometry::Grasp& grasp, std::span<const geometry::RobotEntry> robots) {
  const std::string what = "grasp '" + grasp.name + "' approach";
  yaml::Map m(doc, graspMap.get("approach"), what, {"direction", "distance", "touch_links", "radius", "max_angle"});
  GraspApproach a;
  const YAML::Node& direction = m.require("direction");
  const std::vector<double> d = doc.numbers(direction, what + " direction", 3);
  a.direction = Eigen::Vector3d(d[0], d[1], d[2]);
  if (a.direction.norm() < 1e-9) doc.fail(direction, what + ": the direction is zero");  // the World normalises it
  a.distance = notNegative(doc, m.require("distance"), what + " distance") * units.length;
  a.radius = m.has("radius") ? notNegative(doc, m.get("radius"), what + " radius") * units.length : a.distance;
  if (m.has("max_angle")) a.maxAngle = notNegative(doc, m.get("max_angle"), what + " max_angle") * units.angle;
  if (m.has("touch_links")) {
    a.touchLinks.emplace();
    for (const auto& t : doc.sequence(m.get("touch_links"), what + " touch_links"))
      a.touchLinks->push_back(doc.string(t, what + " touch_links"));
  }
  checkRobots(doc, m, a, grasp, robots);
  return a;
}

}  // namespace asymov::io::detail
