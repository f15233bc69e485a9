// Scheduling the steps of a solution in time (post-processing steps 3 and 4, postprocess.hpp):
// the sequential schedule, and the coordinated one, where each step starts as early as its
// dependencies and a collision check against the steps already placed allow.
#include "post/stages.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace asymov::post::detail {

namespace {

// Collision queries between the things a step changes and everything else, at one instant.
class PairChecker {
 public:
  explicit PairChecker(std::shared_ptr<const geo::World> world) : checker_(world), set_(*world) {}

  // Robot r (with its loads) against the other robots (except `skipRobots`) and the resting
  // objects (those it approaches by the approach rule of a grasp).
  bool robotCollides(const Model& m, const Scene& scene, std::size_t r, const std::vector<bool>& skipRobots,
                     geo::CollisionReport* report) {
    approached_.clear();
    set_.clear();
    for (std::size_t k = 0; k < m.robots.size(); ++k)
      if (k != r && !skipRobots[k]) set_.add(*scene.robots[k], span(scene.configs[k]));
    for (std::size_t o = 0; o < m.objects.size(); ++o) {
      if (scene.objects[o].kind != ObjectState::Kind::kResting) continue;
      std::vector<int> links = approachLinks(m, scene, r, o);
      if (links.empty())
        set_.addObject(m.objects[o], scene.objects[o].pose);
      else
        approached_.emplace_back(o, std::move(links));
    }
    if (!set_.parts().empty() && checker_.collidesWithObstacles(*scene.robots[r], span(scene.configs[r]), set_, report))
      return true;
    for (const auto& [o, links] : approached_)
      if (approachCollides(m, scene, r, o, links, checker_, set_, report)) return true;
    return false;
  }

  // Resting object o against the robots (except `skipRobots`; by the approach rule) and the other
  // resting objects.
  bool objectCollides(const Model& m, const Scene& scene, std::size_t o, const std::vector<bool>& skipRobots,
                      geo::CollisionReport* report) {
    if (scene.objects[o].kind != ObjectState::Kind::kResting) return false;
    for (std::size_t k = 0; k < m.robots.size(); ++k) {
      if (skipRobots[k]) continue;
      const std::vector<int> links = approachLinks(m, scene, k, o);
      if (!links.empty() && approachCollides(m, scene, k, o, links, checker_, set_, report)) return true;
    }
    set_.clear();
    for (std::size_t k = 0; k < m.robots.size(); ++k)
      if (!skipRobots[k] && approachLinks(m, scene, k, o).empty()) set_.add(*scene.robots[k], span(scene.configs[k]));
    for (std::size_t p = 0; p < m.objects.size(); ++p)
      if (p != o && scene.objects[p].kind == ObjectState::Kind::kResting)
        set_.addObject(m.objects[p], scene.objects[p].pose);
    if (set_.parts().empty()) return false;
    const geo::Robot& object = m.world->robot(m.objects[o]);
    const std::vector<double> q = objectConfig(object, scene.objects[o].pose);
    return checker_.collidesWithObstacles(geo::ComposedRobot(m.objects[o]), q, set_, report);
  }

