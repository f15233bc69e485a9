#include "geometry/composed_robot.hpp"

#include <algorithm>
#include <stdexcept>

namespace asymov::geometry {

bool ComposedRobot::holds(RobotId object) const {
  return std::any_of(attachments_.begin(), attachments_.end(), [&](const Attachment& a) { return a.object == object; });
}

ComposedRobot ComposedRobot::with(const World& world, int frame, RobotId object,
                                  const Eigen::Isometry3d& frameToObject) const {
  auto fail = [&](const std::string& text) { throw std::invalid_argument("cannot compose: " + text); };
  if (!robot_.valid() || robot_.value() < 0 || robot_.value() >= world.robotCount()) fail("no valid holder robot");
  if (!object.valid() || object.value() < 0 || object.value() >= world.robotCount()) fail("no valid object");
  const Robot& holder = world.robot(robot_);
  const Robot& load = world.robot(object);
  if (!load.isObject()) fail("'" + load.name() + "' is a robot, not an object");
  if (load.linkCount() != 1) fail("object '" + load.name() + "' has more than one link");
  if (involves(object)) fail("'" + load.name() + "' is already part of this composition");
  if (frame < 0 || frame >= static_cast<int>(holder.frames().size()))
    fail("'" + holder.name() + "' has no attachment frame " + std::to_string(frame));
  if (!frameToObject.matrix().allFinite()) fail("the grasp transform is not finite");
  ComposedRobot out = *this;
  out.attachments_.push_back(Attachment{object, frame, frameToObject});
  return out;
}

ComposedRobot ComposedRobot::with(const World& world, std::string_view frame, RobotId object,
                                  const Eigen::Isometry3d& frameToObject) const {
  if (!robot_.valid() || robot_.value() < 0 || robot_.value() >= world.robotCount())
    throw std::invalid_argument("cannot compose: no valid holder robot");
  auto index = world.robot(robot_).findFrame(frame);
  if (!index)
    throw std::invalid_argument("cannot compose: '" + world.robot(robot_).name() + "' has no attachment frame '" +
                                std::string(frame) + "'");
  return with(world, *index, object, frameToObject);
}

ComposedRobot ComposedRobot::withGrasp(const World& world, RobotId object, int grasp) const {
  auto frame = world.graspFrame(robot_, object, grasp);
  if (!frame)
    throw std::invalid_argument("cannot compose: '" + world.robot(robot_).name() + "' cannot use grasp " +
                                std::to_string(grasp) + " of '" + world.robot(object).name() + "'");
  const Grasp& g = world.grasps(object)[static_cast<std::size_t>(grasp)];
  ComposedRobot out = with(world, *frame, object, g.frameToObject);
  const Robot& holder = world.robot(robot_);
  for (const auto& [joint, value] : g.fingers) {
    // The world loader checked that each is a one-value joint of every robot using the grasp.
    const std::optional<int> j = holder.findJoint(joint);
    if (!j || holder.ownVariableCount(*j) != 1)
      throw std::invalid_argument("cannot compose: grasp '" + g.name + "' of '" + world.robot(object).name() +
                                  "' names finger '" + joint + "', not a one-value joint of '" + holder.name() + "'");
    out.attachments_.back().holderValues.emplace_back(holder.firstVariable(*j), value);
  }
  return out;
}

ComposedRobot ComposedRobot::withoutHolderValues() const {
  ComposedRobot out = *this;
  for (Attachment& a : out.attachments_) a.holderValues.clear();
  return out;
}

bool ComposedRobot::setsHolderValues() const {
  for (const Attachment& a : attachments_)
    if (!a.holderValues.empty()) return true;
  return false;
}

void ComposedRobot::holderConfiguration(std::span<const double> q, std::vector<double>& out) const {
  out.assign(q.begin(), q.end());
  for (const Attachment& a : attachments_)
    for (const auto& [variable, value] : a.holderValues) out.at(static_cast<std::size_t>(variable)) = value;
}

Eigen::Isometry3d ComposedRobot::loadPose(const World& world, std::size_t attachment,
                                          std::span<const Eigen::Isometry3d> linkPoses) const {
  const Attachment& a = attachments_.at(attachment);
  return world.robot(robot_).framePose(a.frame, linkPoses) * a.frameToObject;
}

std::string ComposedRobot::describe(const World& world) const {
  std::string out = world.robot(robot_).name();
  for (const auto& a : attachments_) out += "+" + world.robot(a.object).name();
  return out;
}

}  // namespace asymov::geometry
