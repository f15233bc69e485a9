// The cost of one grasp∩placement node of the Panda holding the block of examples/panda-table:
// how many samples, IK solves and collision checks it takes, and how its time splits between
// the sampler (inverse kinematics, plus a few draws) and the collision checks. Two ways of making
// a node, each from its own seed (node i: Rng(seed * 1000003 + i), a fresh sampler):
//   sampler    GraspPlacementSampler::sampleDetailed until a sample whose block pose is free of
//              the static world and whose configuration is free for the robot alone and for the
//              robot holding the block (the checks hybrid::GeometricModel makes of a learnt
//              placement and its grasp nodes); samples alternate placement-first and robot-first.
//   configFor  the block at its initial pose, one of its grasps (alternating), configFor (IK from
//              random starts, 3 restarts) until a configuration free for both checkers: what
//              GeometricModel::addGraspsAt does for a placement, up to 8 tries there
//              (hybrid/tuning.hpp kGraspIkAttempts); here without that cap, counted.
// Checkers are those of the search (RobotChecker: convex hulls). Prints quartiles per node.
//
//   grasp_node_bench [--world FILE] [--nodes 100] [--seed 1] [--csv nodes.csv]
// The default world is examples/panda-table/world.yaml of the source tree.
#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <fmt/os.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/statistics.hpp"
#include "core/timer.hpp"
#include "geometry/collision.hpp"
#include "io/world_loader.hpp"
#include "motion/grasp_sampler.hpp"
#include "motion/robot_adapter.hpp"

#ifndef ASYMOV_SOURCE_DIR
#define ASYMOV_SOURCE_DIR "."
#endif

namespace asymov::bench {
namespace {

namespace geo = asymov::geometry;

struct NodeCost {
  bool found = false;
  double samples = 0;  // sampleDetailed or configFor calls
  double ikCalls = 0, ikIterations = 0;
  double checks = 0;  // collision checks (object, robot, robot holding the object)
  double seconds = 0, samplerSeconds = 0, checkSeconds = 0;
};

struct Setup {
  std::shared_ptr<const geo::World> world;
  geo::RobotId robot, object;
  std::shared_ptr<const motion::ConfigurationSpace> space;
};

// The checkers of one node: the block alone, the robot alone, the robot holding grasp g.
struct Checkers {
  geo::CollisionChecker object;
  motion::RobotChecker transit;
  std::vector<std::unique_ptr<motion::RobotChecker>> transfer;  // per grasp index
  explicit Checkers(const Setup& s)
      : object(s.world, geo::CollisionDetail::kSearch), transit(s.world, geo::ComposedRobot(s.robot)) {
    for (std::size_t g = 0; g < s.world->grasps(s.object).size(); ++g)
      transfer.push_back(std::make_unique<motion::RobotChecker>(
          s.world, geo::ComposedRobot(s.robot).withGrasp(*s.world, s.object, static_cast<int>(g))));
  }
  std::uint64_t checks() {
    std::uint64_t n = object.stats().checks + transit.collisionChecker().stats().checks;
    for (auto& t : transfer) n += t->collisionChecker().stats().checks;
    return n;
  }
  bool robotFree(const motion::Config& q, int grasp) {
    return transit.isValid(q) && transfer[static_cast<std::size_t>(grasp)]->isValid(q);
  }
};

constexpr int kMaxTries = 100000;

void addStats(NodeCost& c, const motion::GraspPlacementStats& st) {
  c.ikCalls = static_cast<double>(st.ikCalls);
  c.ikIterations = static_cast<double>(st.ikIterations);
}

NodeCost samplerNode(const Setup& s, std::uint64_t seed) {
  motion::GraspPlacementSampler sampler(s.world, s.robot, s.object, s.space);
  Checkers checkers(s);
  Rng rng(seed);
  NodeCost c;
  const Timer total;
  for (int t = 0; t < kMaxTries && !c.found; ++t) {
    const Timer ts;
    std::optional<motion::GraspPlacementSample> sample = sampler.sampleDetailed(rng);
    c.samplerSeconds += ts.seconds();
    if (!sample) continue;
    const Timer tc;
    const auto objectConfig = s.world->robot(s.object).configurationForBasePose(sample->objectPose, 1e-3);
    c.found = !checkers.object.inCollision(geo::ComposedRobot(s.object), objectConfig) &&
              checkers.robotFree(sample->config, sample->grasp);
    c.checkSeconds += tc.seconds();
  }
  c.seconds = total.seconds();
  c.samples = static_cast<double>(sampler.stats().samples);
  addStats(c, sampler.stats());
  c.checks = static_cast<double>(checkers.checks());
  return c;
}

NodeCost configForNode(const Setup& s, std::uint64_t seed, int grasp) {
  motion::GraspPlacementSampler sampler(s.world, s.robot, s.object, s.space);
  Checkers checkers(s);
  const auto& initial = s.world->initialConfiguration(s.object);
  const geo::Robot& object = s.world->robot(s.object);
  const int base = object.joints()[static_cast<std::size_t>(object.baseJoint())].child;
  const motion::Pose pose = object.linkPoses(initial)[static_cast<std::size_t>(base)];
  Rng rng(seed);
  NodeCost c;
  const Timer total;
  for (int t = 0; t < kMaxTries && !c.found; ++t) {
    const Timer ts;
    std::optional<motion::Config> q = sampler.configFor(pose, grasp, rng);
    c.samplerSeconds += ts.seconds();
    if (!q) continue;
    const Timer tc;
    c.found = checkers.robotFree(*q, grasp);
    c.checkSeconds += tc.seconds();
  }
  c.seconds = total.seconds();
  c.samples = static_cast<double>(sampler.stats().configForCalls);
  addStats(c, sampler.stats());
  c.checks = static_cast<double>(checkers.checks());
  return c;
}

void printTable(const char* name, const std::vector<NodeCost>& nodes) {
  std::size_t found = 0;
  for (const auto& n : nodes) found += n.found;
  fmt::print("\n{}: {} of {} nodes found\n", name, found, nodes.size());
  fmt::print("  {:<28} {:>10} {:>10} {:>10}\n", "per node", "q1", "median", "q3");
  auto row = [&](const char* label, auto get, double scale, const char* fmtUnit) {
    std::vector<double> v;
    for (const auto& n : nodes) v.push_back(get(n) * scale);
    fmt::print("  {:<28} {:>10.{}f} {:>10.{}f} {:>10.{}f}\n", label, quantile(v, 0.25), fmtUnit[0] - '0',
               quantile(v, 0.5), fmtUnit[0] - '0', quantile(v, 0.75), fmtUnit[0] - '0');
  };
  row("samples tried", [](const NodeCost& n) { return n.samples; }, 1.0, "1");
  row("IK calls (DLS runs)", [](const NodeCost& n) { return n.ikCalls; }, 1.0, "1");
  row("IK iterations", [](const NodeCost& n) { return n.ikIterations; }, 1.0, "0");
  row("collision checks", [](const NodeCost& n) { return n.checks; }, 1.0, "1");
  row("time (ms)", [](const NodeCost& n) { return n.seconds; }, 1e3, "3");
  row("  in the sampler (IK) (ms)", [](const NodeCost& n) { return n.samplerSeconds; }, 1e3, "3");
  row("  in collision checks (ms)", [](const NodeCost& n) { return n.checkSeconds; }, 1e3, "3");
  row("IK share of the time (%)", [](const NodeCost& n) { return n.samplerSeconds / n.seconds; }, 100.0, "1");
  row("time per DLS iteration (us)",
      [](const NodeCost& n) { return n.ikIterations > 0 ? n.samplerSeconds / n.ikIterations : 0.0; }, 1e6, "2");
  row("time per check (us)", [](const NodeCost& n) { return n.checks > 0 ? n.checkSeconds / n.checks : 0.0; }, 1e6,
      "2");
  double sampler = 0, check = 0, all = 0;
  for (const auto& n : nodes) sampler += n.samplerSeconds, check += n.checkSeconds, all += n.seconds;
  fmt::print("  over all nodes: {:.1f}% of the time in the sampler (IK), {:.1f}% in collision checks\n",
             100 * sampler / all, 100 * check / all);
}

}  // namespace
}  // namespace asymov::bench

