// The independent fine re-check of the final timed trajectories (post-processing step 6,
// checkTrajectories in postprocess.hpp): every robot at every sample time, at its track's
// configuration, against the static world, itself, the other robots and the resting objects.
#include "post/postprocess.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "motion/robot_adapter.hpp"
#include "post/timeline.hpp"

namespace asymov::post {

using namespace detail;

namespace {

// Linear interpolation of a track at time t (the last keyframe at equal times).
void trackAt(const Track& track, double t, std::vector<double>& q) {
  const auto it = std::upper_bound(track.times.begin(), track.times.end(), t);
  if (it == track.times.begin()) {
    q = track.configs.front();
    return;
  }
  const std::size_t b = static_cast<std::size_t>(it - track.times.begin());
  if (b == track.times.size()) {
    q = track.configs.back();
    return;
  }
  const std::size_t a = b - 1;
  const double span = track.times[b] - track.times[a];
  const double f = span > 0.0 ? (t - track.times[a]) / span : 1.0;
  q.resize(track.configs[a].size());
  for (std::size_t k = 0; k < q.size(); ++k)
    q[k] = track.configs[a][k] + f * (track.configs[b][k] - track.configs[a][k]);
}

double makespanOf(const Trajectories& t) {
  double makespan = 0.0;
  for (const TimedStep& ts : t.coordinated) makespan = std::max(makespan, ts.end);
  for (const Track& track : t.tracks)
    if (!track.times.empty()) makespan = std::max(makespan, track.times.back());
  return makespan;
}

// Every multiple of timeStep up to the makespan, and the makespan.
std::vector<double> uniformTimes(double makespan, double timeStep) {
  std::vector<double> times;
  const std::size_t steps = static_cast<std::size_t>(std::floor(makespan / timeStep + 1e-9));
  for (std::size_t k = 0; k <= steps; ++k) times.push_back(static_cast<double>(k) * timeStep);
  if (makespan - static_cast<double>(steps) * timeStep > 1e-9) times.push_back(makespan);
  return times;
}

// The times at which no point of a robot (or its loads) has moved more than `resolution` since
// the time before: per robot, each keyframe interval of its track split into as many parts as
// its displacement bound there needs (motion::displacementFactors of every composed robot it
// is in the solution, the largest per value), merged over robots, with every step's start and
// end (objects appear and disappear there) and the makespan.
// `finest`: the shortest spacing any motion needed (0 when nothing moves).
std::vector<double> adaptiveTimes(const geo::World& w, const hybrid::Solution& solution, const Trajectories& t,
                                  double resolution, double& finest) {
  finest = std::numeric_limits<double>::infinity();
  std::map<std::int32_t, std::vector<double>> factors;  // by robot id
  auto addFactors = [&](const geo::ComposedRobot& robot) {
    if (!robot.robot().valid()) return;
    const std::vector<double> f = motion::displacementFactors(w, robot);
    std::vector<double>& into = factors[robot.robot().value()];
    if (into.size() < f.size()) into.resize(f.size(), 0.0);
    for (std::size_t k = 0; k < f.size(); ++k) into[k] = std::max(into[k], f[k]);
  };
  for (const hybrid::SolutionStep& s : solution.steps) {
    addFactors(s.mover);
    for (const auto& r : s.before.robots) addFactors(r.robot);
  }
  for (const auto& r : solution.final.robots) addFactors(r.robot);
  std::vector<double> times{0.0, makespanOf(t)};
  for (const TimedStep& ts : t.coordinated) {
    times.push_back(ts.start);
    times.push_back(ts.end);
  }
  for (const Track& track : t.tracks) {
    auto it = factors.find(track.thing.value());
    if (it == factors.end()) continue;  // an object: it moves with its holder
    const std::vector<double>& f = it->second;
    for (std::size_t k = 0; k < track.times.size(); ++k) {
      times.push_back(track.times[k]);
      if (k == 0) continue;
      double moved = 0.0;
      for (std::size_t v = 0; v < f.size() && v < track.configs[k].size(); ++v)
        moved += f[v] * std::abs(track.configs[k][v] - track.configs[k - 1][v]);
      const double parts = std::ceil(moved / resolution);
      const double a = track.times[k - 1], b = track.times[k];
      if (moved > 0.0 && b > a) finest = std::min(finest, (b - a) / std::max(parts, 1.0));
      for (double i = 1.0; i < parts; i += 1.0) times.push_back(a + (b - a) * i / parts);
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end(), [](double a, double b) { return b - a <= 1e-12; }),
              times.end());
  return times;
}

FineCheck checkAt(std::shared_ptr<const geo::World> world, const hybrid::Solution& solution, const Trajectories& t,
                  const std::vector<double>& times);

}  // namespace

FineCheck checkTrajectories(std::shared_ptr<const geo::World> world, const hybrid::Solution& solution,
                            const Trajectories& t, double timeStep) {
  if (!world) fail("no world");
  if (!(timeStep > 0.0)) fail("the fine check's time step must be positive");
  FineCheck check = checkAt(world, solution, t, uniformTimes(makespanOf(t), timeStep));
  check.timeStep = timeStep;
  return check;
}

FineCheck checkTrajectoriesAdaptive(std::shared_ptr<const geo::World> world, const hybrid::Solution& solution,
                                    const Trajectories& t, double resolution) {
  if (!world) fail("no world");
  if (!(resolution > 0.0)) fail("the fine check's resolution must be positive");
  double finest = 0.0;
  const std::vector<double> times = adaptiveTimes(*world, solution, t, resolution, finest);
  FineCheck check = checkAt(world, solution, t, times);
  check.resolution = resolution;
  check.timeStep = std::isfinite(finest) ? finest : 0.0;
  return check;
}

namespace {

FineCheck checkAt(std::shared_ptr<const geo::World> world, const hybrid::Solution& solution, const Trajectories& t,
                  const std::vector<double>& times) {
  const geo::World& w = *world;
  const Model m = buildModel(w, solution);
  checkSchedule(m, t.coordinated);
  Timeline tl(m);
  for (const TimedStep& ts : t.coordinated) tl.add(ts.step, ts.start, ts.end);

  std::vector<const Track*> robotTracks(m.robots.size(), nullptr);
  for (const Track& track : t.tracks) {
    auto it = m.robotIndex.find(track.thing);
    if (it == m.robotIndex.end()) continue;
    if (track.times.empty() || track.times.size() != track.configs.size())
      fail(fmt::format("the track of '{}' is empty or has times and configurations of different counts",
                       w.robot(track.thing).name()));
    robotTracks[static_cast<std::size_t>(it->second)] = &track;
  }

  FineCheck check;

  geo::CollisionChecker checker(world);
  geo::ObstacleSet set(w);
  Scene scene;
  scene.robots.resize(m.robots.size());
  scene.configs.resize(m.robots.size());
  scene.objects.resize(m.objects.size());
  std::vector<double> q;
  std::vector<std::pair<std::size_t, std::vector<int>>> approached;
  std::set<std::string> seen;
  geo::CollisionReport report;
  for (const double time : times) {
    ++check.samples;
    for (std::size_t r = 0; r < m.robots.size(); ++r) {
      scene.robots[r] = &tl.compositionAt(r, time);
      if (robotTracks[r]) {
        trackAt(*robotTracks[r], time, q);
        scene.configs[r] = toConfig(q);
      } else {
        scene.configs[r] = m.initialConfigs[r];
      }
    }
    for (std::size_t o = 0; o < m.objects.size(); ++o) scene.objects[o] = tl.objectAt(o, time);
    poseRobots(m, scene);
    report.clear();
    for (std::size_t r = 0; r < m.robots.size(); ++r) {
      ++check.configurations;
      const geo::ComposedRobot& robot = *scene.robots[r];
      const std::span<const double> qr = span(scene.configs[r]);
      checker.selfCollides(robot, qr, &report);
      checker.collidesWithStatic(robot, qr, &report);
      approached.clear();
      set.clear();
      for (std::size_t k = r + 1; k < m.robots.size(); ++k) set.add(*scene.robots[k], span(scene.configs[k]));
      for (std::size_t o = 0; o < m.objects.size(); ++o) {
        if (scene.objects[o].kind != ObjectState::Kind::kResting) continue;
        std::vector<int> links = approachLinks(m, scene, r, o);
        if (links.empty())
          set.addObject(m.objects[o], scene.objects[o].pose);
        else
          approached.emplace_back(o, std::move(links));  // near a grasp of it with an approach
      }
      if (!set.parts().empty()) checker.collidesWithObstacles(robot, qr, set, &report);
      for (const auto& [o, links] : approached) approachCollides(m, scene, r, o, links, checker, set, &report);
    }
    for (const std::string& line : report.describe(w)) {
      if (seen.count(line)) continue;
      seen.insert(line);
      if (check.collisions.size() < 20) check.collisions.push_back(fmt::format("t={:.2f} s: {}", time, line));
    }
  }
  check.ok = seen.empty();
  return check;
}

}  // namespace

}  // namespace asymov::post
