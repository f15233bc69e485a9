#pragma once
// Which world a kept roadmap is true in (kept_roadmaps.hpp): hashes of everything the validity
// of its nodes, edges and verdicts depends on, in four parts so that a mismatch can say what
// differs. Geometry only: names of static bodies, colours, visuals, source lines, velocity
// limits and the objects' initial poses are left out (roadmaps do not depend on them); the
// robots' initial configurations count only for the values their motions never move.
#include <cstdint>
#include <optional>
#include <string>

namespace asymov::hybrid {

class HybridProblem;
struct GeometricOptions;

struct WorldFingerprint {
  std::uint64_t staticWorld = 0;   // the workspace, the static bodies (shapes, poses, collides), the support surfaces
  std::uint64_t robots = 0;        // every robot and object: links, shapes, joints and limits, frames, groups, what
                                   // moves and the fixed values of what does not, grasps, placements
  std::uint64_t compositions = 0;  // the links' robots and compositions: names, robots, loads, grasps, reach, carry
  std::uint64_t validity = 0;      // resolution, fine resolution, certification, the version of these rules
  friend bool operator==(const WorldFingerprint&, const WorldFingerprint&) = default;
};

WorldFingerprint fingerprintOf(const HybridProblem& problem, const GeometricOptions& options);
// The parts that differ, in words ("the static world (...)"), joined by "; "; empty when equal.
std::string fingerprintDifference(const WorldFingerprint& kept, const WorldFingerprint& now);

// 16 lower-case hexadecimal digits, and back (nullopt unless exactly that).
std::string toHex(std::uint64_t value);
std::optional<std::uint64_t> fromHex(const std::string& text);

}  // namespace asymov::hybrid