int main(int argc, char** argv) {
  using namespace asymov;
  namespace geo = asymov::geometry;
  std::string worldFile = std::string(ASYMOV_SOURCE_DIR) + "/examples/panda-table/world.yaml";
  std::string csv;
  int nodes = 100;
  std::uint64_t seed = 1;
  CLI::App app{"The samples, IK solves, collision checks and time of grasp∩placement nodes of the Panda"};
  app.add_option("--world", worldFile, "world file");
  app.add_option("--nodes", nodes, "nodes to make")->check(CLI::PositiveNumber);
  app.add_option("--seed", seed, "first seed");
  app.add_option("--csv", csv, "one row per node to this file");
  CLI11_PARSE(app, argc, argv);
  bench::Setup s;
  s.world = io::loadWorld(worldFile);
  if (s.world->robotIds().empty() || s.world->objectIds().empty()) {
    std::fprintf(stderr, "%s: needs a robot and an object\n", worldFile.c_str());
    return 2;
  }
  s.robot = s.world->robotIds().front();
  s.object = s.world->objectIds().front();
  s.space = motion::robotSpace(*s.world, geo::ComposedRobot(s.robot));
  fmt::print("{}: robot '{}' ({} coordinates), object '{}' ({} grasps), {} nodes of each kind, seed {}\n", worldFile,
             s.world->robot(s.robot).name(), s.space->dimension(), s.world->robot(s.object).name(),
             s.world->grasps(s.object).size(), nodes, seed);
  std::vector<bench::NodeCost> sampled, fixed;
  for (int i = 0; i < nodes; ++i) {
    const std::uint64_t nodeSeed = seed * 1000003u + static_cast<std::uint64_t>(i);
    sampled.push_back(bench::samplerNode(s, nodeSeed));
    const int grasps = static_cast<int>(s.world->grasps(s.object).size());
    fixed.push_back(bench::configForNode(s, nodeSeed, i % grasps));
  }
  bench::printTable("sampler (sampleDetailed, any placement on the table)", sampled);
  bench::printTable("configFor (the block at its initial pose)", fixed);
  if (!csv.empty()) {
    auto out = fmt::output_file(csv);
    out.print("kind,node,found,samples,ik_calls,ik_iterations,checks,seconds,sampler_seconds,check_seconds\n");
    for (const auto* set : {&sampled, &fixed})
      for (std::size_t i = 0; i < set->size(); ++i) {
        const auto& n = (*set)[i];
        out.print("{},{},{},{},{},{},{},{:.9f},{:.9f},{:.9f}\n", set == &sampled ? "sampler" : "configFor", i,
                  n.found ? 1 : 0, n.samples, n.ikCalls, n.ikIterations, n.checks, n.seconds, n.samplerSeconds,
                  n.checkSeconds);
      }
  }
  return 0;
}
