#include "geometry/contact.hpp"

#include <algorithm>

namespace asymov::geometry {

std::vector<int> approachLinks(const World& world, RobotId robot, std::span<const Eigen::Isometry3d> linkPoses,
                               RobotId object, const Eigen::Isometry3d& objectPose) {
  std::vector<int> links;
  const Robot& r = world.robot(robot);
  const auto grasps = world.grasps(object);
  for (std::size_t g = 0; g < grasps.size(); ++g) {
    const std::optional<GraspApproach>& rule = grasps[g].approach;
    if (!rule) continue;
    std::optional<int> frame = world.graspFrame(robot, object, static_cast<int>(g));
    if (!frame) continue;
    const Eigen::Isometry3d wanted = objectPose * grasps[g].frameToObject.inverse();
    const Eigen::Isometry3d actual = r.framePose(*frame, linkPoses);
    if ((wanted.translation() - actual.translation()).norm() > rule->radius) continue;
    const Eigen::AngleAxisd turn(wanted.linear().transpose() * actual.linear());
    if (std::abs(turn.angle()) > rule->maxAngle) continue;
    const std::span<const int> touch = world.approachTouchLinks(robot, object, static_cast<int>(g));
    links.insert(links.end(), touch.begin(), touch.end());
  }
  std::sort(links.begin(), links.end());
  links.erase(std::unique(links.begin(), links.end()), links.end());
  return links;
}

bool mayApproach(const World& world, RobotId robot, RobotId object) {
  const auto grasps = world.grasps(object);
  for (std::size_t g = 0; g < grasps.size(); ++g)
    if (grasps[g].approach && world.graspFrame(robot, object, static_cast<int>(g))) return true;
  return false;
}

bool onlyAllowedContacts(const CollisionReport& report, RobotId robot, std::span<const int> links, RobotId object) {
  auto allowed = [&](const CollisionPart& mine, const CollisionPart& other) {
    return mine.kind == CollisionPart::Kind::kRobot && mine.robot() == robot &&
           std::find(links.begin(), links.end(), mine.link) != links.end() &&
           other.kind == CollisionPart::Kind::kObject && other.robot() == object;
  };
  for (const CollisionPair& p : report.pairs)
    if (!allowed(p.a, p.b) && !allowed(p.b, p.a)) return false;
  return true;
}

}  // namespace asymov::geometry
