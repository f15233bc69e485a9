#include "geometry/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_set>

#include "geometry/collision_geometry.hpp"
#include "geometry/pose.hpp"

namespace asymov::geometry {

Eigen::Isometry3d restingPose(const Eigen::Isometry3d& surfacePose, const Placement& placement, double u, double v,
                              double yaw) {
  Eigen::Isometry3d shift = planarPose(u, v, yaw);
  return surfacePose * shift * placement.offset;
}

Eigen::Isometry3d restingPose(const SupportSurface& surface, const Placement& placement, double u, double v,
                              double yaw) {
  return restingPose(surface.pose, placement, u, v, yaw);
}

bool restsOn(const Eigen::Isometry3d& surfacePose, const Eigen::Vector2d& size, const Placement& placement,
             const Eigen::Isometry3d& objectPose, double tolerance) {
  // The shift (u, v, 0) * Rz(yaw) of the object in the surface frame.
  const Eigen::Isometry3d local = surfacePose.inverse() * objectPose * placement.offset.inverse();
  const Eigen::Vector3d t = local.translation();
  if (std::abs(t.z()) > tolerance) return false;
  if (std::abs(t.x()) > size.x() / 2 + tolerance || std::abs(t.y()) > size.y() / 2 + tolerance) return false;
  return local.linear().col(2).z() > 1.0 - 1e-4;  // no tilt: a turn about the normal only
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
    const bool onStatic = s.body.valid() && s.body.index() < d_.statics.size();
    const bool onObject = s.object.valid() && s.object.index() < d_.robots.size() &&
                          !d_.robots[s.object.index()].robot.controlled();
    if (onStatic == onObject) fail("support surface '" + s.name + "' is on no static body or object");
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
        else if (d_.surfaces[static_cast<std::size_t>(s)].onObject() &&
                 &d_.robots[d_.surfaces[static_cast<std::size_t>(s)].object.index()] == &e)
          fail("object '" + name + "' cannot rest on its own surface '" + d_.surfaces[static_cast<std::size_t>(s)].name +
               "'");
    }
  }
  touchLinks_.resize(d_.robots.size());
  for (std::size_t i = 0; i < d_.robots.size(); ++i)
    for (Grasp& g : d_.robots[i].grasps) touchLinks_[i].push_back(checkApproach(d_.robots[i].robot.name(), g));
  geometry_ = detail::buildCollisionGeometry(d_);
}

World::LinksByRobot World::checkApproach(const std::string& object, Grasp& grasp) const {
  LinksByRobot links(d_.robots.size());
  if (!grasp.approach) return links;
  GraspApproach& a = *grasp.approach;
  const std::string what = "object '" + object + "': grasp '" + grasp.name + "' approach";
  auto fail = [&](const std::string& text) { throw std::invalid_argument(what + ": " + text); };
  if (!a.direction.allFinite() || a.direction.norm() < 1e-9) fail("the direction is zero or not finite");
  a.direction.normalize();
  for (double v : {a.distance, a.radius, a.maxAngle})
    if (!(v >= 0.0) || !std::isfinite(v)) fail("the distance, radius and max angle must be finite and not negative");
  for (std::size_t r = 0; r < d_.robots.size(); ++r) {
    const Robot& robot = d_.robots[r].robot;
    if (!robot.controlled() || (grasp.robot.valid() && grasp.robot.index() != r)) continue;
    const std::optional<int> frame = robot.findFrame(grasp.frame);
    if (!frame) continue;
    std::vector<int>& mine = links[r];
    const AttachmentFrame& f = robot.frame(*frame);
    if (!a.touchLinks) {
      mine.push_back(f.link);
      mine.insert(mine.end(), f.touchLinks.begin(), f.touchLinks.end());
    } else {
      for (const std::string& name : *a.touchLinks) {
        const std::optional<int> link = robot.findLink(name);
        if (!link) fail("robot '" + robot.name() + "' has no link '" + name + "' (touch_links)");
        mine.push_back(*link);
      }
    }
    std::sort(mine.begin(), mine.end());
    mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
  }
  return links;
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

std::span<const int> World::approachTouchLinks(RobotId robot, RobotId object, int grasp) const {
  const std::vector<LinksByRobot>& byGrasp = touchLinks_.at(object.index());
  if (grasp < 0 || static_cast<std::size_t>(grasp) >= byGrasp.size())
    throw std::out_of_range("grasp index out of range");
  return byGrasp[static_cast<std::size_t>(grasp)].at(robot.index());
}

std::optional<RobotId> World::initialSupport(RobotId object) const {
  const Eigen::Isometry3d pose = robot(object).basePose(initialConfiguration(object));
  for (const Placement& pl : placements(object))
    for (int si : pl.surfaces) {
      const SupportSurface& surface = d_.surfaces[static_cast<std::size_t>(si)];
      if (!surface.onObject()) continue;
      const Eigen::Isometry3d under = robot(surface.object).basePose(initialConfiguration(surface.object));
      if (restsOn(surface.worldPose(under), surface.size, pl, pose)) return surface.object;
    }
  return std::nullopt;
}

WorldState World::initialState() const {
  WorldState state;
  for (const auto& e : d_.robots) state.configurations.push_back(e.initial);
  return state;
}

std::vector<bool> World::movingVariables(RobotId id) const {
  const RobotEntry& e = entry(id);
  if (!e.moves) return std::vector<bool>(static_cast<std::size_t>(e.robot.variableCount()), true);
  return groupVariables(id, *e.moves);
}

std::vector<bool> World::groupVariables(RobotId id, int group) const {
  const Robot& r = entry(id).robot;
  std::vector<bool> out(static_cast<std::size_t>(r.variableCount()), false);
  for (int j : r.groups()[static_cast<std::size_t>(group)].joints) {
    const int first = r.firstVariable(j);
    if (first < 0) continue;  // a mimic joint follows its leader
    for (int k = 0; k < jointVariableCount(r.joints()[static_cast<std::size_t>(j)].type); ++k)
      out[static_cast<std::size_t>(first + k)] = true;
  }
  return out;
}

}  // namespace asymov::geometry
