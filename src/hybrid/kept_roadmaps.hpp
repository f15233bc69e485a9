#pragma once
// Roadmaps kept across problems (`asymov solve --roadmaps FILE`, docs/roadmaps-format.md): what
// the geometric model learnt in one world that stays true in every problem of that world, as
// plain data, and its file. Every roadmap of the model (nodes, their growth roles, edges), the
// verdicts of lazy validation by obstacle key (the static world checked finely, and the robots
// and objects at poses: a key names a body at a pose, whatever the problem), the edges proven
// free of the static world or condemned, and the placements sampled on static surfaces with
// their grasp∩placement records. GeometricModel::kept() makes it, GeometricOptions::kept gives
// it to a new model; the fingerprint (world_fingerprint.hpp) says which world it is true in.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hybrid/world_fingerprint.hpp"
#include "motion/lazy_validation.hpp"

namespace asymov::hybrid {

// The format version this asymov reads and writes.
inline constexpr int kKeptRoadmapsVersion = 1;

struct KeptVerdicts {
  std::uint64_t key = 0;  // motion::Obstacle::key
  motion::KnownVerdicts verdicts;
};

struct KeptRoadmap {
  std::string name;  // Unit::name
  std::size_t dimension = 0;
  std::vector<std::vector<double>> nodes;
  std::vector<motion::NodeRole> roles;  // per node
  struct Edge {
    std::int32_t a = 0, b = 0;
    double cost = 0.0;
  };
  std::vector<Edge> edges;
  std::vector<KeptVerdicts> verdicts;              // by key, sorted
  std::vector<std::int32_t> certified, condemned;  // edges (Unit::certifiedEdges, condemnedEdges), sorted
};

// A placement on a static surface (PlacementRecord with support -1 and a surface).
struct KeptPlacement {
  int objectIndex = -1;           // index into World::objectIds()
  std::array<double, 12> pose{};  // the object's pose: the rotation's rows, each followed by the translation's
  int surface = -1;               // index into World::surfaces()
};

// A grasp∩placement record of a kept placement (GraspRecord, its placement an index into
// KeptRoadmaps::placements).
struct KeptGrasp {
  int placement = -1;
  int robotIndex = -1;
  int grasp = -1;
  int transitUnit = -1;
  std::int32_t transitNode = -1;
  int transferUnit = -1;
  std::int32_t transferNode = -1;
};

struct KeptRoadmaps {
  std::string source;  // the file it was read from (messages), empty when made in memory
  WorldFingerprint fingerprint;
  std::string world;                  // the world's name, for messages
  std::vector<KeptRoadmap> roadmaps;  // one per unit, in the model's order
  std::vector<KeptPlacement> placements;
  std::vector<KeptGrasp> grasps;
};

// Reads a roadmaps file. Throws InputError naming the file: not JSON (with line and column),
// truncated, a field missing or of the wrong type, an index out of range (exit 3); a format
// version other than kKeptRoadmapsVersion (unsupported, exit 4).
KeptRoadmaps readKeptRoadmaps(const std::filesystem::path& file);
// Writes it (a temporary file next to it, renamed over it: an interrupted write leaves the file
// as it was). Throws InputError when the file cannot be written.
void writeKeptRoadmaps(const std::filesystem::path& file, const KeptRoadmaps& kept);

}  // namespace asymov::hybrid
