#include "hybrid/action_kinds.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace asymov::hybrid {

namespace {

int indexOf(const std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

struct OnChange {
  int entity;
  int position;
};

}  // namespace

std::vector<Composition> compositionsOf(const pddl::Problem& problem, const task::Task& task) {
  std::vector<Composition> out;
  const auto& objects = task.objectNames();
  for (const auto& atom : problem.init) {
    if (atom.predicate != "compose" || atom.arguments.size() != 3) continue;
    Composition c{indexOf(objects, atom.arguments[0].name), indexOf(objects, atom.arguments[1].name),
                  indexOf(objects, atom.arguments[2].name)};
    if (c.robot >= 0 && c.object >= 0 && c.composed >= 0) out.push_back(c);
  }
  return out;
}

std::vector<ActionGeometry> classifyActions(const task::Task& task, const pddl::Domain& domain,
                                            const std::vector<Composition>& compositions) {
  const int onPredicate = indexOf(task.predicateNames(), "on");
  std::vector<ActionGeometry> out(static_cast<std::size_t>(task.numOperators()));
  for (int o = 0; o < task.numOperators(); ++o) {
    const task::OperatorId op(o);
    auto fail = [&](const std::string& why) {
      SourceLocation where;
      if (!task.isInternal(op)) {
        const auto* action = domain.findAction(task.schemaNames()[static_cast<std::size_t>(task.operatorSchema(op))]);
        if (action) where = action->where;
      }
      throw InputError(where, "action " + task.operatorName(op) + " " + why);
    };
    std::vector<OnChange> deleted, added;
    for (int e = 0; e < task.numEffects(op); ++e) {
      const task::EffectView effect = task.effect(op, e);
      const auto& fact = task.fact(effect.fact);
      if (onPredicate < 0 || fact.predicate != onPredicate || fact.negated) continue;
      if (!effect.conditions.empty())
        fail("changes an `on` fact under a condition; the hybrid planner needs unconditional `on` effects");
      (effect.isAdd ? added : deleted).push_back({fact.arguments.at(0), fact.arguments.at(1)});
    }
    ActionGeometry& g = out[static_cast<std::size_t>(o)];
    if (deleted.empty() && added.empty()) continue;  // symbolic
    if (deleted.size() == 1 && added.size() == 1) {
      if (deleted[0].entity != added[0].entity)
        fail("deletes an `on` fact of one entity and adds one of another: neither a motion nor a (de)composition");
      g.kind = ActionKind::kMotion;
      g.entity = deleted[0].entity;
      g.from = deleted[0].position;
      g.to = added[0].position;
      continue;
    }
    const bool composing = deleted.size() == 2 && added.size() == 1;
    const bool decomposing = deleted.size() == 1 && added.size() == 2;
    if (!composing && !decomposing)
      fail("deletes " + std::to_string(deleted.size()) + " and adds " + std::to_string(added.size()) +
           " `on` facts: a motion changes one, a composition or decomposition three");
    const OnChange whole = composing ? added[0] : deleted[0];
    const std::vector<OnChange>& parts = composing ? deleted : added;
    const Composition* match = nullptr;
    for (const auto& c : compositions) {
      if (c.composed != whole.entity) continue;
      if ((c.robot == parts[0].entity && c.object == parts[1].entity) ||
          (c.robot == parts[1].entity && c.object == parts[0].entity))
        match = &c;
    }
    if (!match)
      fail("joins or splits " + task.objectNames()[static_cast<std::size_t>(whole.entity)] +
           " but the problem has no matching (compose robot object " +
           task.objectNames()[static_cast<std::size_t>(whole.entity)] + ") fact");
    g.kind = composing ? ActionKind::kComposition : ActionKind::kDecomposition;
    g.robot = match->robot;
    g.object = match->object;
    g.composed = match->composed;
    g.composedPosition = whole.position;
    for (const auto& p : parts) (p.entity == match->robot ? g.robotPosition : g.objectPosition) = p.position;
  }
  return out;
}

}  // namespace asymov::hybrid
