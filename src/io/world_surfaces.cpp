#include "io/world_surfaces.hpp"

#include <optional>
#include <sstream>

#include "geometry/shape.hpp"

namespace asymov::io::detail {

using namespace asymov::geometry;
using yaml::Map;

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The top face of `box` as a surface frame (its centre, z up) and its extent.
void topOf(const Eigen::AlignedBox3d& box, SupportSurface& surface) {
  surface.pose.translation() = Eigen::Vector3d(box.center().x(), box.center().y(), box.max().z());
  surface.size = Eigen::Vector2d(box.sizes().x(), box.sizes().y());
}

// The surfaces of object world.robots[r]: those it declares, else its implicit top, added on
// first use.
std::vector<int> objectSurfaces(std::size_t r, WorldDescription& world) {
  const RobotId id(static_cast<int>(r));
  std::vector<int> out;
  for (std::size_t i = 0; i < world.surfaces.size(); ++i)
    if (world.surfaces[i].object == id) out.push_back(static_cast<int>(i));
  if (!out.empty()) return out;
  world.surfaces.push_back(implicitTop(world.robots[r].robot, id));
  out.push_back(static_cast<int>(world.surfaces.size() - 1));
  return out;
}

}  // namespace

SupportSurface implicitTop(const Robot& object, RobotId id) {
  Eigen::AlignedBox3d box;
  for (const auto& shape : object.links().front().shapes) box.extend(shapeBounds(shape));
  SupportSurface top;
  top.name = object.name() + "/top";
  top.object = id;
  topOf(box, top);
  return top;
}

void readSurfaces(const yaml::Document& doc, const YAML::Node& list, const std::string& ownerName,
                  const SupportSurface& owner, const Eigen::Isometry3d& ownerPose, const std::string& what,
                  const Units& units, const PoseReader& readPose, Frames& frames, WorldDescription& world) {
  for (const auto& sn : doc.sequence(list, what + " surfaces", true)) {
    Map sm(doc, sn, "support surface", {"name", "pose", "size"});
    const YAML::Node& snName = sm.require("name");
    const std::string local = doc.string(snName, "surface name");
    if (local.find('/') != std::string::npos) doc.fail(snName, "surface name '" + local + "' must not contain '/'");
    SupportSurface surface = owner;
    surface.name = ownerName + "/" + local;
    if (frames.count(surface.name)) doc.fail(snName, "two surfaces are named '" + surface.name + "'");
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    if (sm.has("pose")) pose = readPose(sm.get("pose"), "surface '" + surface.name + "' pose");
    surface.pose = surface.onObject() ? pose : ownerPose * pose;
    const YAML::Node& size = sm.require("size");
    auto v = doc.numbers(size, "surface size", 2);
    for (std::size_t i = 0; i < 2; ++i)
      if (v[i] <= 0) doc.fail(size[i], "surface size must be positive, got " + num(v[i]));
    surface.size = Eigen::Vector2d(v[0], v[1]) * units.length;
    frames[surface.name] = ownerPose * pose;
    world.surfaces.push_back(surface);
  }
}

std::vector<int> surfacesNamed(const yaml::Document& doc, const YAML::Node& n, Frames& frames,
                               WorldDescription& world) {
  std::string s = doc.string(n, "a support surface");
  std::vector<int> out;
  if (s.find('/') != std::string::npos) {
    for (std::size_t i = 0; i < world.surfaces.size(); ++i)
      if (world.surfaces[i].name == s) out.push_back(static_cast<int>(i));
    if (out.empty()) doc.fail(n, "unknown support surface '" + s + "'");
    return out;
  }
  std::optional<std::size_t> body;
  for (std::size_t b = 0; b < world.statics.size(); ++b)
    if (world.statics[b].name == s) body = b;
  if (!body) {
    // A movable object: its declared surfaces, or its implicit top.
    for (std::size_t r = 0; r < world.robots.size(); ++r)
      if (!world.robots[r].robot.controlled() && world.robots[r].robot.name() == s) return objectSurfaces(r, world);
    doc.fail(n, "unknown static body or object '" + s + "' in placements");
  }
  for (std::size_t i = 0; i < world.surfaces.size(); ++i)
    if (world.surfaces[i].body.valid() && world.surfaces[i].body.index() == *body) out.push_back(static_cast<int>(i));
  if (!out.empty()) return out;
  // No declared surface: the top of the body's bounding box.
  const StaticBody& sb = world.statics[*body];
  Eigen::AlignedBox3d box;
  for (const auto& shape : sb.shapes) box.extend(transformBounds(shapeBounds(shape), sb.pose));
  SupportSurface top;
  top.name = sb.name + "/top";
  top.body = BodyId(static_cast<int>(*body));
  topOf(box, top);
  world.surfaces.push_back(top);
  frames[top.name] = top.pose;
  out.push_back(static_cast<int>(world.surfaces.size() - 1));
  return out;
}

}  // namespace asymov::io::detail
