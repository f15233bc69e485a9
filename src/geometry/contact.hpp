#pragma once
// Forks under a pallet: the one contact the hybrid search and the final check of trajectories
// allow between a robot and a resting object. While the attachment frame of a robot is near a
// grasp of a resting object (within `radius` metres of the frame pose that grasp needs, turned
// less than `maxAngle` from it), the link carrying that frame and the frame's touch links may
// touch the object: the tines slide in under the load (resting on them at the grasp) before it
// is lifted, and out after it was put down. Every other part of the robot, and anything it
// holds, must stay clear. It is a simplification: how the tines pass between the runners is
// not checked inside that radius.
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "geometry/collision.hpp"
#include "geometry/world.hpp"

namespace asymov::geometry {

struct ApproachRule {
  double radius = 1.5;    // metres between the frame's position and the grasp's
  double maxAngle = 0.2;  // radians between their orientations
};

// The links of `robot` allowed to touch `object` resting at `objectPose`, for the robot's link
// poses `linkPoses`; empty when the robot is near no grasp of it.
std::vector<int> approachLinks(const World& world, RobotId robot, std::span<const Eigen::Isometry3d> linkPoses,
                               RobotId object, const Eigen::Isometry3d& objectPose, const ApproachRule& rule);

// True when every pair of `report` is one of `links` of robot `robot` against object `object`.
bool onlyAllowedContacts(const CollisionReport& report, RobotId robot, std::span<const int> links, RobotId object);

}  // namespace asymov::geometry
