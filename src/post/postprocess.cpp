#include "post/postprocess.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/rng.hpp"
#include "geometry/collision.hpp"
#include "geometry/contact.hpp"
#include "motion/certify.hpp"
#include "motion/motion_validator.hpp"
#include "motion/path.hpp"
#include "motion/robot_adapter.hpp"
#include "motion/shortcut.hpp"
#include "post/solution_model.hpp"

namespace asymov::post {

namespace {

namespace geo = asymov::geometry;
using hybrid::ActionKind;
using motion::Config;
using namespace detail;  // the solution model (solution_model.hpp)

// Which things are where under a (partial) schedule. Steps are added in plan order; each
// robot's steps and each object's changing steps must not overlap (coordination's constraints).
class Timeline {
 public:
  explicit Timeline(const Model& m) : m_(&m), robotSteps_(m.robots.size()), objectSteps_(m.objects.size()) {}

  void add(std::size_t step, double start, double end) {
    const StepModel& s = m_->steps.at(step);
    times_.push_back(TimedStep{step, start, end});
    const std::size_t slot = times_.size() - 1;
    if (s.robot >= 0) robotSteps_[static_cast<std::size_t>(s.robot)].push_back(slot);
    for (std::size_t c = 0; c < s.changes.size(); ++c)
      objectSteps_[static_cast<std::size_t>(s.changes[c].object)].push_back({slot, c});
  }
  void removeLast() {
    const StepModel& s = m_->steps.at(times_.back().step);
    if (s.robot >= 0) robotSteps_[static_cast<std::size_t>(s.robot)].pop_back();
    for (const auto& c : s.changes) objectSteps_[static_cast<std::size_t>(c.object)].pop_back();
    times_.pop_back();
  }
  const std::vector<TimedStep>& scheduled() const { return times_; }
  double horizon() const {
    double h = 0.0;
    for (const TimedStep& t : times_) h = std::max(h, t.end);
    return h;
  }

  // Robot r at time t: its composition, and its configuration into q.
  const geo::ComposedRobot& robotAt(std::size_t r, double t, Config& q) const {
    const std::vector<std::size_t>& list = robotSteps_[r];
    const std::size_t* last = lastStarted(list, t, [&](std::size_t slot) { return times_[slot].start; });
    if (!last) {
      q = m_->initialConfigs[r];
      return m_->initialRobots[r];
    }
    const TimedStep& ts = times_[*last];
    const StepModel& s = m_->steps[ts.step];
    if (t >= ts.end) {
      q = s.configAfter;
      return s.after;
    }
    if (s.kind == ActionKind::kMotion) {
      pathPoint(s, ts.end > ts.start ? (t - ts.start) / (ts.end - ts.start) : 1.0, q);
    } else {
      q = s.config;
    }
    return s.during;
  }
  // Robot r's composition at time t (no configuration).
  const geo::ComposedRobot& compositionAt(std::size_t r, double t) const {
    const std::vector<std::size_t>& list = robotSteps_[r];
    const std::size_t* last = lastStarted(list, t, [&](std::size_t slot) { return times_[slot].start; });
    if (!last) return m_->initialRobots[r];
    const TimedStep& ts = times_[*last];
    const StepModel& s = m_->steps[ts.step];
    return t >= ts.end ? s.after : s.during;
  }

  ObjectState objectAt(std::size_t o, double t) const {
    const auto& list = objectSteps_[o];
    const std::pair<std::size_t, std::size_t>* last =
        lastStarted(list, t, [&](const std::pair<std::size_t, std::size_t>& e) { return times_[e.first].start; });
    if (!last) return m_->initialObjects[o];
    const TimedStep& ts = times_[last->first];
    const StepModel::Change& c = m_->steps[ts.step].changes[last->second];
    return t >= ts.end ? c.after : c.during;
  }

  // The configuration at fraction f of step s's path, by arc length.
  static void pathPoint(const StepModel& s, double f, Config& q) {
    f = std::clamp(f, 0.0, 1.0);
    if (f >= 1.0 || s.length <= 0.0) {
      q = f >= 1.0 ? s.path.back() : s.path.front();
      return;
    }
    const double a = f * s.length;
    std::size_t seg = static_cast<std::size_t>(std::upper_bound(s.arc.begin(), s.arc.end(), a) - s.arc.begin());
    seg = std::clamp<std::size_t>(seg, 1, s.arc.size() - 1) - 1;
    const double len = s.arc[seg + 1] - s.arc[seg];
    s.space->interpolate(s.path[seg], s.path[seg + 1], len > 0.0 ? std::clamp((a - s.arc[seg]) / len, 0.0, 1.0) : 1.0,
                         q);
  }

