// The post-processing pipeline (postprocess.hpp): the input checked, then the stages of
// post/stages.hpp in order (shortcuts, the sequential and coordinated schedules, tracks and
// absences) and the fine re-check (fine_check.cpp); the motions of robots with limits timed
// first (post/time_parameterization.hpp).
#include "post/postprocess.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>

#include "motion/certify.hpp"
#include "motion/robot_adapter.hpp"
#include "post/stages.hpp"

namespace asymov::post {

using namespace detail;

namespace {

// True when some variable that `from` and `to` differ in has a velocity or acceleration limit.
bool limited(const VariableLimits& limits, const Config& from, const Config& to) {
  auto bounds = [](double v) { return v > 0.0 && std::isfinite(v); };
  for (Eigen::Index k = 0; k < from.size(); ++k) {
    const std::size_t u = static_cast<std::size_t>(k);
    if (from[k] != to[k] && ((u < limits.velocity.size() && bounds(limits.velocity[u])) ||
                             (u < limits.acceleration.size() && bounds(limits.acceleration[u]))))
      return true;
  }
  return false;
}

// The samples of every motion, and every gripper step, whose robot has limits
// (StepModel::timing); a gripper step whose fingers have none lasts graspDuration.
void timeMotions(Model& m, const PostprocessOptions& o) {
  if (!o.limits) return;
  std::map<int, std::optional<VariableLimits>> limits;  // per robot index, asked once
  for (std::size_t i = 0; i < m.steps.size(); ++i) {
    StepModel& s = m.steps[i];
    if (s.kind != ActionKind::kMotion && !s.gripper) continue;
    auto [it, fresh] = limits.try_emplace(s.robot);
    if (fresh) it->second = o.limits(m.robots[static_cast<std::size_t>(s.robot)]);
    if (!it->second) continue;
    if (s.gripper && !limited(*it->second, s.config, s.configAfter)) continue;
    std::vector<std::vector<double>> path;
    for (const Config& q : s.path) path.push_back(toVector(q));
    TimingOptions timing;
    timing.tolerance = o.timingTolerance;
    TimedPath t;
    try {
      t = timeParameterize(m.world->robot(m.robots[static_cast<std::size_t>(s.robot)]).variables(), path, *it->second,
                           timing);
    } catch (const std::invalid_argument& e) {
      fail(stepName(i, *s.source) + ": " + e.what());
    }
    s.timing.times = std::move(t.times);
    for (const std::vector<double>& q : t.configs) s.timing.configs.push_back(toConfig(q));
  }
}

// The fastest metric speed between two samples of a timed motion (0 when there is none).
double fastestTimedSpeed(const Model& m) {
  double fastest = 0.0;
  for (const StepModel& s : m.steps)
    for (std::size_t k = 0; k + 1 < s.timing.times.size(); ++k)
      fastest = std::max(fastest, s.space->distance(s.timing.configs[k], s.timing.configs[k + 1]) /
                                      (s.timing.times[k + 1] - s.timing.times[k]));
  return fastest;
}

double timeStepFor(const geo::World& world, const hybrid::Solution& solution, const Model& m,
                   const PostprocessOptions& o) {
  if (o.fineTimeStep > 0.0) return o.fineTimeStep;
  return automaticTimeStep(world, solution, std::max(o.speed, fastestTimedSpeed(m)), o.resolution);
}

}  // namespace

double automaticTimeStep(const geo::World& world, const hybrid::Solution& solution, double speed, double resolution) {
  if (!(speed > 0.0) || !(resolution > 0.0)) fail("speed and resolution must be positive");
  double kappa = 0.0;
  for (const hybrid::SolutionStep& s : solution.steps)
    if (s.kind == ActionKind::kMotion && s.mover.robot().valid()) {
      auto space = motion::robotSpace(world, s.mover);
      kappa = std::max(kappa, motion::displacementBound(world, s.mover, *space));
    }
  return resolution / (speed * std::max(kappa, 1.0));
}

std::vector<Track> makeTracks(const geo::World& world, const hybrid::Solution& solution,
                              const std::vector<TimedStep>& schedule, double timeStep,
                              const PostprocessOptions& options) {
  if (!(timeStep > 0.0)) fail("the time step must be positive");
  Model m = buildModel(world, solution);
  timeMotions(m, options);
  checkSchedule(m, schedule);
  return tracksOf(m, schedule, timeStep);
}

Trajectories postprocess(std::shared_ptr<const geo::World> world, const hybrid::Solution& solution,
                         const PostprocessOptions& options) {
  if (!world) fail("no world");
  const PostprocessOptions& o = options;
  if (!(o.speed > 0.0) || !(o.resolution > 0.0) || !(o.graspDuration >= 0.0) || !(o.symbolicDuration >= 0.0) ||
      !(o.fineTimeStep >= 0.0) || !(o.startStep >= 0.0) || !(o.timingTolerance > 0.0))
    fail(
        "speed, resolution and the timing tolerance must be positive; durations, the fine time step and the start "
        "step >= 0");
  buildModel(*world, solution);  // validates the input before any work

  Trajectories out;
  hybrid::Solution shorter = solution;
  std::tie(out.pathLengthBefore, out.pathLengthAfter) = shortcutMotions(world, shorter, o);
  Model m = buildModel(*world, shorter);
  timeMotions(m, o);
  const double dt = timeStepFor(*world, shorter, m, o);

  out.sequential = sequentialSchedule(m, o);
  out.makespanSequential = out.sequential.empty() ? 0.0 : out.sequential.back().end;
  out.coordinated = o.coordinate ? coordinatedSchedule(m, world, o, dt, out.notes) : out.sequential;
  for (const TimedStep& ts : out.coordinated) out.makespanCoordinated = std::max(out.makespanCoordinated, ts.end);
  out.tracks = tracksOf(m, out.coordinated, dt);
  out.absences = absencesOf(m, out.coordinated);
  for (const hybrid::SolutionStep& s : shorter.steps)
    out.paths.push_back(s.kind == ActionKind::kMotion ? s.path : decltype(s.path){});
  for (std::size_t i = 0; i < m.steps.size(); ++i) {
    const StepModel& s = m.steps[i];
    if (!s.gripper) continue;
    GripperStep g;
    g.step = i;
    g.close = s.kind == ActionKind::kComposition;
    for (Eigen::Index k = 0; k < s.config.size(); ++k)
      if (s.config[k] != s.configAfter[k]) {
        g.variables.push_back(static_cast<int>(k));
        g.from.push_back(s.config[k]);
        g.to.push_back(s.configAfter[k]);
      }
    out.grippers.push_back(std::move(g));
  }
  out.check = o.fineTimeStep > 0.0 ? checkTrajectories(world, shorter, out, dt)
                                   : checkTrajectoriesAdaptive(world, shorter, out, o.resolution);
  return out;
}

}  // namespace asymov::post
