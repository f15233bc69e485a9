// Motion-layer benchmark: our visibility-PRM roadmap against OMPL's PRM and RRTConnect on the
// same scenes, the same FCL-based validity checker (the geometry layer's), the same metric and
// the same checking resolution; then the rate of collision checks in our local-planner loop
// against raw FCL checks on the same shapes.
//
//   motion_bench [--seeds 20] [--time-limit 5] [--csv runs.csv] [--scene narrow] [--verbose]
//                [--no-rates] [--expand F] [--uniform F] [--sigma S] [--shortcuts N] [--cycles K]
// The last five override our planner's defaults (expansion share of the visibility PRM, share
// of uniform samples in the bridge-test sampler and its spread, shortcut attempts, the
// useful-cycle factor, 0 for a tree-like roadmap).
#include <fmt/core.h>
#include <fmt/os.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "core/statistics.hpp"
#include "core/timer.hpp"
#include "fcl_raw.hpp"
#include "motion/motion_query.hpp"
#include "motion/robot_adapter.hpp"
#include "ompl_baseline.hpp"
#include "scenes.hpp"

namespace asymov::bench {
namespace {

constexpr double kResolution = 0.02;  // metres (and metres-equivalent for yaw)
bool verbose = false;
constexpr const char* kOurs = "ours (visibility PRM)";
constexpr const char* kOursShortcut = "ours + shortcut";
// Defaults of QueryOptions unless given on the command line.
double expandFraction = motion::VisibilityOptions{}.expandFraction;
double uniformFraction = motion::QueryOptions{}.bridgeUniformFraction;
double bridgeSigma = motion::QueryOptions{}.bridgeSigma;
std::size_t shortcutAttempts = motion::ShortcutOptions{}.attempts;
double usefulCycleFactor = motion::GrowerOptions{}.usefulCycleFactor;
bool rates = true;

struct Row {
  std::string scene, planner;
  std::uint64_t seed = 0;
  bool solved = false;
  double seconds = 0.0;
  std::uint64_t checks = 0;
  double length = 0.0;
  bool recheckOk = false;
};

// The path at a ten times finer resolution, every configuration checked by a fresh checker.
bool recheck(const Scene& scene, const motion::ConfigurationSpace& space, const motion::Path& path) {
  if (path.empty()) return false;
  motion::RobotChecker fresh(scene.world, geometry::ComposedRobot(scene.rover));
  const motion::Path fine = path.densified(space, kResolution / 10);
  for (const motion::Config& q : fine.waypoints())
    if (!fresh.isValid(q)) return false;
  return true;
}

// Two rows from one run: the time to a certified roadmap path (what OMPL's planners deliver:
// a path, not simplified) and the time including our shortcutting.
std::pair<Row, Row> runOurs(const Scene& scene, const std::shared_ptr<const motion::ConfigurationSpace>& space,
                            motion::RobotChecker& checker, std::uint64_t seed, double timeLimit) {
  motion::MotionValidator validator(*space, checker, kResolution);
  motion::Roadmap roadmap(space);
  motion::RobotClearance clearance(scene.world, geometry::ComposedRobot(scene.rover));
  motion::CertifierOptions certify;
  certify.displacementBound = motion::displacementBound(*scene.world, geometry::ComposedRobot(scene.rover), *space);
  motion::SegmentCertifier certifier(*space, clearance, certify);
  motion::QueryOptions options;
  options.seed = seed;
  options.certifier = &certifier;
  options.visibility.expandFraction = expandFraction;
  options.bridgeUniformFraction = uniformFraction;
  options.bridgeSigma = bridgeSigma;
  options.shortcutOptions.attempts = shortcutAttempts;
  options.growerOptions.usefulCycleFactor = usefulCycleFactor;
  const Timer timer;
  const motion::QueryResult r =
      motion::solveQuery(roadmap, validator, scene.start, scene.goal, StopCondition::timeLimit(timeLimit), options);
  Row row{scene.name, kOursShortcut, seed, r.solved, timer.seconds(), validator.stateChecks(), r.pathLength, false};
  if (verbose)
    fmt::print(
        "  ours {} seed {}: {} in {:.3f}s, {} steps, {:.1f}% free, {} nodes, {} edges, {} components, "
        "{} checks, {} certifier queries ({} in growth), {} uncertified, shortcut {:.2f} -> {:.2f} m, growth {:.4f}s\n",
        scene.name, seed, r.solved ? "solved" : r.failure, row.seconds, r.growth.steps,
        100 * r.growth.samplingSuccessRate(), r.nodes, r.edges, r.components, validator.stateChecks(),
        certifier.queries(), r.growth.clearanceQueries, r.growth.uncertified, r.roadmapPathLength, r.pathLength,
        r.growth.seconds);
  Row raw{scene.name,
          kOurs,
          seed,
          r.solved,
          r.solved ? r.pathSeconds : row.seconds,
          validator.stateChecks() - r.shortcut.stateChecks,
          r.roadmapPathLength,
          false};
  if (r.solved) {
    row.recheckOk = recheck(scene, *space, r.path);
    raw.recheckOk = recheck(scene, *space, r.roadmapPath.toPath(roadmap));
  }
  return {raw, row};
}

Row runBaseline(OmplPlanner planner, const Scene& scene, const motion::ConfigurationSpace& space,
                motion::RobotChecker& checker, std::uint64_t seed, double timeLimit) {
  const PlannerRun r = runOmpl(planner, space, checker, kResolution, scene.start, scene.goal, timeLimit);
  Row row{scene.name, toString(planner), seed, r.solved, r.seconds, r.stateChecks, 0.0, false};
  if (r.solved) {
    row.length = r.path.length(space);
    row.recheckOk = recheck(scene, space, r.path);
  }
  return row;
}

// Records the configurations a checker is asked about.
class Recorder final : public motion::ValidityChecker {
 public:
  explicit Recorder(motion::ValidityChecker& inner) : inner_(&inner) {}
  bool isValid(const motion::Config& q) override {
    seen.push_back(q);
    return inner_->isValid(q);
  }
  std::vector<motion::Config> seen;

