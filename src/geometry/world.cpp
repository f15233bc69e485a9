#include "geometry/world.hpp"

#include <cmath>
#include <stdexcept>
#include <unordered_set>

#include "geometry/collision_geometry.hpp"
#include "geometry/pose.hpp"

namespace asymov::geometry {

Eigen::Isometry3d restingPose(const SupportSurface& surface, const Placement& placement, double u, double v,
                              double yaw) {
  Eigen::Isometry3d shift = planarPose(u, v, yaw);
  return surface.pose * shift * placement.offset;
}

World::World(WorldDescription description) : d_(std::move(description)) {
  auto fail = [](const std::string& text) { throw std::invalid_argument(text); };
  if (d_.workspace.isEmpty() || !d_.workspace.min().allFinite() || !d_.workspace.max().allFinite())
    fail("the workspace bounds are empty or not finite");

  std::unordered_set<std::string> names;
  for (const auto& body : d_.statics) {
    if (body.name.empty()) fail("a static body has no name");
    if (!names.insert(body.name).second) fail("two things are named '" + body.name + "'");
    if (!body.pose.matrix().allFinite()) fail("static body '" + body.name + "': pose not finite");
    for (std::size_t s = 0; s < body.shapes.size(); ++s)
      validateShape(body.shapes[s], "static body '" + body.name + "', shape " + std::to_string(s));
  }
  for (std::size_t i = 0; i < d_.robots.size(); ++i) {
    const RobotEntry& e = d_.robots[i];
    const std::string& name = e.robot.name();
    if (!names.insert(name).second) fail("two things are named '" + name + "'");
    (e.robot.controlled() ? robotIds_ : objectIds_).push_back(RobotId(static_cast<int>(i)));
    if (!e.robot.withinLimits(e.initial))
      fail("'" + name + "': the initial configuration has the wrong size or is outside the limits");
  }
  std::unordered_set<std::string> surfaceNames;
  for (const auto& s : d_.surfaces) {
    if (!s.body.valid() || s.body.index() >= d_.statics.size())
      fail("support surface '" + s.name + "' is on no static body");
    if (!surfaceNames.insert(s.name).second) fail("two support surfaces are named '" + s.name + "'");
    if (!(s.size.x() >= 0 && s.size.y() >= 0) || !s.pose.matrix().allFinite())
      fail("support surface '" + s.name + "' has a negative size or a non-finite pose");
  }
  for (const RobotEntry& e : d_.robots) {
    const std::string& name = e.robot.name();
    if (e.robot.controlled() && (!e.grasps.empty() || !e.placements.empty()))
      fail("'" + name + "' is a robot: only objects have grasps and placements");
    for (const Grasp& g : e.grasps) {
      bool found = false;
      if (g.robot.valid()) {
        if (g.robot.index() >= d_.robots.size())
          fail("object '" + name + "': grasp '" + g.name + "' names an invalid robot");
        found = d_.robots[g.robot.index()].robot.findFrame(g.frame).has_value();
      } else {
        for (const RobotEntry& other : d_.robots)
          if (other.robot.controlled() && other.robot.findFrame(g.frame)) found = true;
      }
      if (!found) fail("object '" + name + "': grasp '" + g.name + "' uses frame '" + g.frame + "' that no robot has");
      if (!g.frameToObject.matrix().allFinite()) fail("object '" + name + "': grasp '" + g.name + "' is not finite");
    }
    for (const Placement& p : e.placements) {
      if (p.surfaces.empty()) fail("object '" + name + "': a placement has no surface");
      for (int s : p.surfaces)
        if (s < 0 || static_cast<std::size_t>(s) >= d_.surfaces.size())
          fail("object '" + name + "': a placement names an invalid surface");
    }
  }
  geometry_ = detail::buildCollisionGeometry(d_);
}

std::optional<BodyId> World::findStatic(std::string_view name) const {
  for (std::size_t i = 0; i < d_.statics.size(); ++i)
    if (d_.statics[i].name == name) return BodyId(static_cast<int>(i));
  return std::nullopt;
}

std::optional<int> World::findSurface(std::string_view name) const {
  for (std::size_t i = 0; i < d_.surfaces.size(); ++i)
    if (d_.surfaces[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<RobotId> World::findRobot(std::string_view name) const {
  for (std::size_t i = 0; i < d_.robots.size(); ++i)
    if (d_.robots[i].robot.name() == name) return RobotId(static_cast<int>(i));
  return std::nullopt;
}

std::optional<int> World::graspFrame(RobotId robot, RobotId object, int grasp) const {
  auto gs = grasps(object);
  if (grasp < 0 || static_cast<std::size_t>(grasp) >= gs.size()) throw std::out_of_range("grasp index out of range");
  const Grasp& g = gs[static_cast<std::size_t>(grasp)];
  if (g.robot.valid() && g.robot != robot) return std::nullopt;
  return this->robot(robot).findFrame(g.frame);
}

WorldState World::initialState() const {
  WorldState state;
  for (const auto& e : d_.robots) state.configurations.push_back(e.initial);
  return state;
}

}  // namespace asymov::geometry
