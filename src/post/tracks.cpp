// The tracks of a schedule (post-processing step 5, postprocess.hpp): keyframes of every robot
// and carried object that moves, and when each object is absent.
#include "post/stages.hpp"

#include <algorithm>
#include <limits>

#include "motion/config_space.hpp"

namespace asymov::post::detail {

namespace {

// Wrapping angles of `robot` continued from `previous` (so that linear interpolation between
// keyframes turns the short way).
void unwrap(const geo::Robot& robot, const std::vector<double>* previous, std::vector<double>& q) {
  if (!previous) return;
  for (std::size_t k = 0; k < q.size(); ++k)
    if (robot.variables()[k].kind == geo::VariableKind::kWrappingAngle)
      q[k] = (*previous)[k] + motion::wrapAngle(q[k] - (*previous)[k]);
}

// Time `f` (0 .. 1) of the way through [start, end]: exactly start at 0 and end at 1 (start +
// (end - start) * 1 may differ from end in its last bit, and then from the next step's start).
double timeAt(const TimedStep& ts, double f) {
  if (f <= 0.0) return ts.start;
  if (f >= 1.0) return ts.end;
  return ts.start + (ts.end - ts.start) * f;
}

// Appends a keyframe; its time never before the last one's (times never decrease: a rounding
// below the previous time is taken as equal to it).
void appendKeyframe(const geo::Robot& robot, Track& track, double t, std::vector<double> q) {
  unwrap(robot, track.configs.empty() ? nullptr : &track.configs.back(), q);
  if (!track.times.empty()) t = std::max(t, track.times.back());
  track.times.push_back(t);
  track.configs.push_back(std::move(q));
}

}  // namespace

std::vector<Track> tracksOf(const Model& m, const std::vector<TimedStep>& schedule, double dt) {
  Timeline tl(m);
  for (const TimedStep& ts : schedule) tl.add(ts.step, ts.start, ts.end);
  std::vector<Track> tracks;
  // Robots: keyframes at step boundaries and path waypoints (exact: a motion is linear in time
  // along each straight segment), or a timed motion's samples; a gripper step likewise.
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
      if (s.moves() && s.timed()) {
        const std::vector<double>& times = s.timing.times;
        for (std::size_t k = 0; k < times.size(); ++k)
          appendKeyframe(robot, track, timeAt(ts, times[k] / times.back()), toVector(s.timing.configs[k]));
      } else if (s.moves()) {
        for (std::size_t k = 0; k < s.path.size(); ++k)
          appendKeyframe(robot, track, timeAt(ts, s.arc[k] / s.length), toVector(s.path[k]));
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
        if (s.timed())
          for (double t : s.timing.times) times.push_back(timeAt(ts, t / s.timing.times.back()));
        else
          for (std::size_t k = 0; k < s.path.size(); ++k) times.push_back(timeAt(ts, s.arc[k] / s.length));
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

}  // namespace asymov::post::detail
