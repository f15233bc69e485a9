#include "io/links.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "geometry/pose.hpp"

namespace asymov::io {

Eigen::Vector3d basePlanar(const geometry::Robot& robot, std::span<const double> q) {
  if (q.size() != static_cast<std::size_t>(robot.variableCount()))
    throw std::invalid_argument("basePlanar: configuration of robot '" + robot.name() + "' has " +
                                std::to_string(q.size()) + " values, expected " +
                                std::to_string(robot.variableCount()));
  // The base link hangs from the world by the base joint alone: no need for the whole chain
  // (this runs for every node a position predicate tests).
  const int j = robot.baseJoint();
  const geometry::Joint& joint = robot.joints()[static_cast<std::size_t>(j)];
  const Eigen::Isometry3d pose = joint.origin * geometry::jointMotion(joint, q.data() + robot.firstVariable(j));
  Eigen::Vector3d rpy = geometry::rpyFromRotation(pose.linear());
  return {pose.translation().x(), pose.translation().y(), rpy.z()};
}

const char* roadTypeName(RoadType road) {
  switch (road) {
    case RoadType::kTransit: return "transit";
    case RoadType::kTransfer: return "transfer";
    case RoadType::kGraspPlacement: return "grasp-placement";
    case RoadType::kPlacement: return "placement";
  }
  return "?";
}

std::optional<RoadType> roadTypeFromName(const std::string& name) {
  for (RoadType r : {RoadType::kTransit, RoadType::kTransfer, RoadType::kGraspPlacement, RoadType::kPlacement})
    if (name == roadTypeName(r)) return r;
  return std::nullopt;
}

const char* positionKindName(PositionSpec::Kind kind) {
  switch (kind) {
    case PositionSpec::Kind::kInitial: return "initial";
    case PositionSpec::Kind::kAny: return "any";
    case PositionSpec::Kind::kConfiguration: return "configuration";
    case PositionSpec::Kind::kPose: return "pose";
    case PositionSpec::Kind::kRegion: return "region";
    case PositionSpec::Kind::kGraspPlacement: return "grasp-placement";
  }
  return "?";
}

bool PlanarRegion::contains(double x, double y, double yawValue) const {
  if (x < min.x() || x > max.x() || y < min.y() || y > max.y()) return false;
  if (!yaw) return true;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  auto wrap = [&](double a) { return a - kTwoPi * std::floor(a / kTwoPi); };  // [0, 2pi)
  double span = wrap(yaw->second - yaw->first);
  if (yaw->second - yaw->first >= kTwoPi) return true;
  return wrap(yawValue - yaw->first) <= span + 1e-12;
}

std::string LinksEffect::fact() const {
  std::string s = "(" + predicate;
  for (const auto& a : arguments) s += " " + a;
  return s + ")";
}

const LinksEntity* Links::findEntity(const std::string& name) const {
  for (const auto& e : entities)
    if (e.name == name) return &e;
  return nullptr;
}

const LinksComposition* Links::findComposition(const std::string& name) const {
  for (const auto& c : compositions)
    if (c.name == name) return &c;
  return nullptr;
}

const LinksPosition* Links::findPosition(const std::string& name) const {
  for (const auto& p : positions)
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<const LinksPosition*> Links::positionsOf(const std::string& entity) const {
  std::vector<const LinksPosition*> out;
  for (const auto& p : positions)
    if (p.entity == entity) out.push_back(&p);
  return out;
}

}  // namespace asymov::io
