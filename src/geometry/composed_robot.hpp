#pragma once
// A composed robot: a robot holding objects, each at a fixed transform in one of the robot's
// attachment frames (the paper's robot composition). Its configuration is the holder's
// configuration; the held objects move with their frames. Checking a composed robot checks its
// loads too: against the static world, the other movable things, and the holder itself (except
// the link a load is attached to and that frame's touch links), and loads against each other.
//
// A ComposedRobot is a small value (a robot id and a short list of attachments) that names
// things of one World; building one is cheap, so the hybrid planner can make one per
// robot x object x grasp. A ComposedRobot without attachments is the robot alone.
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "geometry/world.hpp"

namespace asymov::geometry {

struct Attachment {
  RobotId object;
  int frame = 0;  // attachment frame of the holder robot
  Eigen::Isometry3d frameToObject = Eigen::Isometry3d::Identity();
  // Values some of the holder's variables take while it holds the load (a grasp's fingers,
  // Grasp::fingers): (variable index, value), whatever the configuration says.
  std::vector<std::pair<int, double>> holderValues = {};
  friend bool operator==(const Attachment& a, const Attachment& b) {
    return a.object == b.object && a.frame == b.frame && a.frameToObject.matrix() == b.frameToObject.matrix() &&
           a.holderValues == b.holderValues;
  }
};

class ComposedRobot {
 public:
  ComposedRobot() = default;
  // The robot alone.
  explicit ComposedRobot(RobotId robot) : robot_(robot) {}

  RobotId robot() const { return robot_; }
  std::span<const Attachment> attachments() const { return attachments_; }
  bool composed() const { return !attachments_.empty(); }
  bool holds(RobotId object) const;
  // True when `id` is the robot or one of its loads.
  bool involves(RobotId id) const { return id == robot_ || holds(id); }

  // This composition with one more load: `object` held at `frameToObject` in the holder's
  // attachment frame `frame`. Throws std::invalid_argument when `object` is not an object of
  // `world`, is already held, or the frame does not exist.
  ComposedRobot with(const World& world, int frame, RobotId object, const Eigen::Isometry3d& frameToObject) const;
  ComposedRobot with(const World& world, std::string_view frame, RobotId object,
                     const Eigen::Isometry3d& frameToObject) const;
  // With grasp number `grasp` of `object` (World::grasps), the grasp's fingers as holder
  // values; throws when the robot lacks its frame.
  ComposedRobot withGrasp(const World& world, RobotId object, int grasp) const;
  // True when some load sets holder values; then `holderConfiguration` gives the configuration
  // with them applied (what every collision check of this composed robot uses).
  bool setsHolderValues() const;
  void holderConfiguration(std::span<const double> q, std::vector<double>& out) const;
  // The same loads without holder values: checks then take the configuration's own values (the
  // post-processing's gripper steps, whose fingers move between open and the grasp's values).
  ComposedRobot withoutHolderValues() const;

  // World pose of load `attachment` given the holder's link poses.
  Eigen::Isometry3d loadPose(const World& world, std::size_t attachment,
                             std::span<const Eigen::Isometry3d> linkPoses) const;

  // "forklift-1" or "forklift-1+flat-box".
  std::string describe(const World& world) const;

  friend bool operator==(const ComposedRobot&, const ComposedRobot&) = default;

 private:
  RobotId robot_;
  std::vector<Attachment> attachments_;
};

}  // namespace asymov::geometry
