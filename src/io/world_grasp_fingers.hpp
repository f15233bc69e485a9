#pragma once
// Reading the `fingers` of a grasp in a world file (docs/world-format.md, "Fingers"): the values
// of the holding robot's finger joints while it holds the object, for the world loader. Every
// robot that can use the grasp is checked (the joint exists, takes one value of its own, is not
// in the group the robot moves, the value is within its limits); every error with file:line.
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "geometry/world.hpp"
#include "io/world_approach.hpp"
#include "io/yaml_reader.hpp"

namespace asymov::io::detail {

// The `fingers` map of grasp `grasp` (its name, frame and robot already read): joint name ->
// value (a length for a prismatic joint, an angle for a revolute one, in the file's units),
// returned in the file's order in metres and radians. `robots` are the robots read so far (all
// of them: robots come before objects).
std::vector<std::pair<std::string, double>> readFingers(const yaml::Document& doc, const YAML::Node& fingers,
                                                        const Units& units, const geometry::Grasp& grasp,
                                                        std::span<const geometry::RobotEntry> robots);

}  // namespace asymov::io::detail
