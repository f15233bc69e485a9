// Which robot and object is where under a (partial) schedule of the solution model (Timeline,
// post/timeline.hpp), everything at one instant (Scene), the approach rule's collision queries
// on a scene, and the check that a schedule fits the model.
#include "post/timeline.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace asymov::post::detail {

namespace {
// The last entry of `list` (in start order) whose start is <= t, or nullptr.
template <typename T, typename StartOf>
const T* lastStarted(const std::vector<T>& list, double t, StartOf startOf) {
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
}  // namespace

void Timeline::add(std::size_t step, double start, double end) {
  const StepModel& s = m_->steps.at(step);
  times_.push_back(TimedStep{step, start, end});
  const std::size_t slot = times_.size() - 1;
  if (s.robot >= 0) robotSteps_[static_cast<std::size_t>(s.robot)].push_back(slot);
  for (std::size_t c = 0; c < s.changes.size(); ++c)
    objectSteps_[static_cast<std::size_t>(s.changes[c].object)].push_back({slot, c});
}

void Timeline::removeLast() {
  const StepModel& s = m_->steps.at(times_.back().step);
  if (s.robot >= 0) robotSteps_[static_cast<std::size_t>(s.robot)].pop_back();
  for (const auto& c : s.changes) objectSteps_[static_cast<std::size_t>(c.object)].pop_back();
  times_.pop_back();
}

double Timeline::horizon() const {
  double h = 0.0;
  for (const TimedStep& t : times_) h = std::max(h, t.end);
  return h;
}

const geo::ComposedRobot& Timeline::robotAt(std::size_t r, double t, Config& q) const {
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
  if (s.kind == ActionKind::kMotion || s.gripper) {
    pathPoint(s, ts.end > ts.start ? (t - ts.start) / (ts.end - ts.start) : 1.0, q);
  } else {
    q = s.config;
  }
  return s.during;
}

const geo::ComposedRobot& Timeline::compositionAt(std::size_t r, double t) const {
  const std::vector<std::size_t>& list = robotSteps_[r];
  const std::size_t* last = lastStarted(list, t, [&](std::size_t slot) { return times_[slot].start; });
  if (!last) return m_->initialRobots[r];
  const TimedStep& ts = times_[*last];
  const StepModel& s = m_->steps[ts.step];
  return t >= ts.end ? s.after : s.during;
}

ObjectState Timeline::objectAt(std::size_t o, double t) const {
  const auto& list = objectSteps_[o];
  const std::pair<std::size_t, std::size_t>* last =
      lastStarted(list, t, [&](const std::pair<std::size_t, std::size_t>& e) { return times_[e.first].start; });
  if (!last) return m_->initialObjects[o];
  const TimedStep& ts = times_[last->first];
  const StepModel::Change& c = m_->steps[ts.step].changes[last->second];
  return t >= ts.end ? c.after : c.during;
}

void Timeline::pathPoint(const StepModel& s, double f, Config& q) {
  f = std::clamp(f, 0.0, 1.0);
  if (s.timed()) {
    timedPoint(s, f, q);
    return;
  }
  if (f >= 1.0 || s.length <= 0.0) {
    q = f >= 1.0 ? s.path.back() : s.path.front();
    return;
  }
  const double a = f * s.length;
  std::size_t seg = static_cast<std::size_t>(std::upper_bound(s.arc.begin(), s.arc.end(), a) - s.arc.begin());
  seg = std::clamp<std::size_t>(seg, 1, s.arc.size() - 1) - 1;
  const double len = s.arc[seg + 1] - s.arc[seg];
  s.space->interpolate(s.path[seg], s.path[seg + 1], len > 0.0 ? std::clamp((a - s.arc[seg]) / len, 0.0, 1.0) : 1.0, q);
}

void Timeline::timedPoint(const StepModel& s, double f, Config& q) {
  const std::vector<double>& times = s.timing.times;
  if (f >= 1.0 || times.size() < 2) {
    q = f >= 1.0 ? s.path.back() : s.path.front();
    return;
  }
  const double t = f * times.back();
  const std::size_t b = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()), 1, times.size() - 1);
  const double span = times[b] - times[b - 1];
  s.space->interpolate(s.timing.configs[b - 1], s.timing.configs[b],
                       span > 0.0 ? std::clamp((t - times[b - 1]) / span, 0.0, 1.0) : 1.0, q);
}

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

std::vector<int> approachLinks(const Model& m, const Scene& scene, std::size_t r, std::size_t o) {
  return geo::approachLinks(*m.world, m.robots[r], scene.linkPoses[r], m.objects[o], scene.objects[o].pose);
}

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

}  // namespace asymov::post::detail