 private:
  motion::ValidityChecker* inner_;
};

void collisionRates(const Scene& scene) {
  auto space = motion::robotSpace(*scene.world, geometry::ComposedRobot(scene.rover));
  motion::RobotChecker checker(scene.world, geometry::ComposedRobot(scene.rover));
  // Random segments of up to 2 m, as the roadmap growers make them.
  Rng rng(99);
  std::vector<std::pair<motion::Config, motion::Config>> segments;
  while (segments.size() < 4000) {
    motion::Config a = space->sample(rng), b(3);
    space->sampleNear(rng, a, 2.0, b);
    if (checker.isValid(a) && checker.isValid(b)) segments.emplace_back(a, b);
  }
  // Our loop: interpolation, forward kinematics, the geometry layer's FCL query.
  motion::MotionValidator validator(*space, checker, kResolution);
  const int repeats = 5;
  const Timer timer;
  for (int r = 0; r < repeats; ++r)
    for (const auto& [a, b] : segments) validator.checkMotion(a, b);
  const double ours = static_cast<double>(validator.stateChecks()) / timer.seconds();
  // The same configurations through raw FCL.
  Recorder recorder(checker);
  motion::MotionValidator recording(*space, recorder, kResolution);
  for (const auto& [a, b] : segments) recording.checkMotion(a, b);
  std::vector<Eigen::Isometry3d> poses;
  for (const motion::Config& q : recorder.seen) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translation() << q[0], q[1], 0.0;
    p.linear() = Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
    poses.push_back(p);
  }
  const RawRate raw = rawFclRate(scene, poses, repeats);
  fmt::print(
      "\nCollision checks per second, scene '{}', {} configurations of {} random segments "
      "({:.0f}% colliding):\n",
      scene.name, poses.size(), segments.size(), 100 * raw.collidingFraction);
  fmt::print("  our local-planner loop (interpolate + FK + geometry layer FCL): {:>10.0f} /s\n", ours);
  fmt::print("  raw FCL, same shapes, same configurations (broadphase + box):   {:>10.0f} /s\n", raw.checksPerSecond);
  fmt::print("  ratio ours / raw: {:.2f}  (target >= 0.5)\n", ours / raw.checksPerSecond);
}

int run(int argc, char** argv) {
  int seeds = 20;
  double timeLimit = 5.0;
  std::string csvPath, only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        fmt::print(stderr, "{} needs a value\n", a);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--seeds")
      seeds = std::stoi(value());
    else if (a == "--time-limit")
      timeLimit = std::stod(value());
    else if (a == "--csv")
      csvPath = value();
    else if (a == "--scene")
      only = value();
    else if (a == "--verbose")
      verbose = true;
    else if (a == "--no-rates")
      rates = false;
    else if (a == "--expand")
      expandFraction = std::stod(value());
    else if (a == "--uniform")
      uniformFraction = std::stod(value());
    else if (a == "--sigma")
      bridgeSigma = std::stod(value());
    else if (a == "--shortcuts")
      shortcutAttempts = std::stoul(value());
    else if (a == "--cycles")
      usefulCycleFactor = std::stod(value());
    else {
      fmt::print(stderr,
                 "usage: motion_bench [--seeds N] [--time-limit S] [--csv FILE] [--scene open|cluttered|narrow] "
                 "[--verbose] [--no-rates] [--expand F] [--uniform F] [--sigma S] [--shortcuts N] [--cycles K]\n");
      return 2;
    }
  }
  // Before any OMPL object exists (our roadmaps' GNAT index included).
  seedOmpl(1);

