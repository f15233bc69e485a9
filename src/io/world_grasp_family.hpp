#pragma once
// Grasp families in a world file (docs/world-format.md, "Grasp families"): one grasp turned by
// a range of angles about an axis of the object and, optionally, slid along it, as the standard
// TAMP benchmark's files state continuous grasps. asymov keeps a family as that many fixed
// grasps, sampled evenly (each composed robot of a grasp has a roadmap of its own): the
// grasp∩placement sampler draws among them.
#include <vector>

#include "geometry/world.hpp"
#include "io/world_approach.hpp"
#include "io/yaml_reader.hpp"

namespace asymov::io::detail {

// The members of the family `family` (a grasp map's `family:` value) of grasp `grasp`, named
// "<name>-<k>" in order (k from 0): the object frame in the attachment frame is
// grasp.frameToObject * Rotation(axis, angle_i) * Translation(slide_j * axis), axis in the
// object frame, angles evenly over `angle` ([lo, hi]; a whole turn leaves out its end), slides
// evenly over `slide` ([lo, hi]); each member keeps the grasp's frame, robot, approach and
// fingers. Errors (a zero axis, counts below 1, lo > hi) at their lines.
std::vector<geometry::Grasp> expandGraspFamily(const yaml::Document& doc, const YAML::Node& family,
                                               const geometry::Grasp& grasp, const Units& units);

}  // namespace asymov::io::detail
