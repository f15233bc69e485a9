#pragma once
// Test helper of the post tests: builds a hybrid::Solution step by step in a world, keeping the
// snapshot of where every robot and object is before each step.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/world.hpp"
#include "hybrid/solution.hpp"

namespace asymov::post::testing {

namespace geo = asymov::geometry;
using hybrid::ActionKind;
using Q = std::vector<double>;
using Facts = std::vector<std::uint32_t>;

// Builds a hybrid::Solution step by step, keeping the snapshot of where everything is.
class SolutionBuilder {
 public:
  explicit SolutionBuilder(std::shared_ptr<const geo::World> world) : world_(std::move(world)) {
    for (geo::RobotId id : world_->robotIds())
      now_.robots.push_back({geo::ComposedRobot(id), world_->initialConfiguration(id)});
    for (geo::RobotId id : world_->objectIds()) {
      hybrid::ObjectWhere w;
      w.object = id;
      w.pose = world_->robot(id).linkPoses(world_->initialConfiguration(id)).front();
      now_.objects.push_back(w);
    }
  }

  geo::RobotId id(const std::string& name) const { return *world_->findRobot(name); }
  hybrid::Snapshot::RobotWhere& robot(const std::string& name) {
    for (auto& r : now_.robots)
      if (r.robot.robot() == id(name)) return r;
    throw std::logic_error(name);
  }
  hybrid::ObjectWhere& object(const std::string& name) {
    for (auto& o : now_.objects)
      if (o.object == id(name)) return o;
    throw std::logic_error(name);
  }

  // Before the first step: where a robot starts, whether an object is there.
  SolutionBuilder& place(const std::string& name, Q q) {
    robot(name).config = std::move(q);
    return *this;
  }
  SolutionBuilder& holding(const std::string& name, const std::string& objectName, int grasp) {
    robot(name).robot = geo::ComposedRobot(id(name)).withGrasp(*world_, id(objectName), grasp);
    object(objectName).held = true;
    object(objectName).holder = id(name);
    object(objectName).grasp = grasp;
    return *this;
  }
  SolutionBuilder& present(const std::string& name, bool present) {
    object(name).present = present;
    return *this;
  }

  // A motion of `name` (with its loads) through `waypoints` (the first is added: where it is).
  SolutionBuilder& motion(const std::string& name, std::vector<Q> waypoints, Facts pre = {}, Facts add = {},
                          Facts del = {}) {
    hybrid::SolutionStep s = step("(goto " + name + ")", ActionKind::kMotion, name, pre, add, del);
    s.mover = robot(name).robot;
    s.path.push_back(robot(name).config);
    for (Q& q : waypoints) s.path.push_back(std::move(q));
    robot(name).config = s.path.back();
    solution_.steps.push_back(std::move(s));
    return *this;
  }
  SolutionBuilder& compose(const std::string& name, const std::string& objectName, int grasp = 0, Facts pre = {},
                           Facts add = {}, Facts del = {}) {
    hybrid::SolutionStep s =
        step("(pick " + name + " " + objectName + ")", ActionKind::kComposition, name, pre, add, del);
    s.object = id(objectName);
    s.grasp = grasp;
    s.objectPose = object(objectName).pose;
    robot(name).robot = robot(name).robot.withGrasp(*world_, id(objectName), grasp);
    object(objectName).held = true;
    object(objectName).holder = id(name);
    object(objectName).grasp = grasp;
    solution_.steps.push_back(std::move(s));
    return *this;
  }
  SolutionBuilder& decompose(const std::string& name, Facts pre = {}, Facts add = {}, Facts del = {}) {
    const geo::ComposedRobot holder = robot(name).robot;
    const geo::RobotId objectId = holder.attachments().front().object;
    const std::string objectName = world_->robot(objectId).name();
    hybrid::SolutionStep s =
        step("(place " + name + " " + objectName + ")", ActionKind::kDecomposition, name, pre, add, del);
    s.object = objectId;
    s.grasp = object(objectName).grasp;
    const auto links = world_->robot(id(name)).linkPoses(robot(name).config);
    s.objectPose = holder.loadPose(*world_, 0, links);
    robot(name).robot = geo::ComposedRobot(id(name));
    object(objectName).held = false;
    object(objectName).holder = geo::RobotId();
    object(objectName).pose = s.objectPose;
    solution_.steps.push_back(std::move(s));
    return *this;
  }
  // A symbolic action, by `name` ("" for none); `removes` / `restores` objects as obstacles.
  SolutionBuilder& symbolic(const std::string& label, const std::string& name, Facts pre = {}, Facts add = {},
                            Facts del = {}, const std::string& removes = "", const std::string& restores = "") {
    hybrid::SolutionStep s = step(label, ActionKind::kSymbolic, name, pre, add, del);
    if (!removes.empty()) object(removes).present = false;
    if (!restores.empty()) object(restores).present = true;
    solution_.steps.push_back(std::move(s));
    return *this;
  }

  hybrid::Solution done() {
    hybrid::Solution out = solution_;
    out.final = now_;
    return out;
  }

 private:
  hybrid::SolutionStep step(const std::string& label, ActionKind kind, const std::string& name, Facts pre, Facts add,
                            Facts del) {
    hybrid::SolutionStep s;
    s.label = label;
    s.kind = kind;
    if (!name.empty()) s.robot = id(name);
    s.preconditions = std::move(pre);
    s.adds = std::move(add);
    s.deletes = std::move(del);
    s.before = now_;
    return s;
  }

  std::shared_ptr<const geo::World> world_;
  hybrid::Snapshot now_;
  hybrid::Solution solution_;
};

}  // namespace asymov::post::testing