  std::vector<Row> rows;
  for (const std::string name : {"open", "cluttered", "narrow"}) {
    if (!only.empty() && only != name) continue;
    const Scene scene = makeScene(name);
    auto space = motion::robotSpace(*scene.world, geometry::ComposedRobot(scene.rover));
    motion::RobotChecker checker(scene.world, geometry::ComposedRobot(scene.rover));
    for (int s = 1; s <= seeds; ++s) {
      const auto [raw, shortcut] = runOurs(scene, space, checker, static_cast<std::uint64_t>(s), timeLimit);
      rows.push_back(raw);
      rows.push_back(shortcut);
      rows.push_back(runBaseline(OmplPlanner::kPrm, scene, *space, checker, static_cast<std::uint64_t>(s), timeLimit));
      rows.push_back(
          runBaseline(OmplPlanner::kRrtConnect, scene, *space, checker, static_cast<std::uint64_t>(s), timeLimit));
    }
  }
  if (!csvPath.empty()) {
    auto out = fmt::output_file(csvPath);
    out.print("scene,planner,seed,solved,seconds,state_checks,path_length,recheck_ok\n");
    for (const Row& r : rows)
      out.print("{},{},{},{},{:.6f},{},{:.4f},{}\n", r.scene, r.planner, r.seed, r.solved ? 1 : 0, r.seconds, r.checks,
                r.length, r.recheckOk ? 1 : 0);
  }
  fmt::print(
      "Rover 0.6 x 0.4 m, SE(2), checking resolution {} m, time limit {} s, {} seeds; "
      "failures count as the time limit in the medians.\n\n",
      kResolution, timeLimit, seeds);
  fmt::print("{:<10} {:<22} {:>8} {:>12} {:>14} {:>12} {:>10}\n", "scene", "planner", "success", "median time",
             "median checks", "med. length", "re-check");
  for (const std::string name : {"open", "cluttered", "narrow"})
    for (const std::string planner : {kOurs, kOursShortcut, "OMPL PRM", "OMPL RRTConnect"}) {
      std::vector<double> times, checks, lengths;
      int solved = 0, recheckOk = 0, total = 0;
      for (const Row& r : rows) {
        if (r.scene != name || r.planner != planner) continue;
        ++total;
        times.push_back(r.solved ? r.seconds : timeLimit);
        checks.push_back(static_cast<double>(r.checks));
        if (r.solved) {
          ++solved;
          lengths.push_back(r.length);
          recheckOk += r.recheckOk;
        }
      }
      if (total == 0) continue;
      fmt::print("{:<10} {:<22} {:>7.0f}% {:>11.4f}s {:>14.0f} {:>11.2f}m {:>5}/{:<4}\n", name, planner,
                 100.0 * solved / total, median(times), median(checks), median(lengths), recheckOk, solved);
    }
  fmt::print(
      "(ours: time to a certified roadmap path; ours + shortcut: including shortcutting. OMPL: "
      "solve() without simplification.\n re-check: solved paths that pass a check at {} m with a fresh "
      "checker)\n",
      kResolution / 10);
  if (rates) collisionRates(makeScene("cluttered"));
  return 0;
}

}  // namespace
}  // namespace asymov::bench

int main(int argc, char** argv) { return asymov::bench::run(argc, argv); }
