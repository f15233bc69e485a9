// The post-processing pipeline (postprocess.hpp): the input checked, then the stages of
// post/stages.hpp in order (shortcuts, the sequential and coordinated schedules, tracks and
// absences) and the fine re-check (fine_check.cpp).
#include "post/postprocess.hpp"

#include <algorithm>
#include <tuple>

#include "motion/certify.hpp"
#include "motion/robot_adapter.hpp"
#include "post/stages.hpp"

namespace asymov::post {

using namespace detail;

namespace {

double timeStepFor(const geo::World& world, const hybrid::Solution& solution, const PostprocessOptions& o) {
  return o.fineTimeStep > 0.0 ? o.fineTimeStep : automaticTimeStep(world, solution, o.speed, o.resolution);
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
                              const std::vector<TimedStep>& schedule, double timeStep) {
  if (!(timeStep > 0.0)) fail("the time step must be positive");
  const Model m = buildModel(world, solution);
  checkSchedule(m, schedule);
  return tracksOf(m, schedule, timeStep);
}

Trajectories postprocess(std::shared_ptr<const geo::World> world, const hybrid::Solution& solution,
                         const PostprocessOptions& options) {
  if (!world) fail("no world");
  const PostprocessOptions& o = options;
  if (!(o.speed > 0.0) || !(o.resolution > 0.0) || !(o.graspDuration >= 0.0) || !(o.symbolicDuration >= 0.0) ||
      !(o.fineTimeStep >= 0.0) || !(o.startStep >= 0.0))
    fail("speed and resolution must be positive; durations, the fine time step and the start step >= 0");
  buildModel(*world, solution);  // validates the input before any work

  Trajectories out;
  hybrid::Solution shorter = solution;
  std::tie(out.pathLengthBefore, out.pathLengthAfter) = shortcutMotions(world, shorter, o);
  const Model m = buildModel(*world, shorter);
  const double dt = timeStepFor(*world, shorter, o);

  out.sequential = sequentialSchedule(m, o);
  out.makespanSequential = out.sequential.empty() ? 0.0 : out.sequential.back().end;
  out.coordinated = o.coordinate ? coordinatedSchedule(m, world, o, dt, out.notes) : out.sequential;
  for (const TimedStep& ts : out.coordinated) out.makespanCoordinated = std::max(out.makespanCoordinated, ts.end);
  out.tracks = tracksOf(m, out.coordinated, dt);
  out.absences = absencesOf(m, out.coordinated);
  for (const hybrid::SolutionStep& s : shorter.steps)
    out.paths.push_back(s.kind == ActionKind::kMotion ? s.path : decltype(s.path){});
  out.check = checkTrajectories(world, shorter, out, dt);
  return out;
}

}  // namespace asymov::post
