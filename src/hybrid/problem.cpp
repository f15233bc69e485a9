#include "hybrid/problem.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "task/grounder.hpp"

namespace asymov::hybrid {

namespace {

int indexOf(const std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

}  // namespace

HybridProblem HybridProblem::load(const std::filesystem::path& linksFile) {
  return fromLinked(io::loadLinkedProblem(linksFile));
}

HybridProblem HybridProblem::fromLinked(io::LinkedProblem linked) {
  HybridProblem hp;
  hp.linked = std::move(linked);
  task::GroundingResult g = task::ground(*hp.linked.domain, *hp.linked.problem);
  hp.task = std::move(g.task);
  hp.goalReachable = g.goalReachable;
  hp.unreachableGoals = std::move(g.unreachableGoals);
  hp.compositions = compositionsOf(*hp.linked.problem, hp.task);
  hp.actions = classifyActions(hp.task, *hp.linked.domain, hp.compositions);

  const auto& objects = hp.task.objectNames();
  const io::Links& links = hp.linked.links;
  hp.entityOfObject.assign(objects.size(), EntityId());
  hp.positionOfObject.assign(objects.size(), PositionId());
  for (const io::LinksEntity& e : links.entities) {
    EntityInfo info;
    info.object = indexOf(objects, e.name);
    info.name = e.name;
    info.kind = e.kind;
    info.robot = e.world;
    if (e.kind == io::EntityKind::kComposition) {
      const io::LinksComposition* c = links.findComposition(e.name);
      if (!c) throw InputError(e.where, "composition '" + e.name + "' is not declared");
      info.robot = c->robotId;
      info.load = c->objectId;
      info.grasps = c->grasps;
    }
    if (info.object >= 0)
      hp.entityOfObject[static_cast<std::size_t>(info.object)] =
          EntityId(static_cast<std::int32_t>(hp.entities.size()));
    hp.entities.push_back(std::move(info));
  }
  // Compositions the links declare but the entity list does not hold (validateLinks adds them;
  // this keeps the tables whole either way).
  for (const io::LinksComposition& c : links.compositions) {
    if (hp.entityNamed(c.name).valid()) continue;
    EntityInfo info;
    info.object = indexOf(objects, c.name);
    info.name = c.name;
    info.kind = io::EntityKind::kComposition;
    info.robot = c.robotId;
    info.load = c.objectId;
    info.grasps = c.grasps;
    if (info.object >= 0)
      hp.entityOfObject[static_cast<std::size_t>(info.object)] =
          EntityId(static_cast<std::int32_t>(hp.entities.size()));
    hp.entities.push_back(std::move(info));
  }
  for (const io::LinksPosition& p : links.positions) {
    PositionInfo info;
    info.object = indexOf(objects, p.name);
    info.entity = hp.entityNamed(p.entity);
    info.links = &p;
    if (!info.entity.valid())
      throw InputError(p.where, "position '" + p.name + "' names unknown entity '" + p.entity + "'");
    if (info.object >= 0)
      hp.positionOfObject[static_cast<std::size_t>(info.object)] =
          PositionId(static_cast<std::int32_t>(hp.positions.size()));
    hp.positions.push_back(info);
  }

  const int on = indexOf(hp.task.predicateNames(), "on");
  hp.onFacts.assign(static_cast<std::size_t>(hp.task.numFacts()), {EntityId(), PositionId()});
  for (int f = 0; f < hp.task.numFacts(); ++f) {
    const auto& info = hp.task.fact(task::FactId(f));
    if (info.predicate != on || info.negated || info.arguments.size() != 2) continue;
    const EntityId e = hp.entityOfObject[static_cast<std::size_t>(info.arguments[0])];
    const PositionId p = hp.positionOfObject[static_cast<std::size_t>(info.arguments[1])];
    if (!e.valid() || !p.valid()) continue;
    hp.onFacts[static_cast<std::size_t>(f)] = {e, p};
  }

  for (const io::LinksEffect& e : links.effects) {
    EffectInfo info;
    info.links = &e;
    if (!e.object) {
      throw InputError(e.where,
                       std::string("the obstacle '") + e.obstacle +
                           "' of a geometric effect is a static body; only objects of the world can be "
                           "switched on and off (declare it under `objects` in the world file)",
                       /*unsupported=*/true);
    }
    info.object = *e.object;
    const std::string name = e.fact();
    for (int f = 0; f < hp.task.numFacts(); ++f)
      if (hp.task.factName(task::FactId(f)) == name) info.fact = task::FactId(f);
    if (!info.fact) {
      // The fact never changes: its value is its initial one.
      for (const auto& atom : hp.linked.problem->init) {
        if (atom.predicate != e.predicate || atom.arguments.size() != e.arguments.size()) continue;
        bool same = true;
        for (std::size_t i = 0; i < atom.arguments.size(); ++i) same = same && atom.arguments[i].name == e.arguments[i];
        if (same) info.constantValue = true;
      }
    }
    hp.effects.push_back(info);
  }
  return hp;
}

EntityId HybridProblem::entityNamed(const std::string& name) const {
  for (std::size_t i = 0; i < entities.size(); ++i)
    if (entities[i].name == name) return EntityId(static_cast<std::int32_t>(i));
  return EntityId();
}

PositionId HybridProblem::positionNamed(const std::string& name) const {
  for (std::size_t i = 0; i < positions.size(); ++i)
    if (positions[i].links->name == name) return PositionId(static_cast<std::int32_t>(i));
  return PositionId();
}

EntityId HybridProblem::compositionOf(EntityId robotEntity, EntityId objectEntity) const {
  const EntityInfo& r = entity(robotEntity);
  const EntityInfo& o = entity(objectEntity);
  for (std::size_t i = 0; i < entities.size(); ++i)
    if (entities[i].kind == io::EntityKind::kComposition && entities[i].robot == r.robot && entities[i].load == o.robot)
      return EntityId(static_cast<std::int32_t>(i));
  return EntityId();
}

EntityId HybridProblem::robotEntity(geometry::RobotId robot) const {
  for (std::size_t i = 0; i < entities.size(); ++i)
    if (entities[i].kind == io::EntityKind::kRobot && entities[i].robot == robot)
      return EntityId(static_cast<std::int32_t>(i));
  return EntityId();
}

}  // namespace asymov::hybrid
