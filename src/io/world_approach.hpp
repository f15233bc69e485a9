#pragma once
// Reading the `approach` of a grasp in a world file (docs/world-format.md, "Approach"), for
// the world loader: the keys, their units and defaults, and the check that needs the robots
// (touch links that each robot able to use the grasp has), every error with file:line.
#include <span>

#include "geometry/world.hpp"
#include "io/yaml_reader.hpp"

namespace asymov::io::detail {

// The factors that turn the file's lengths and angles into metres and radians.
struct Units {
  double length = 1.0;
  double angle = 1.0;
};

// The approach of `grasp` (its name, frame and robot already read) from the grasp map `grasp`
// which has the key `approach`; `robots` are the robots read so far (all of them: robots come
// before objects).
geometry::GraspApproach readApproach(const yaml::Document& doc, const yaml::Map& graspMap, const Units& units,
                                     const geometry::Grasp& grasp, std::span<const geometry::RobotEntry> robots);

}  // namespace asymov::io::detail
