#pragma once
// The one contact the hybrid search and the final check of trajectories allow between a robot
// and a resting object: the approach of a grasp, as the world file declares it per grasp
// (Grasp::approach, docs/world-format.md "Approach"). While the attachment frame of a robot is
// near a grasp of a resting object that has an approach (within the approach's `radius` of the
// frame pose that grasp needs, turned less than its `maxAngle` from it), the approach's touch
// links may touch the object: forks slide in under a pallet before it is lifted, and out after
// it was put down. Every other part of the robot, and anything it holds, must stay clear; a
// grasp without an approach lets nothing touch. It is a simplification: how the touching links
// pass the object (tines between the runners) is not checked inside that radius.
//
// The rule was once fixed here for the forklift example (1.5 m, 0.2 rad, the frame's link);
// the forklift worlds now state those values in their grasps.
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "geometry/collision.hpp"
#include "geometry/world.hpp"

namespace asymov::geometry {

// The links of `robot` allowed to touch `object` resting at `objectPose`, for the robot's link
// poses `linkPoses`; empty when the robot is near no grasp of it that has an approach.
std::vector<int> approachLinks(const World& world, RobotId robot, std::span<const Eigen::Isometry3d> linkPoses,
                               RobotId object, const Eigen::Isometry3d& objectPose);

// True when some grasp of `object` that `robot` can use has an approach (approachLinks may then
// allow contacts; otherwise it never does).
bool mayApproach(const World& world, RobotId robot, RobotId object);

// True when every pair of `report` is one of `links` of robot `robot` against object `object`.
bool onlyAllowedContacts(const CollisionReport& report, RobotId robot, std::span<const int> links, RobotId object);

}  // namespace asymov::geometry
