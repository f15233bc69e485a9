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

void setComposition(EntityInfo& info, const io::LinksComposition& c) {
  info.robot = c.robotId;
  info.load = c.objectId;
  info.grasps = c.grasps;
  info.reachGroup = c.reachGroup;
  info.carry = c.carry;
}

void addEntity(HybridProblem& hp, EntityInfo info) {
  info.object = indexOf(hp.task.objectNames(), info.name);
  if (info.object >= 0)
    hp.entityOfObject[static_cast<std::size_t>(info.object)] = EntityId(static_cast<std::int32_t>(hp.entities.size()));
  hp.entities.push_back(std::move(info));
}

// The entity table: the links' robots, objects and compositions, with each composition's inner
// entity.
void addEntities(HybridProblem& hp) {
  const io::Links& links = hp.linked.links;
  const auto& objects = hp.task.objectNames();
  hp.entityOfObject.assign(objects.size(), EntityId());
  hp.positionOfObject.assign(objects.size(), PositionId());
  for (const io::LinksEntity& e : links.entities) {
    EntityInfo info;
    info.name = e.name;
    info.kind = e.kind;
    info.robot = e.world;
    if (e.kind == io::EntityKind::kComposition) {
      const io::LinksComposition* c = links.findComposition(e.name);
      if (!c) throw InputError(e.where, "composition '" + e.name + "' is not declared");
      setComposition(info, *c);
    }
    addEntity(hp, std::move(info));
  }
  // Compositions the links declare but the entity list does not hold (validateLinks adds them;
  // this keeps the tables whole either way).
  for (const io::LinksComposition& c : links.compositions) {
    if (hp.entityNamed(c.name).valid()) continue;
    EntityInfo info;
    info.name = c.name;
    info.kind = io::EntityKind::kComposition;
    setComposition(info, c);
    addEntity(hp, std::move(info));
  }
  for (EntityInfo& info : hp.entities) {
    if (info.kind != io::EntityKind::kComposition) continue;
    info.inner = hp.entityNamed(links.findComposition(info.name)->robot);
    if (!info.inner.valid())
      throw InputError(links.findComposition(info.name)->where,
                       "composition '" + info.name + "': its robot is not an entity of the problem");
  }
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

  const io::Links& links = hp.linked.links;
  addEntities(hp);
  const auto& objects = hp.task.objectNames();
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
  const EntityInfo& o = entity(objectEntity);
  for (std::size_t i = 0; i < entities.size(); ++i)
    if (entities[i].kind == io::EntityKind::kComposition && entities[i].inner == robotEntity &&
        entities[i].load == o.robot)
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
