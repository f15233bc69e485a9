#pragma once
// The result file of `asymov solve` (result.json, format: docs/result-format.md) and the viewer
// content of a result. A result holds what was solved and how (files, seed, configuration), the
// planner's outcome (status, plan, statistics, explanation), and when solved the steps with their
// times, the timed trajectories of every robot and object that moves, the makespans and the fine
// check. `asymov view RESULT.json` reads it back (readResultFile) and shows it.
//
//   post::SolveReport report{.linksFile = "examples/forklifts/problem1.links.yaml", ...};
//   report.result = &plannerResult;
//   report.trajectories = &trajectories;
//   post::writeResultJson(out / "result.json", world, report);
//   io::writeViewHtml(out / "result.html", world, post::viewContentOf(world, report));
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "geometry/world.hpp"
#include "hybrid/result.hpp"
#include "io/html_export.hpp"
#include "post/trajectory.hpp"


namespace asymov::post {

using hybrid::RoadmapDrawing;  // hybrid/result.hpp

struct SolveReport {
  std::string linksFile, worldFile, domainFile, problemFile;  // as given / resolved
  std::uint64_t seed = 0;
  std::string heuristic, strategy;
  bool learning = true;
  const hybrid::PlannerResult* result = nullptr;  // status, plan, stats, roadmaps, explanation
  const Trajectories* trajectories = nullptr;     // null when not solved
  std::vector<RoadmapDrawing> roadmaps;           // optional, for the viewer
};

// The result file's text (pretty JSON). Throws std::invalid_argument when `report` has no
// result, or when its solution, trajectories and drawings do not fit each other or `world`.
// File paths are written as given (an empty worldFile: world.source()).
std::string resultJson(const geometry::World& world, const SolveReport& report);

// Writes the result file; the four file paths are written relative to `file`'s folder (absolute
// when they have no relative path from there), so that readResultFile finds the world wherever
// the program ran. Throws asymov::InputError when it cannot write.
void writeResultJson(const std::filesystem::path& file, const geometry::World& world, const SolveReport& report);

// The viewer content of a result: replay tracks = trajectories.tracks, steps = the coordinated
// schedule labelled with the plan's steps and their robots (plan order), the roadmap drawings.
// Without trajectories: no replay, roadmaps only.
io::ViewContent viewContentOf(const geometry::World& world, const SolveReport& report);

// A result file read back for `asymov view RESULT.json`: the world file it names (resolved
// against the result file's folder when relative) and the same ViewContent viewContentOf gave
// (up to the file's rounding). Every problem throws asymov::InputError naming the file and what
// is wrong: bad JSON (with line:column), a missing key or a value of the wrong type, a robot
// name the world does not have, a configuration of the wrong size, a missing world file.
struct LoadedResult {
  std::filesystem::path world;
  io::ViewContent content;
};
LoadedResult readResultFile(const std::filesystem::path& file);

// True when `file` is a result file rather than a world file: a JSON object with the
// "asymov_result" key, or a name ending in ".json" that is not a JSON world ("asymov_world").
bool isResultFile(const std::filesystem::path& file);

}  // namespace asymov::post
