// The approach of an arm to a grasp node (GeometricModel::armApproach, addGraspNodes; a planar
// base's is GeometricModel::addApproach, in geometric_model.cpp): docs/world-format.md
// "Approach"; and a reach group's way from the approach back to the values its roadmap holds
// (withHeld, reachBack: docs/links-format.md, "Joint groups of a composition").
#include <stdexcept>

#include "hybrid/geometric_model.hpp"
#include "motion/cartesian_path.hpp"

namespace asymov::hybrid {

namespace geo = asymov::geometry;
using motion::Config;
using motion::NodeId;

std::optional<std::vector<Config>> GeometricModel::armApproach(Unit& T, Unit& F, const Config& q, geo::RobotId object,
                                                               int g) {
  // The gripper of an arm backs off `distance` along the approach direction (in its own frame at
  // the grasp) in a straight line, keeping its orientation (motion/cartesian_path.hpp: within
  // 1 mm and 0.005 rad of the line). The same configurations serve the way in without the
  // object (transit) and the lift with it (transfer): each is checked in both.
  const geo::World& w = world();
  const std::optional<geo::GraspApproach>& approach = w.grasps(object)[static_cast<std::size_t>(g)].approach;
  if (!approach || approach->distance <= 0.0) return std::vector<Config>{};
  const geo::Robot& robot = w.robot(T.robot.robot());
  if (robot.joints()[static_cast<std::size_t>(robot.baseJoint())].type == geo::JointType::kPlanar)
    return std::vector<Config>{};
  const std::optional<int> frame = w.graspFrame(T.robot.robot(), object, g);
  if (!frame) return std::vector<Config>{};
  const motion::FrameKinematics kinematics(robot, *frame);
  const Eigen::Vector3d out = kinematics.forward(q).linear() * approach->direction * approach->distance;
  // With a reach group (a mobile manipulator's arm), the group alone follows the line.
  const int reach = F.entity.valid() ? problem_->entity(F.entity).reachGroup : -1;
  const motion::MaskedKinematics armOnly(kinematics,
                                         reach >= 0 ? w.groupVariables(T.robot.robot(), reach) : std::vector<bool>{});
  motion::StraightLine line =
      motion::followStraightLine(reach >= 0 ? static_cast<const motion::KinematicModel&>(armOnly) : kinematics,
                                 *T.space, q, out);
  if (!line.ok()) return std::nullopt;
  for (Unit* u : {&T, &F})
    for (std::size_t k = 1; k < line.waypoints.size(); ++k)
      if (!u->validator->isValid(line.waypoints[k]) ||
          !u->validator->checkMotion(line.waypoints[k - 1], line.waypoints[k]))
        return std::nullopt;
  return std::move(line.waypoints);
}

std::optional<Config> GeometricModel::withHeld(const Unit& T, const EntityInfo& c, int grasp, Config q) const {
  if (T.held.empty()) return q;
  const std::vector<bool> reach =
      c.reachGroup >= 0 ? world().groupVariables(c.robot, c.reachGroup) : std::vector<bool>(q.size(), false);
  const geo::Robot& robot = world().robot(c.robot);
  const std::optional<int> frame = world().graspFrame(c.robot, c.load, grasp);
  const Eigen::Isometry3d before = robot.framePose(*frame, std::vector<double>(q.data(), q.data() + q.size()));
  for (const auto& [v, value] : T.held)
    if (!reach[static_cast<std::size_t>(v)]) q[v] = value;
  const Eigen::Isometry3d after = robot.framePose(*frame, std::vector<double>(q.data(), q.data() + q.size()));
  if ((after.translation() - before.translation()).norm() > 1e-6 ||
      !after.linear().isApprox(before.linear(), 1e-6))
    return std::nullopt;
  return q;
}

bool GeometricModel::reachBack(Unit& u, const EntityInfo& c, std::vector<Config>& way) const {
  const std::vector<bool> reach = world().groupVariables(c.robot, c.reachGroup);
  Config back = way.back();
  for (const auto& [v, value] : u.held)
    if (reach[static_cast<std::size_t>(v)]) back[v] = value;
  if (u.space->distance(back, way.back()) < 1e-9) return true;
  if (!u.validator->isValid(back) || !u.validator->checkMotion(way.back(), back)) return false;
  way.push_back(std::move(back));
  return true;
}

std::optional<std::pair<NodeId, NodeId>> GeometricModel::addGraspNodes(Unit& T, Unit& F, const Config& q,
                                                                       const std::vector<Config>& wayIn,
                                                                       const std::vector<Config>& wayOut,
                                                                       geo::RobotId object, int g) {
  if (wayIn.empty()) {
    motion::AddResult a = T.grower->addConfiguration(q);
    if (!a.ok()) return std::nullopt;
    motion::AddResult b = F.grower->addConfiguration(q);
    if (!b.ok()) return std::nullopt;
    addApproach(T, a.node, q, object, g);
    return std::pair{a.node, b.node};
  }
  // The way's far end joins the roadmap like any specific configuration; the way's other
  // nodes, the grasp node among them, are approach nodes (motion::NodeRole::kApproach): the
  // roadmap's growth never joins them to anything else, so that the grasp is reached along the
  // way only.
  auto chain = [&](Unit& u, const std::vector<Config>& way) {
    motion::AddResult end = u.grower->addConfiguration(way.back());
    if (!end.ok())
      throw std::logic_error("GeometricModel: the approach's end, checked free, was rejected by " + u.name + ": " +
                             end.failure);
    NodeId next = end.node;
    for (std::size_t k = way.size() - 1; k-- > 0;) {
      const NodeId n = u.roadmap->addNode(way[k], motion::NodeRole::kApproach);
      u.roadmap->addEdge(n, next);
      next = n;
    }
    return next;
  };
  const NodeId a = chain(T, wayIn);
  return std::pair{a, chain(F, wayOut)};
}

}  // namespace asymov::hybrid
