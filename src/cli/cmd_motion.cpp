// asymov motion WORLD --robot R --from Q --to Q: answer one motion query and print the path.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/verbosity.hpp"
#include "core/error.hpp"
#include "geometry/collision.hpp"
#include "io/world_loader.hpp"
#include "motion/motion_query.hpp"
#include "motion/robot_adapter.hpp"

namespace asymov::cli {
namespace {

struct MotionOptions {
  std::string world;
  std::string robot;
  std::string from;
  std::string to;
  std::string holding;
  std::string grasp;
  std::string grower = "visibility";
  std::uint64_t seed = 1;
  double timeLimit = 10.0;
  double resolution = 0.02;
  bool ignoreMovables = false;
  bool noShortcut = false;
  bool noCertify = false;
  bool quiet = false;
};

InputError usage(const std::string& file, const std::string& message) {
  return InputError(SourceLocation{file, 0, 0}, message);
}

// The configuration written on the command line, or the robot's initial one for "init".
motion::Config configuration(const geometry::World& world, geometry::RobotId robot,
                             const motion::ConfigurationSpace& space, const std::string& text,
                             const std::string& what) {
  motion::Config q;
  if (text == "init") {
    const auto& init = world.initialConfiguration(robot);
    q = Eigen::Map<const Eigen::VectorXd>(init.data(), static_cast<Eigen::Index>(init.size()));
  } else {
    try {
      q = space.parse(text);
    } catch (const std::invalid_argument& e) {
      throw InputError(SourceLocation{}, fmt::format("{}: {}", what, e.what()));
    }
  }
  try {
    space.checkConfig(q, what);
  } catch (const std::invalid_argument& e) {
    throw InputError(SourceLocation{}, e.what());
  }
  return q;
}

int runMotion(const MotionOptions& o) {
  auto world = io::loadWorld(o.world);
  const auto robotId = world->findRobot(o.robot);
  if (!robotId || !world->robot(*robotId).controlled())
    throw usage(o.world, fmt::format("no robot named '{}' in world '{}'", o.robot, world->name()));
  geometry::ComposedRobot robot(*robotId);
  if (!o.holding.empty()) {
    const auto object = world->findRobot(o.holding);
    if (!object || world->robot(*object).controlled())
      throw usage(o.world, fmt::format("no object named '{}' in world '{}'", o.holding, world->name()));
    int grasp = -1;
    const auto grasps = world->grasps(*object);
    for (std::size_t g = 0; g < grasps.size(); ++g)
      if ((o.grasp.empty() || grasps[g].name == o.grasp) && world->graspFrame(*robotId, *object, static_cast<int>(g))) {
        grasp = static_cast<int>(g);
        break;
      }
    if (grasp < 0)
      throw usage(o.world, fmt::format("robot '{}' has no grasp{} of '{}'", o.robot,
                                       o.grasp.empty() ? "" : " named '" + o.grasp + "'", o.holding));
    robot = robot.withGrasp(*world, *object, grasp);
  }

  auto space = motion::robotSpace(*world, robot);
  const motion::Config from = configuration(*world, *robotId, *space, o.from, "--from");
  const motion::Config to = configuration(*world, *robotId, *space, o.to, "--to");

  // The other robots and objects stay where the world file puts them.
  geometry::ObstacleSet movables(*world);
  if (!o.ignoreMovables) movables.addState(world->initialState(), &robot);
  motion::RobotChecker checker(world, robot);
  motion::RobotClearance clearance(world, robot);
  if (!o.ignoreMovables) {
    checker.setObstacles(&movables);
    clearance.setObstacles(&movables);
  }
  for (const auto& [what, q] : {std::pair{"--from", &from}, std::pair{"--to", &to}})
    if (!checker.isValid(*q)) {
      fmt::print(stderr, "{} configuration {} collides:\n", what, space->format(*q));
      for (const auto& line : checker.explain(*q)) fmt::print(stderr, "  {}\n", line);
      return toInt(ExitCode::kInitialCollision);
    }

  motion::MotionValidator validator(*space, checker, o.resolution);
  motion::CertifierOptions certify;
  certify.displacementBound = motion::displacementBound(*world, robot, *space);
  motion::SegmentCertifier certifier(*space, clearance, certify);
  motion::QueryOptions options;
  options.seed = o.seed;
  options.grower = o.grower == "knn" ? motion::GrowerKind::kKNearest : motion::GrowerKind::kVisibility;
  options.shortcut = !o.noShortcut;
  if (!o.noCertify) options.certifier = &certifier;
  motion::Roadmap roadmap(space, robot.describe(*world));
  const motion::QueryResult r =
      motion::solveQuery(roadmap, validator, from, to, StopCondition::timeLimit(o.timeLimit), options);

  if (!o.quiet)
    fmt::print("motion: {} in '{}', {}{}, seed {}, resolution {} m, time limit {} s\n", robot.describe(*world),
               world->name(), motion::toString(options.grower), o.noCertify ? "" : ", certified", o.seed, o.resolution,
               o.timeLimit);
  if (!o.quiet)
    fmt::print(
        "roadmap: {} nodes, {} edges, {} components; {} steps, sampling success {:.1f}%, {} collision "
        "checks, {} clearance queries\n",
        r.nodes, r.edges, r.components, r.growth.steps, 100.0 * r.growth.samplingSuccessRate(), validator.stateChecks(),
        certifier.queries());
  if (!r.solved) {
    fmt::print("no path: {}\n", r.failure);
    return toInt(ExitCode::kLimitReached);
  }
  fmt::print("solved in {:.3f} s: {} waypoints, length {:.3f} (roadmap path {:.3f})\n", r.seconds, r.path.size(),
             r.pathLength, r.roadmapPathLength);
  std::string header;
  for (int i = 0; i < space->dimension(); ++i) header += (i ? " " : "") + space->coordinateName(i);
  fmt::print("path ({}):\n", header);
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    std::string line;
    for (int k = 0; k < space->dimension(); ++k)
      line += fmt::format("{}{:.4f}", k ? " " : "", r.path.waypoints()[i][k]);
    fmt::print("  {:3}: {}\n", i, line);
  }
  return toInt(ExitCode::kSuccess);
}

void addMotionCommand(CLI::App& app, int& exitCode) {
  auto opts = std::make_shared<MotionOptions>();
  CLI::App* cmd = app.add_subcommand(
      "motion",
      "Answer one motion query: a path for a robot (optionally holding an object) from one "
      "configuration to another, avoiding the static world and the other robots and objects at "
      "their initial places. Configurations are values separated by commas or spaces, in the "
      "robot's order (lengths in m, angles in rad), or name=value pairs, or 'init'.\n"
      "Exit codes: 0 solved, 11 no path within the time limit, 13 start or goal collides, 3 input error.");
  cmd->add_option("world", opts->world, "world file (YAML, docs/world-format.md)")->required();
  cmd->add_option("--robot", opts->robot, "the robot that moves")->required();
  cmd->add_option("--from", opts->from, "start configuration, or 'init'")->required();
  cmd->add_option("--to", opts->to, "goal configuration")->required();
  cmd->add_option("--holding", opts->holding, "an object the robot carries (held with --grasp)");
  cmd->add_option("--grasp", opts->grasp, "grasp name for --holding (default: the first one the robot can use)");
  cmd->add_option("--seed", opts->seed, "random seed (same seed, same path)")->capture_default_str();
  cmd->add_option("--time-limit", opts->timeLimit, "seconds of roadmap growth at most")->capture_default_str();
  cmd->add_option("--resolution", opts->resolution, "collision checking step along paths (m)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--grower", opts->grower, "roadmap growth: visibility or knn")
      ->capture_default_str()
      ->check(CLI::IsMember({"visibility", "knn"}));
  cmd->add_flag("--ignore-movables", opts->ignoreMovables, "plan among the static bodies only");
  cmd->add_flag("--no-shortcut", opts->noShortcut, "print the roadmap path as found");
  cmd->add_flag("--no-certify", opts->noCertify,
                "check paths at --resolution only (faster; a finer re-check may then find contacts)");
  addVerbosityOptions(*cmd, &opts->quiet, "print the result and the path only");
  cmd->callback([opts, &exitCode] { exitCode = runMotion(*opts); });
}

const Registration registration{"motion", &addMotionCommand};

}  // namespace
}  // namespace asymov::cli
