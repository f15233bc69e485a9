#pragma once
// A hybrid problem, loaded and checked: the links file with the world, domain and problem it
// names, the grounded task, the geometric kind of every grounded action, and tables that map
// the task's objects and `on` facts to the links' entities and positions.
//
//   auto problem = hybrid::HybridProblem::load("examples/forklifts/problem1.links.yaml");
//
// Every inconsistency is an InputError with a file and line (from io::validateLinks or from the
// classification of actions), before any search starts.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/world.hpp"
#include "hybrid/action_kinds.hpp"
#include "hybrid/ids.hpp"
#include "io/links.hpp"
#include "io/links_loader.hpp"
#include "task/task.hpp"

namespace asymov::hybrid {

// A PDDL robot, object or composition (a thing that has `on` facts).
struct EntityInfo {
  int object = -1;  // task object index
  std::string name;
  io::EntityKind kind = io::EntityKind::kRobot;
  geometry::RobotId robot;  // the world robot (robots, compositions) or object (objects)
  geometry::RobotId load;   // compositions: the object it takes (the last one it holds)
  std::vector<int> grasps;  // compositions: the grasps allowed (World::grasps(load) indices)
  // Compositions: the entity holding the others (the robot, or a composition holding the
  // objects taken before: io::LinksComposition::robot), and the joint group that reaches the
  // grasp with the values it carries the load at (io::LinksComposition reach, carry).
  EntityId inner;
  int reachGroup = -1;
  std::vector<std::pair<int, double>> carry;
};

// A symbolic position (belongs-to p entity road) and its geometric meaning.
struct PositionInfo {
  int object = -1;  // task object index
  EntityId entity;
  const io::LinksPosition* links = nullptr;
};

// A geometric side effect: `object` is an obstacle while `fact` has truth value `presentWhile`.
// When the task has no such fact (it never changes), `constantValue` is its value.
struct EffectInfo {
  const io::LinksEffect* links = nullptr;
  std::optional<task::FactId> fact;
  bool constantValue = false;
  geometry::RobotId object;
};

// Not copyable: PositionInfo::links and EffectInfo::links point into `linked.links`, whose
// vectors keep their elements where they are when the problem is moved, not when it is copied.
// The planner and the geometric model share one problem through a shared_ptr.
class HybridProblem {
 public:
  static HybridProblem load(const std::filesystem::path& linksFile);
  // From parts already loaded (tests).
  static HybridProblem fromLinked(io::LinkedProblem linked);
  // The same, shared (what HybridPlanner and GeometricModel take).
  static std::shared_ptr<const HybridProblem> share(HybridProblem problem) {
    return std::make_shared<const HybridProblem>(std::move(problem));
  }

  HybridProblem() = default;
  HybridProblem(const HybridProblem&) = delete;
  HybridProblem& operator=(const HybridProblem&) = delete;
  HybridProblem(HybridProblem&&) noexcept = default;
  HybridProblem& operator=(HybridProblem&&) noexcept = default;

  io::LinkedProblem linked;
  task::Task task;
  bool goalReachable = true;  // in the delete relaxation of the task
  std::vector<std::string> unreachableGoals;
  std::vector<ActionGeometry> actions;    // one per operator
  std::vector<Composition> compositions;  // by task object index
  std::vector<EntityInfo> entities;
  std::vector<PositionInfo> positions;
  std::vector<EffectInfo> effects;
  std::vector<EntityId> entityOfObject;      // task object -> entity (invalid: none)
  std::vector<PositionId> positionOfObject;  // task object -> position (invalid: none)
  // Per task fact: (entity, position) for an `on` fact, else invalid ids.
  std::vector<std::pair<EntityId, PositionId>> onFacts;

  const geometry::World& world() const { return *linked.world; }
  const io::Links& links() const { return linked.links; }
  const EntityInfo& entity(EntityId e) const { return entities.at(e.index()); }
  const PositionInfo& position(PositionId p) const { return positions.at(p.index()); }
  // The entity of a task object (invalid when it is none), and likewise its position.
  EntityId entityOfTaskObject(int object) const { return entityOfObject.at(static_cast<std::size_t>(object)); }
  PositionId positionOfTaskObject(int object) const { return positionOfObject.at(static_cast<std::size_t>(object)); }
  EntityId entityNamed(const std::string& name) const;      // invalid when unknown
  PositionId positionNamed(const std::string& name) const;  // invalid when unknown
  // The composition of `robot` (entity: a robot, or a composition) taking `object` (entity),
  // invalid when none.
  EntityId compositionOf(EntityId robotEntity, EntityId objectEntity) const;
  // The robot entity of a world robot, invalid when the problem has none.
  EntityId robotEntity(geometry::RobotId robot) const;
};

}  // namespace asymov::hybrid
