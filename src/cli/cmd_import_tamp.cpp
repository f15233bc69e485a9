// asymov import-tamp-xml PROBLEM.xml --robot URDF -o DIR: a problem of the TAMP benchmark's XML
// format (Lagriffoul et al., RA-L 2018) as an asymov world file (docs/tamp-benchmark.md).
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <map>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/verbosity.hpp"
#include "core/error.hpp"
#include "io/tamp_xml.hpp"

namespace asymov::cli {
namespace {

struct ImportOptions {
  std::string problem, robot, out, robotTemplate, pddl, meshes = "copy", baseHeight = "file", collisionModel;
  std::vector<std::string> meshDirs;
  io::TampImportOptions import;
  bool quiet = false;
};

void addImportTampCommand(CLI::App& app, int& exitCode) {
  auto opts = std::make_shared<ImportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "import-tamp-xml",
      "Convert a problem of the TAMP benchmark's XML format (Lagriffoul et al., \"Platform-Independent Benchmarks "
      "for Task and Motion Planning\", RA-L 2018) into an asymov world file DIR/world.yaml: objects with their "
      "meshes and poses (movable or static), support regions (sssp) as support surfaces, stable poses (sop) as "
      "placements, grasps (gc families, gf) on the PR2's gripper tool frames, the robot from --robot with its base "
      "pose, torso and arm values (docs/tamp-benchmark.md). What asymov cannot express and every repair rule that "
      "applies is printed as file:line: warning/note. The written world is then checked as `asymov check` does.\n"
      "Exit codes: 0 written, 3 input error (file:line: error: ...), 2 bad command line.");
  cmd->add_option("problem", opts->problem, "the problem's XML file")->required();
  cmd->add_option("--robot", opts->robot, "the URDF of the file's robot (the PR2: "
                                          "examples/robots/pr2_description/urdf/pr2_simplified.urdf)")
      ->required();
  cmd->add_option("-o,--out", opts->out, "output folder: DIR/world.yaml, DIR/meshes/")->required();
  cmd->add_option("--robot-template", opts->robotTemplate,
                  "a world file whose robot loads the same URDF: its disabled_collisions and collision_model are "
                  "copied (examples/robots/pr2-world.yaml)");
  cmd->add_option("--pddl", opts->pddl, "the benchmark's PDDL problem: report the object names that differ");
  cmd->add_option("--mesh-dir", opts->meshDirs, "more folders where meshes are looked for");
  cmd->add_option("--meshes", opts->meshes, "copy the meshes into DIR/meshes, or reference them relative to DIR")
      ->check(CLI::IsMember({"copy", "reference"}))
      ->capture_default_str();
  cmd->add_option("--grasp-angles", opts->import.graspAngles, "members of each continuous grasp family")
      ->check(CLI::Range(1, 360))
      ->capture_default_str();
  cmd->add_option("--point-size", opts->import.pointSize,
                  "side (m) of the square that stands for a single-point support")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--clearance", opts->import.clearance, "added to every placement's height (m)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--approach", opts->import.approach,
                  "straight approach of the gripper along its tool frame's -x (m); 0: none")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--lift", opts->import.lift,
                  "how far (m) a taken object is lifted straight up off its support (and lowered onto it); 0: none")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--moves", opts->import.moves,
                  "the joint group the robot moves (base, torso, right_arm, left_arm, torso-right_arm, "
                  "torso-left_arm, head, torso-arms or, when "
                  "<movebase> is true, base-torso-arms); the others keep their initial values (default: torso-arms, "
                  "or base-torso-arms)");
  cmd->add_option("--settle", opts->import.settle,
                  "an object this close (m) above or below a support it stands on is put on it; 0: never")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--base-height", opts->baseHeight,
                  "file: the base's height as written; floor: on the lowest point of the static bodies when it is "
                  "further than 5 cm from it")
      ->check(CLI::IsMember({"file", "floor"}))
      ->capture_default_str();
  cmd->add_option("--collision-model", opts->collisionModel,
                  "collision_model of every object's and static body's mesh (default: asymov's auto, and rule "
                  "'mesh-model')")
      ->check(CLI::IsMember({"auto", "hull", "mesh"}));
  addVerbosityOptions(*cmd, &opts->quiet, "print errors only");
  cmd->callback([opts, &exitCode] {
    io::TampImportOptions o = opts->import;
    o.robotUrdf = opts->robot;
    if (!opts->robotTemplate.empty()) o.robotTemplate = opts->robotTemplate;
    if (!opts->pddl.empty()) o.pddlProblem = opts->pddl;
    for (const auto& d : opts->meshDirs) o.meshDirs.emplace_back(d);
    o.copyMeshes = opts->meshes == "copy";
    o.baseHeight = opts->baseHeight == "floor" ? io::TampBaseHeight::kFloor : io::TampBaseHeight::kFile;
    o.objectCollisionModel = opts->collisionModel;
    io::TampCheck check;
    const io::TampImport import = io::importAndWriteTampXml(opts->problem, opts->out, o, &check);
    if (!opts->quiet)
      for (const auto& d : import.diagnostics) fmt::print(stderr, "{}\n", d.str());
    if (!opts->quiet) {
      if (o.copyMeshes)
        fmt::print("wrote {}/world.yaml ({} meshes copied into {}/meshes)\n", opts->out, import.meshCopies.size(),
                   opts->out);
      else
        fmt::print("wrote {}/world.yaml (meshes referenced relative to it)\n", opts->out);
      for (const auto& line : import.summary) fmt::print("  {}\n", line);
      if (check.collisions.empty())
        fmt::print("initial state: no collision\n");
      else
        fmt::print("initial state: {} collisions{}\n", check.collisions.size(),
                   check.hullsOnly ? " of the search's convex hulls only" : "");
      for (const auto& line : check.collisions) fmt::print("  {}\n", line);
      const bool self = std::any_of(check.collisions.begin(), check.collisions.end(),
                                    [](const std::string& l) { return l.rfind("self-collision", 0) == 0; });
      if (self && opts->robotTemplate.empty())
        fmt::print("  (no --robot-template: the robot has no disabled_collisions; "
                   "examples/robots/pr2-world.yaml disables the PR2's link pairs whose hulls overlap where their "
                   "meshes do not)\n");
    }
    exitCode = toInt(ExitCode::kSuccess);
  });
}

const Registration registration{"import-tamp-xml", &addImportTampCommand};

}  // namespace
}  // namespace asymov::cli