 private:
  template <typename T, typename StartOf>
  static const T* lastStarted(const std::vector<T>& list, double t, StartOf startOf) {
    // Entries are in start order; the last whose start is <= t.
    std::size_t lo = 0, hi = list.size();
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      if (startOf(list[mid]) <= t)
        lo = mid + 1;
      else
        hi = mid;
    }
    return lo == 0 ? nullptr : &list[lo - 1];
  }

  const Model* m_;
  std::vector<TimedStep> times_;
  std::vector<std::vector<std::size_t>> robotSteps_;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> objectSteps_;
};

// Everything at one instant.
struct Scene {
  std::vector<const geo::ComposedRobot*> robots;
  std::vector<Config> configs;
  std::vector<std::vector<Eigen::Isometry3d>> linkPoses;
  std::vector<ObjectState> objects;
};

void poseRobots(const Model& m, Scene& scene) {
  scene.linkPoses.resize(m.robots.size());
  for (std::size_t r = 0; r < m.robots.size(); ++r) {
    const geo::Robot& robot = m.world->robot(m.robots[r]);
    scene.linkPoses[r].resize(static_cast<std::size_t>(robot.linkCount()));
    robot.forwardKinematics(span(scene.configs[r]), scene.linkPoses[r]);
  }
}

void sceneAt(const Model& m, const Timeline& tl, double t, Scene& scene) {
  scene.robots.resize(m.robots.size());
  scene.configs.resize(m.robots.size());
  for (std::size_t r = 0; r < m.robots.size(); ++r) scene.robots[r] = &tl.robotAt(r, t, scene.configs[r]);
  scene.objects.resize(m.objects.size());
  for (std::size_t o = 0; o < m.objects.size(); ++o) scene.objects[o] = tl.objectAt(o, t);
  poseRobots(m, scene);
}

// The links of robot r that may touch resting object o in `scene`: the touch links of a grasp's
// approach that r is near (the world's rule, the search's too: geometry/contact.hpp); empty
// when none may.
std::vector<int> approachLinks(const Model& m, const Scene& scene, std::size_t r, std::size_t o) {
  return geo::approachLinks(*m.world, m.robots[r], scene.linkPoses[r], m.objects[o], scene.objects[o].pose);
}

// Robot r (with its loads) against resting object o alone, when some of r's links may touch it:
// true, with the forbidden pairs added to `report`, when anything else touches.
bool approachCollides(const Model& m, const Scene& scene, std::size_t r, std::size_t o, std::span<const int> links,
                      geo::CollisionChecker& checker, geo::ObstacleSet& set, geo::CollisionReport* report) {
  set.clear();
  set.addObject(m.objects[o], scene.objects[o].pose);
  geo::CollisionReport contacts;
  if (!checker.collidesWithObstacles(*scene.robots[r], span(scene.configs[r]), set, &contacts)) return false;
  bool forbidden = false;
  for (const geo::CollisionPair& p : contacts.pairs) {
    geo::CollisionReport one;
    one.add(p);
    if (geo::onlyAllowedContacts(one, m.robots[r], links, m.objects[o])) continue;
    forbidden = true;
    if (report) report->add(p);
  }
  return forbidden;
}

std::vector<double> objectConfig(const geo::Robot& object, const Eigen::Isometry3d& pose) {
  try {
    return object.configurationForBasePose(pose);
  } catch (const std::invalid_argument&) {
    // A planar-base object lifted off its plane: keep its x, y and yaw.
    const geo::Joint& base = object.joints()[static_cast<std::size_t>(object.baseJoint())];
    const Eigen::Isometry3d local = base.origin.inverse() * pose;
    return {local.translation().x(), local.translation().y(), std::atan2(local.linear()(1, 0), local.linear()(0, 0))};
  }
}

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
    case ActionKind::kMotion: return s.length / o.speed;
    case ActionKind::kComposition:
    case ActionKind::kDecomposition: return o.graspDuration;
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

// Shortcuts every motion of `solution` in place; returns the total lengths before and after.
std::pair<double, double> shortcutMotions(std::shared_ptr<const geo::World> world, hybrid::Solution& solution,
                                          const PostprocessOptions& o) {
  const geo::World& w = *world;
  Rng master(o.seed);
  double before = 0.0, after = 0.0;
  for (std::size_t i = 0; i < solution.steps.size(); ++i) {
    hybrid::SolutionStep& s = solution.steps[i];
    if (s.kind != ActionKind::kMotion) continue;
    Rng rng = master.split();
    auto space = motion::robotSpace(w, s.mover);
    motion::Path path;
    for (const auto& q : s.path) path.append(toConfig(q));
    const double length = path.length(*space);
    before += length;
    if (!o.shortcut || s.path.size() < 3) {
      after += length;
      continue;
    }
    geo::ObstacleSet obstacles(w);
    for (const auto& r : s.before.robots)
      if (r.robot.robot() != s.robot) obstacles.add(r.robot, r.config);
    for (const hybrid::ObjectWhere& obj : s.before.objects)
      if (obj.present && !obj.held && !s.mover.holds(obj.object)) obstacles.addObject(obj.object, obj.pose);
    motion::RobotChecker checker(world, s.mover);
    checker.setObstacles(&obstacles);
    motion::MotionValidator validator(*space, checker, o.resolution);
    motion::ShortcutOptions options;
    options.attempts = o.shortcutAttempts;
    // Shortcuts hug obstacles: certify every new segment free (not only its sampled points), so
    // that the fine check does not find a corner they cut between two checked configurations.
    motion::RobotClearance clearance(world, s.mover);
    clearance.setObstacles(&obstacles);
    motion::CertifierOptions certifierOptions;
    certifierOptions.displacementBound = motion::displacementBound(w, s.mover, *space);
    motion::SegmentCertifier certifier(*space, clearance, certifierOptions);
    if (o.certifyShortcuts) options.certifier = &certifier;
    const motion::Path shorter = motion::shortcutPath(path, validator, rng, options);
    after += shorter.length(*space);
    s.path.clear();
    for (const Config& q : shorter.waypoints()) s.path.push_back(toVector(q));
  }
  return {before, after};
}

// Wrapping angles of `robot` continued from `previous` (so that linear interpolation between
// keyframes turns the short way).
void unwrap(const geo::Robot& robot, const std::vector<double>* previous, std::vector<double>& q) {
  if (!previous) return;
  for (std::size_t k = 0; k < q.size(); ++k)
    if (robot.variables()[k].kind == geo::VariableKind::kWrappingAngle)
      q[k] = (*previous)[k] + motion::wrapAngle(q[k] - (*previous)[k]);
}

void appendKeyframe(const geo::Robot& robot, Track& track, double t, std::vector<double> q) {
  unwrap(robot, track.configs.empty() ? nullptr : &track.configs.back(), q);
  track.times.push_back(t);
  track.configs.push_back(std::move(q));
}

std::vector<Track> tracksOf(const Model& m, const std::vector<TimedStep>& schedule, double dt) {
  Timeline tl(m);
  for (const TimedStep& ts : schedule) tl.add(ts.step, ts.start, ts.end);
  std::vector<Track> tracks;
  // Robots: keyframes at step boundaries and path waypoints (exact: a motion is linear in time
  // along each straight segment).
  for (std::size_t r = 0; r < m.robots.size(); ++r) {
    bool moves = false;
    for (const StepModel& s : m.steps) moves = moves || (s.robot == static_cast<int>(r) && s.moves());
    if (!moves) continue;
    const geo::Robot& robot = m.world->robot(m.robots[r]);
    Track track;
    track.thing = m.robots[r];
    appendKeyframe(robot, track, 0.0, toVector(m.initialConfigs[r]));
    for (const TimedStep& ts : schedule) {
      const StepModel& s = m.steps[ts.step];
      if (s.robot != static_cast<int>(r)) continue;
      if (s.kind == ActionKind::kMotion && s.length > 0.0) {
        for (std::size_t k = 0; k < s.path.size(); ++k)
          appendKeyframe(robot, track, ts.start + (ts.end - ts.start) * s.arc[k] / s.length, toVector(s.path[k]));
      } else {
        appendKeyframe(robot, track, ts.start, toVector(s.config));
        appendKeyframe(robot, track, ts.end, toVector(s.configAfter));
      }
    }
    tracks.push_back(std::move(track));
  }
  // Objects that are carried: their pose by forward kinematics of the holder, dense while moving.
  for (std::size_t o = 0; o < m.objects.size(); ++o) {
    std::vector<double> times{0.0};
    bool carried = false;
    for (const TimedStep& ts : schedule) {
      const StepModel& s = m.steps[ts.step];
      if (!s.touched.count(static_cast<int>(o))) continue;
      times.push_back(ts.start);
      times.push_back(ts.end);
      if (s.moves() && s.during.holds(m.objects[o])) {
        carried = true;
        for (std::size_t k = 0; k < s.path.size(); ++k)
          times.push_back(ts.start + (ts.end - ts.start) * s.arc[k] / s.length);
        for (double t = ts.start + dt; t < ts.end; t += dt) times.push_back(t);
      }
    }
    if (!carried) continue;
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    const geo::Robot& object = m.world->robot(m.objects[o]);
    Track track;
    track.thing = m.objects[o];
    Config q;
    for (double t : times) {
      const ObjectState st = tl.objectAt(o, t);
      Eigen::Isometry3d pose = st.pose;
      if (st.kind == ObjectState::Kind::kHeld) {
        const std::size_t h = static_cast<std::size_t>(st.holder);
        const geo::ComposedRobot& holder = tl.robotAt(h, t, q);
        const std::vector<Eigen::Isometry3d> links = m.world->robot(m.robots[h]).linkPoses(span(q));
        const auto attachments = holder.attachments();
        for (std::size_t a = 0; a < attachments.size(); ++a)
          if (attachments[a].object == m.objects[o]) pose = holder.loadPose(*m.world, a, links);
      }
      appendKeyframe(object, track, t, objectConfig(object, pose));
    }
    tracks.push_back(std::move(track));
  }
  return tracks;
}

void checkSchedule(const Model& m, const std::vector<TimedStep>& schedule) {
  if (schedule.size() != m.steps.size())
    fail(fmt::format("the schedule has {} steps, the solution {}", schedule.size(), m.steps.size()));
  std::vector<double> robotFree(m.robots.size(), -std::numeric_limits<double>::infinity());
  std::vector<double> objectFree(m.objects.size(), -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    const TimedStep& ts = schedule[i];
    if (ts.step != i) fail(fmt::format("schedule entry {} is for step {}", i, ts.step));
    if (!(ts.end >= ts.start) || !std::isfinite(ts.start) || !std::isfinite(ts.end))
      fail(fmt::format("schedule entry {} ends before it starts", i));
    const int r = m.steps[i].robot;
    if (r >= 0) {
      if (ts.start < robotFree[static_cast<std::size_t>(r)] - 1e-9)
        fail(fmt::format("{} starts before the previous step of its robot ends", stepName(i, *m.steps[i].source)));
      robotFree[static_cast<std::size_t>(r)] = ts.end;
    }
    for (const StepModel::Change& c : m.steps[i].changes) {
      if (ts.start < objectFree[static_cast<std::size_t>(c.object)] - 1e-9)
        fail(fmt::format("{} starts before the previous step that moves '{}' ends", stepName(i, *m.steps[i].source),
                         m.world->robot(m.objects[static_cast<std::size_t>(c.object)]).name()));
      objectFree[static_cast<std::size_t>(c.object)] = ts.end;
    }
  }
}

double timeStepFor(const geo::World& world, const hybrid::Solution& solution, const PostprocessOptions& o) {
  return o.fineTimeStep > 0.0 ? o.fineTimeStep : automaticTimeStep(world, solution, o.speed, o.resolution);
}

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

// When each object is absent under `schedule`: its initial state, then per changing step (in
// time order; an object's changing steps do not overlap) its state during the step and after.
std::vector<Absence> absencesOf(const Model& m, const std::vector<TimedStep>& schedule) {
  using K = ObjectState::Kind;
  std::vector<Absence> out;
  for (std::size_t o = 0; o < m.objects.size(); ++o) {
    struct Change {
      double start, end;
      K during, after;
    };
    std::vector<Change> changes;
    for (const TimedStep& ts : schedule)
      for (const StepModel::Change& c : m.steps[ts.step].changes)
        if (c.object == static_cast<int>(o)) changes.push_back({ts.start, ts.end, c.during.kind, c.after.kind});
    std::stable_sort(changes.begin(), changes.end(),
                     [](const Change& a, const Change& b) { return a.start < b.start; });
    // Absent since `since` while `absent` (a plain pair: GCC 12 warns that an optional's value
    // may be used uninitialised here).
    bool absent = m.initialObjects[o].kind == K::kAbsent;
    double since = 0.0;
    auto enter = [&](K kind, double t) {
      if (absent && kind != K::kAbsent) {
        if (t > since) out.push_back({m.objects[o], since, t});
        absent = false;
      } else if (!absent && kind == K::kAbsent) {
        absent = true;
        since = t;
      }
    };
    for (const Change& c : changes) {
      enter(c.during, c.start);
      enter(c.after, c.end);
    }
    if (absent) out.push_back({m.objects[o], since, std::numeric_limits<double>::infinity()});
  }
  return out;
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

FineCheck checkTrajectories(std::shared_ptr<const geo::World> world, const hybrid::Solution& solution,
                            const Trajectories& t, double timeStep) {
  if (!world) fail("no world");
  if (!(timeStep > 0.0)) fail("the fine check's time step must be positive");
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
  check.timeStep = timeStep;
  double makespan = 0.0;
  for (const TimedStep& ts : t.coordinated) makespan = std::max(makespan, ts.end);
  for (const Track& track : t.tracks)
    if (!track.times.empty()) makespan = std::max(makespan, track.times.back());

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
  const std::size_t steps = static_cast<std::size_t>(std::floor(makespan / timeStep + 1e-9));
  for (std::size_t k = 0; k <= steps + 1; ++k) {
    double time = static_cast<double>(k) * timeStep;
    if (k == steps + 1) {
      if (makespan - static_cast<double>(steps) * timeStep <= 1e-9) break;
      time = makespan;
    }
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

}  // namespace asymov::post
