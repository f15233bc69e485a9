#include "post/solution_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "motion/robot_adapter.hpp"

namespace asymov::post::detail {

namespace geo = asymov::geometry;
using hybrid::ActionKind;
using motion::Config;

Config toConfig(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}
std::vector<double> toVector(const Config& q) { return std::vector<double>(q.data(), q.data() + q.size()); }
std::span<const double> span(const Config& q) { return {q.data(), static_cast<std::size_t>(q.size())}; }

bool operator==(const ObjectState& a, const ObjectState& b) {
  if (a.kind != b.kind) return false;
  if (a.kind == ObjectState::Kind::kHeld) return a.holder == b.holder;
  return a.pose.matrix() == b.pose.matrix();
}

void fail(const std::string& what) { throw std::invalid_argument("postprocess: " + what); }

std::string stepName(std::size_t i, const hybrid::SolutionStep& s) {
  return fmt::format("step {} ({})", i, s.label.empty() ? hybrid::toString(s.kind) : s.label);
}

const geo::Grasp* graspOf(const geo::World& world, const geo::ComposedRobot& robot, const geo::Attachment& a) {
  const std::span<const geo::Grasp> grasps = world.grasps(a.object);
  for (std::size_t k = 0; k < grasps.size(); ++k)
    if (world.graspFrame(robot.robot(), a.object, static_cast<int>(k)) == a.frame &&
        (grasps[k].frameToObject.matrix() - a.frameToObject.matrix()).cwiseAbs().maxCoeff() < 1e-9)
      return &grasps[k];
  return nullptr;
}

Config withFingers(const geo::World& world, const geo::ComposedRobot& robot, Config q) {
  const geo::Robot& r = world.robot(robot.robot());
  for (const geo::Attachment& a : robot.attachments()) {
    const geo::Grasp* grasp = graspOf(world, robot, a);
    if (!grasp) continue;
    for (const auto& [joint, value] : grasp->fingers) {
      // The loader checked that the joint exists and takes one value of its own.
      const std::optional<int> j = r.findJoint(joint);
      if (!j || r.ownVariableCount(*j) != 1)
        throw std::invalid_argument(fmt::format("postprocess: grasp '{}' of '{}' names finger '{}', not a one-value "
                                                "joint of '{}'",
                                                grasp->name, world.robot(a.object).name(), joint, r.name()));
      q[r.firstVariable(*j)] = value;
    }
  }
  return q;
}

namespace {

ObjectState objectState(const Model& m, const hybrid::ObjectWhere& w, const std::string& where) {
  ObjectState s;
  s.pose = w.pose;
  if (w.held) {
    auto it = m.robotIndex.find(w.holder);
    if (it == m.robotIndex.end())
      fail(fmt::format("{}: object '{}' is held by something that is not a robot of the world", where,
                       m.world->robot(w.object).name()));
    s.kind = ObjectState::Kind::kHeld;
    s.holder = it->second;
  } else {
    s.kind = w.present ? ObjectState::Kind::kResting : ObjectState::Kind::kAbsent;
  }
  return s;
}

void checkSnapshot(const Model& m, const hybrid::Snapshot& snap, const std::string& where) {
  const geo::World& world = *m.world;
  if (snap.robots.size() != m.robots.size() || snap.objects.size() != m.objects.size())
    fail(fmt::format("{}: the snapshot has {} robots and {} objects, the world {} and {}", where, snap.robots.size(),
                     snap.objects.size(), m.robots.size(), m.objects.size()));
  for (std::size_t k = 0; k < m.robots.size(); ++k) {
    const auto& r = snap.robots[k];
    if (r.robot.robot() != m.robots[k])
      fail(fmt::format("{}: snapshot robot {} is not '{}'", where, k, world.robot(m.robots[k]).name()));
    if (static_cast<int>(r.config.size()) != world.robot(m.robots[k]).variableCount())
      fail(fmt::format("{}: the configuration of '{}' has {} values, not {}", where, world.robot(m.robots[k]).name(),
                       r.config.size(), world.robot(m.robots[k]).variableCount()));
  }
  for (std::size_t k = 0; k < m.objects.size(); ++k) {
    const hybrid::ObjectWhere& o = snap.objects[k];
    if (o.object != m.objects[k])
      fail(fmt::format("{}: snapshot object {} is not '{}'", where, k, world.robot(m.objects[k]).name()));
    const ObjectState s = objectState(m, o, where);
    const bool composed =
        s.kind == ObjectState::Kind::kHeld && snap.robots[static_cast<std::size_t>(s.holder)].robot.holds(o.object);
    if ((s.kind == ObjectState::Kind::kHeld) != composed)
      fail(fmt::format("{}: object '{}' is {} but its holder's composed robot {}", where, world.robot(o.object).name(),
                       s.kind == ObjectState::Kind::kHeld ? "held" : "not held",
                       composed ? "does not hold it" : "holds it"));
  }
  for (std::size_t k = 0; k < m.robots.size(); ++k)
    for (const geo::Attachment& a : snap.robots[k].robot.attachments()) {
      auto it = m.objectIndex.find(a.object);
      if (it == m.objectIndex.end() || !snap.objects[static_cast<std::size_t>(it->second)].held ||
          snap.objects[static_cast<std::size_t>(it->second)].holder != m.robots[k])
        fail(fmt::format("{}: '{}' holds '{}' but the snapshot does not say so", where, world.robot(m.robots[k]).name(),
                         world.robot(a.object).name()));
    }
}

// The robot of step `s` (index into World::robotIds(), -1 for none).
int stepRobot(const Model& m, const hybrid::SolutionStep& s, const std::string& name) {
  if (s.robot.valid()) {
    auto it = m.robotIndex.find(s.robot);
    if (it == m.robotIndex.end()) fail(name + ": its robot is not a robot of the world");
    return it->second;
  }
  if (s.kind != ActionKind::kSymbolic) fail(name + ": a " + std::string(hybrid::toString(s.kind)) + " needs its robot");
  return -1;
}

// A motion's mover, path and arc lengths; `current` is where its robot is, then where it ends.
void modelMotion(const Model& m, const hybrid::SolutionStep& s, const std::string& name, const hybrid::Snapshot& before,
                 Config& current, StepModel& st) {
  const geo::World& world = *m.world;
  const std::size_t r = static_cast<std::size_t>(st.robot);
  if (s.mover.robot() != s.robot) fail(name + ": the mover is not the step's robot");
  if (!(s.mover == before.robots[r].robot))
    fail(name + ": the mover is not the robot as the snapshot composes it (" + before.robots[r].robot.describe(world) +
         ")");
  if (s.path.size() < 2) fail(name + ": a motion needs a path of at least 2 configurations");
  const int dims = world.robot(s.robot).variableCount();
  for (const auto& q : s.path)
    if (static_cast<int>(q.size()) != dims)
      fail(fmt::format("{}: a path configuration has {} values, not {}", name, q.size(), dims));
  st.during = s.mover;
  st.space = motion::robotSpace(world, s.mover);
  for (const auto& q : s.path) st.path.push_back(toConfig(q));
  st.arc.push_back(0.0);
  for (std::size_t k = 1; k < st.path.size(); ++k)
    st.arc.push_back(st.arc.back() + st.space->distance(st.path[k - 1], st.path[k]));
  st.length = st.arc.back();
  if (st.space->distance(st.path.front(), current) > 1e-6)
    fail(name + ": the path does not start where the robot is (" + st.space->format(current) + ")");
  st.config = st.path.front();
  st.configAfter = st.path.back();
  current = st.path.back();
  for (const geo::Attachment& a : s.mover.attachments()) st.touched.insert(m.objectIndex.at(a.object));
}

// The objects whose state changes from `before` to `after`, and what they are during the step.
void modelChanges(const Model& m, const std::string& name, const hybrid::Snapshot& before,
                  const hybrid::Snapshot& after, StepModel& st) {
  const geo::World& world = *m.world;
  // Robots other than the step's own keep their composition.
  for (std::size_t k = 0; k < m.robots.size(); ++k)
    if (static_cast<int>(k) != st.robot && !(before.robots[k].robot == after.robots[k].robot))
      fail(fmt::format("{}: '{}' changes its loads in a step that is not its own", name,
                       world.robot(m.robots[k]).name()));
  for (std::size_t o = 0; o < m.objects.size(); ++o) {
    const ObjectState b = objectState(m, before.objects[o], name);
    const ObjectState a = objectState(m, after.objects[o], name);
    if (b == a) continue;
    StepModel::Change c;
    c.object = static_cast<int>(o);
    c.after = a;
    using K = ObjectState::Kind;
    if (b.kind == K::kHeld || a.kind == K::kHeld) {
      c.during.kind = K::kHeld;
      c.during.holder = b.kind == K::kHeld ? b.holder : a.holder;
      if (c.during.holder != st.robot || !st.during.holds(m.objects[o]))
        fail(fmt::format("{}: '{}' is taken or left by a step that does not hold it", name,
                         world.robot(m.objects[o]).name()));
    } else {
      c.during.kind = (b.kind == K::kResting || a.kind == K::kResting) ? K::kResting : K::kAbsent;
      c.during.pose = b.kind == K::kResting ? b.pose : a.pose;
    }
    st.changes.push_back(c);
    st.touched.insert(static_cast<int>(o));
  }
}

// Step `s` between snapshots `before` and `after`; `current` holds every robot's configuration.
StepModel modelStep(const Model& m, const hybrid::SolutionStep& s, const std::string& name,
                    const hybrid::Snapshot& before, const hybrid::Snapshot& after, std::vector<Config>& current) {
  const geo::World& world = *m.world;
  StepModel st;
  st.kind = s.kind;
  st.label = s.label;
  st.source = &s;
  st.robot = stepRobot(m, s, name);
  const std::size_t r = static_cast<std::size_t>(std::max(st.robot, 0));
  if (st.robot >= 0) {
    st.after = after.robots[r].robot;
    st.config = current[r];
    st.configAfter = current[r];
  }
  switch (s.kind) {
    case ActionKind::kMotion: modelMotion(m, s, name, before, current[r], st); break;
    case ActionKind::kComposition:
    case ActionKind::kDecomposition: {
      auto it = m.objectIndex.find(s.object);
      if (it == m.objectIndex.end()) fail(name + ": its object is not an object of the world");
      st.touched.insert(it->second);
      const bool composition = s.kind == ActionKind::kComposition;
      // The gripper's step: its fingers move (the configurations say where), not held at the
      // grasp's values as the search's composed robot has them.
      st.during = (composition ? after.robots[r].robot : before.robots[r].robot).withoutHolderValues();
      if (!st.during.holds(s.object))
        fail(fmt::format("{}: '{}' does not hold '{}' {} the step", name, world.robot(s.robot).name(),
                         world.robot(s.object).name(), composition ? "after" : "before"));
      break;
    }
    case ActionKind::kSymbolic:
      if (st.robot >= 0) st.during = before.robots[r].robot;
      break;
  }
  if (st.robot >= 0) {
    // The fingers of the grasps held before and after (those during a motion: its mover's).
    st.config = withFingers(world, before.robots[r].robot, st.config);
    st.configAfter = withFingers(world, after.robots[r].robot, st.configAfter);
    for (Config& q : st.path) q = withFingers(world, st.during, q);
    const bool grasp = s.kind == ActionKind::kComposition || s.kind == ActionKind::kDecomposition;
    if (grasp && st.config != st.configAfter) {
      st.gripper = true;
      st.space = motion::robotSpace(world, st.during);
      st.path = {st.config, st.configAfter};
      st.arc = {0.0, st.space->distance(st.config, st.configAfter)};
      st.length = st.arc.back();
    }
  }
  modelChanges(m, name, before, after, st);
  return st;
}

}  // namespace

Model buildModel(const geo::World& world, const hybrid::Solution& solution) {
  Model m;
  m.world = &world;
  m.robots = world.robotIds();
  m.objects = world.objectIds();
  for (std::size_t k = 0; k < m.robots.size(); ++k) m.robotIndex[m.robots[k]] = static_cast<int>(k);
  for (std::size_t k = 0; k < m.objects.size(); ++k) m.objectIndex[m.objects[k]] = static_cast<int>(k);

  const std::size_t n = solution.steps.size();
  auto snapshot = [&](std::size_t i) -> const hybrid::Snapshot& {
    return i < n ? solution.steps[i].before : solution.final;
  };
  checkSnapshot(m, snapshot(0), n ? stepName(0, solution.steps[0]) : "the final snapshot");
  for (std::size_t k = 0; k < m.robots.size(); ++k) {
    m.initialRobots.push_back(snapshot(0).robots[k].robot);
    m.initialConfigs.push_back(withFingers(world, m.initialRobots.back(), toConfig(snapshot(0).robots[k].config)));
  }
  for (const hybrid::ObjectWhere& o : snapshot(0).objects)
    m.initialObjects.push_back(objectState(m, o, "the first snapshot"));

  // Where every robot is in the solution's terms (fingers as the search has them).
  std::vector<Config> current;
  for (const auto& r : snapshot(0).robots) current.push_back(toConfig(r.config));
  for (std::size_t i = 0; i < n; ++i) {
    const hybrid::Snapshot& after = snapshot(i + 1);
    checkSnapshot(m, after, i + 1 < n ? stepName(i + 1, solution.steps[i + 1]) : "the final snapshot");
    m.steps.push_back(modelStep(m, solution.steps[i], stepName(i, solution.steps[i]), snapshot(i), after, current));
  }
  return m;
}

}  // namespace asymov::post::detail