 private:
  geo::CollisionChecker checker_;
  geo::ObstacleSet set_;
  std::vector<std::pair<std::size_t, std::vector<int>>> approached_;
};

// Sample times in [from, to]: every start and end of a scheduled step, and the multiples of dt
// while a scheduled motion runs (the instants the fine check samples).
std::vector<double> sampleTimes(const Model& m, const Timeline& tl, double from, double to, double dt) {
  std::vector<double> times{from, to};
  for (const TimedStep& ts : tl.scheduled()) {
    if (ts.start >= from && ts.start <= to) times.push_back(ts.start);
    if (ts.end >= from && ts.end <= to) times.push_back(ts.end);
    if (!m.steps[ts.step].moves() || ts.end <= from || ts.start >= to) continue;
    const double a = std::max(ts.start, from), b = std::min(ts.end, to);
    for (double k = std::ceil(a / dt); k * dt < b; k += 1.0) times.push_back(k * dt);
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

// Step j depends on earlier step i: same robot, a shared object, or symbolic interference.
bool dependsOn(const StepModel& j, const StepModel& i) {
  if (j.robot >= 0 && j.robot == i.robot) return true;
  for (int o : j.touched)
    if (i.touched.count(o)) return true;
  auto meets = [](const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
    for (std::uint32_t x : a)
      if (std::find(b.begin(), b.end(), x) != b.end()) return true;
    return false;
  };
  const hybrid::SolutionStep& a = *i.source;
  const hybrid::SolutionStep& b = *j.source;
  return meets(a.adds, b.preconditions) || meets(a.deletes, b.preconditions) || meets(b.deletes, a.preconditions) ||
         meets(a.adds, b.deletes) || meets(a.deletes, b.adds);
}

double stepDuration(const StepModel& s, const PostprocessOptions& o) {
  switch (s.kind) {
    case ActionKind::kMotion: return s.timed() ? s.timing.times.back() : s.length / o.speed;
    case ActionKind::kComposition:
    case ActionKind::kDecomposition: return s.timed() ? s.timing.times.back() : o.graspDuration;
    case ActionKind::kSymbolic: return o.symbolicDuration;
  }
  return 0.0;
}

// The first collision of the step last added to `tl` (its robot and the objects it changes) with
// anything at a sample time in [from, to]: "t=3.20 s: robot vs robot: ...", or "" when free.
std::string lastStepCollision(const Model& m, const Timeline& tl, double from, double to, double dt, PairChecker& pc,
                              Scene& scene) {
  const StepModel& s = m.steps[tl.scheduled().back().step];
  if (s.robot < 0 && s.changes.empty()) return {};
  std::vector<bool> changedRobots(m.robots.size(), false);
  if (s.robot >= 0) changedRobots[static_cast<std::size_t>(s.robot)] = true;
  const std::vector<bool> none(m.robots.size(), false);
  geo::CollisionReport report;
  for (double t : sampleTimes(m, tl, from, to, dt)) {
    sceneAt(m, tl, t, scene);
    bool hit = s.robot >= 0 && pc.robotCollides(m, scene, static_cast<std::size_t>(s.robot), none, &report);
    for (const StepModel::Change& c : s.changes)
      hit = pc.objectCollides(m, scene, static_cast<std::size_t>(c.object), changedRobots, &report) || hit;
    if (hit) {
      const std::vector<std::string> lines = report.describe(*m.world);
      return fmt::format("t={:.2f} s: {}", t, lines.empty() ? std::string("collision") : lines.front());
    }
  }
  return {};
}

}  // namespace

std::vector<TimedStep> sequentialSchedule(const Model& m, const PostprocessOptions& o) {
  std::vector<TimedStep> out;
  double t = 0.0;
  for (std::size_t i = 0; i < m.steps.size(); ++i) {
    const double d = stepDuration(m.steps[i], o);
    out.push_back(TimedStep{i, t, t + d});
    t += d;
  }
  return out;
}

std::vector<TimedStep> coordinatedSchedule(const Model& m, std::shared_ptr<const geo::World> world,
                                           const PostprocessOptions& o, double dt, std::vector<std::string>& notes) {
  Timeline tl(m);
  PairChecker pc(std::move(world));
  Scene scene;
  std::vector<TimedStep> out;
  for (std::size_t j = 0; j < m.steps.size(); ++j) {
    const StepModel& s = m.steps[j];
    double earliest = 0.0;
    for (std::size_t i = 0; i < j; ++i)
      if (dependsOn(s, m.steps[i])) earliest = std::max(earliest, out[i].end);
    const double duration = stepDuration(s, o);
    const double horizon = tl.horizon();
    // Candidate starts: the earliest, the end of every step already scheduled after it, and a
    // grid of o.startStep seconds up to the horizon (where the step is always free).
    std::vector<double> candidates{earliest};
    for (const TimedStep& ts : out)
      if (ts.end > earliest) candidates.push_back(ts.end);
    if (o.startStep > 0.0)
      for (double k = 1.0; earliest + k * o.startStep < horizon; k += 1.0)
        candidates.push_back(earliest + k * o.startStep);
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    bool placed = false;
    std::string collision;
    for (double start : candidates) {
      tl.add(j, start, start + duration);
      collision = lastStepCollision(m, tl, start, std::max(horizon, start + duration), dt, pc, scene);
      if (collision.empty()) {
        placed = true;
        break;
      }
      tl.removeLast();
    }
    if (!placed) {
      // After everything before it, everything is where the step was planned against.
      const double start = std::max(earliest, horizon);
      tl.add(j, start, start + duration);
      notes.push_back(
          fmt::format("{}: collides on the fine time grid wherever it starts ({}); it starts after every "
                      "earlier step, as in the sequential schedule",
                      stepName(j, *s.source), collision));
    }
    out.push_back(tl.scheduled().back());
  }
  return out;
}

}  // namespace asymov::post::detail
