#include "io/world_grasp_fingers.hpp"

#include <algorithm>
#include <optional>
#include <sstream>

namespace asymov::io::detail {

namespace {

using geometry::Joint;
using geometry::JointType;
using geometry::Robot;
using geometry::RobotEntry;

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Checks finger `name` = `value` (metres or radians) against robot `entry`; `key` and `valueNode`
// locate the messages.
void checkFinger(const yaml::Document& doc, const YAML::Node& key, const YAML::Node& valueNode, const std::string& name,
                 double value, double scale, const std::string& what, const RobotEntry& entry) {
  const Robot& robot = entry.robot;
  const std::optional<int> j = robot.findJoint(name);
  if (!j) doc.fail(key, what + ": robot '" + robot.name() + "', which can use this grasp, has no joint '" + name + "'");
  const Joint& joint = robot.joints()[static_cast<std::size_t>(*j)];
  if (joint.mimic)
    doc.fail(key, what + ": joint '" + name + "' of robot '" + robot.name() + "' mimics '" +
                      robot.joints()[static_cast<std::size_t>(joint.mimic->joint)].name +
                      "' and follows it; give the value of '" +
                      robot.joints()[static_cast<std::size_t>(joint.mimic->joint)].name + "'");
  if (joint.type != JointType::kPrismatic && joint.type != JointType::kRevolute)
    doc.fail(key, what + ": joint '" + name + "' of robot '" + robot.name() + "' is " +
                      geometry::jointTypeName(joint.type) + "; fingers are prismatic or revolute joints");
  if (!entry.moves)
    doc.fail(key, what + ": robot '" + robot.name() +
                      "' moves all its joints (no 'moves:' group), so joint '" + name +
                      "' is planned by the search; fingers are joints outside the group a robot moves");
  const geometry::JointGroup& group = robot.groups()[static_cast<std::size_t>(*entry.moves)];
  if (std::find(group.joints.begin(), group.joints.end(), *j) != group.joints.end())
    doc.fail(key, what + ": joint '" + name + "' is in the group '" + group.name + "' that robot '" + robot.name() +
                      "' moves; fingers are joints outside it");
  const geometry::Variable& var = robot.variables()[static_cast<std::size_t>(robot.firstVariable(*j))];
  if (var.kind != geometry::VariableKind::kWrappingAngle && (value < var.lower - 1e-9 || value > var.upper + 1e-9))
    doc.fail(valueNode, what + ": the value " + num(value / scale) + " of '" + name + "' is outside its limits [" +
                            num(var.lower / scale) + ", " + num(var.upper / scale) + "] (robot '" + robot.name() +
                            "')");
}

}  // namespace

std::vector<std::pair<std::string, double>> readFingers(const yaml::Document& doc, const YAML::Node& fingers,
                                                        const Units& units, const geometry::Grasp& grasp,
                                                        std::span<const RobotEntry> robots) {
  const std::string what = "grasp '" + grasp.name + "' fingers";
  if (!fingers.IsMap() || fingers.size() == 0)
    doc.fail(fingers, "expected a map from joint names to values for " + what + ", got " +
                          (fingers.IsMap() ? std::string("an empty map") : yaml::Document::kindOf(fingers)));
  std::vector<std::pair<std::string, double>> out;
  for (const auto& kv : fingers) {
    const std::string name = doc.string(kv.first, "a joint name in " + what);
    for (const auto& [other, value] : out)
      if (other == name) doc.fail(kv.first, "duplicate key '" + name + "' in " + what);
    const double raw = doc.number(kv.second, what + " value of '" + name + "'");
    // Every robot that can use the grasp (its frame was checked before: there is one).
    std::optional<bool> angular;
    std::string first;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const Robot& robot = robots[i].robot;
      if (!robot.controlled() || (grasp.robot.valid() && grasp.robot.index() != i)) continue;
      if (!robot.findFrame(grasp.frame)) continue;
      const std::optional<int> j = robot.findJoint(name);
      const bool revolute = j && robot.joints()[static_cast<std::size_t>(*j)].type == JointType::kRevolute;
      if (angular && *angular != revolute)
        doc.fail(kv.first, what + ": joint '" + name + "' is revolute in one robot that can use this grasp ('" +
                               (revolute ? robot.name() : first) + "') and not in another ('" +
                               (revolute ? first : robot.name()) + "'): its value has no single unit");
      angular = revolute;
      first = robot.name();
      const double scale = revolute ? units.angle : units.length;
      checkFinger(doc, kv.first, kv.second, name, raw * scale, scale, what, robots[i]);
    }
    if (!angular) doc.fail(kv.first, what + ": no robot can use this grasp");
    out.emplace_back(name, raw * (*angular ? units.angle : units.length));
  }
  return out;
}

}  // namespace asymov::io::detail
