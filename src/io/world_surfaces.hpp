#pragma once
// Support surfaces in a world file (docs/world-format.md, "Static bodies" and "Stacking"), for
// the world loader: the `surfaces` of a static body or an object, the implicit `top` of either,
// and the surfaces a placement's `on` names, every error with file:line.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "geometry/world.hpp"
#include "io/world_approach.hpp"
#include "io/yaml_reader.hpp"

namespace asymov::io::detail {

// Reads a pose without relative_to (the loader's own reader).
using PoseReader = std::function<Eigen::Isometry3d(const YAML::Node&, const std::string& what)>;
using Frames = std::map<std::string, Eigen::Isometry3d>;

// The implicit top of an object: the top face of the bounding box of its shapes, in its frame.
geometry::SupportSurface implicitTop(const geometry::Robot& object, geometry::RobotId id);

// Appends the surfaces of `list` (a `surfaces:` sequence, may be undefined) to `world`: those of
// a static body (`owner.body` valid: poses then in the world) or of an object (`owner.object`
// valid: poses in the object frame). Each is also a frame for relative_to in `frames`, where its
// owner is at first (`ownerPose`).
void readSurfaces(const yaml::Document& doc, const YAML::Node& list, const std::string& ownerName,
                  const geometry::SupportSurface& owner, const Eigen::Isometry3d& ownerPose, const std::string& what,
                  const Units& units, const PoseReader& readPose, Frames& frames, geometry::WorldDescription& world);

// The surfaces that one entry of a placement's `on` names: `body/surface`, a static body (its
// surfaces, else its implicit top, added then) or a movable object (likewise).
std::vector<int> surfacesNamed(const yaml::Document& doc, const YAML::Node& n, Frames& frames,
                               geometry::WorldDescription& world);

}  // namespace asymov::io::detail
