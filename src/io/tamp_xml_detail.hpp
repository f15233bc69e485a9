#pragma once
// Internal to the TAMP benchmark importer (tamp_xml.hpp): the robot's part (the format's PR2
// keys on the URDF's joints: tamp_robot.cpp) and the names against the PDDL's (tamp_names.cpp).
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "io/tamp_xml.hpp"

namespace asymov::io::detail {

// What the world file's `robots:` section needs to know of the scene.
struct TampScene {
  double floor = 0.0;  // the lowest point of the static bodies (the bottom of the table's legs)
  bool hasStatic = false;
};

struct TampRobotYaml {
  std::string yaml;            // the `robots:` entries
  std::vector<Eigen::Vector3d> bases;  // each robot's base origin in the world (for the workspace)
};

// The robots of `problem` as world file entries, every one from `options.robotUrdf` (the file's
// own <urdf> is replaced, with a note). Throws InputError at the robot's line when the URDF lacks
// a joint the format's keys need.
TampRobotYaml tampRobotsYaml(const TampProblem& problem, const TampScene& scene, const std::filesystem::path& outDir,
                             const TampImportOptions& options, std::vector<TampDiagnostic>& diagnostics);

// The attachment frames the grasps name: "r_gripper", "l_gripper".
std::vector<std::string> tampGripperFrames();

// Reports each object whose name differs from the PDDL problem's :objects, with the rule that
// maps it (underscore to hyphen, the first word dropped, the first letter and the number), and
// names the PDDL's :init and :goal use without declaring them.
void compareTampNames(const TampProblem& problem, const std::filesystem::path& pddl,
                      std::vector<TampDiagnostic>& diagnostics);

}  // namespace asymov::io::detail
