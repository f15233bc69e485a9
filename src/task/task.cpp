#include "task/task.hpp"

#include <stdexcept>

namespace asymov::task {

std::span<const FactId> Task::preconditions(OperatorId o) const {
  const OperatorData& op = operators_[o.index()];
  return {factPool_.data() + op.preBegin, op.preCount};
}

EffectView Task::effect(OperatorId o, int i) const {
  const EffectData& e = effects_[operators_[o.index()].effectBegin + static_cast<std::uint32_t>(i)];
  return {{factPool_.data() + e.condBegin, e.condCount}, e.fact, e.isAdd};
}

std::span<const std::int32_t> Task::operatorArguments(OperatorId o) const {
  const OperatorData& op = operators_[o.index()];
  return {argPool_.data() + op.argBegin, op.argCount};
}

void Task::setNames(std::vector<std::string> objects, std::vector<std::string> predicates,
                    std::vector<std::string> schemas) {
  objects_ = std::move(objects);
  predicates_ = std::move(predicates);
  schemas_ = std::move(schemas);
}

FactId Task::addFact(FactInfo info) {
  facts_.push_back(std::move(info));
  return FactId(static_cast<FactId::rep>(facts_.size() - 1));
}

OperatorId Task::addOperator(std::string name, Cost cost, const std::vector<FactId>& preconditions,
                             const std::vector<EffectSpec>& effects, std::int32_t schema,
                             const std::vector<std::int32_t>& arguments) {
  if (cost < 0) throw std::invalid_argument("Task::addOperator: negative cost for " + name);
  auto checkFact = [&](FactId f) {
    if (!f.valid() || f.index() >= facts_.size())
      throw std::invalid_argument("Task::addOperator: unknown fact in " + name);
  };
  OperatorData op;
  op.name = std::move(name);
  op.cost = cost;
  op.schema = schema;
  op.preBegin = static_cast<std::uint32_t>(factPool_.size());
  op.preCount = static_cast<std::uint32_t>(preconditions.size());
  for (FactId f : preconditions) {
    checkFact(f);
    factPool_.push_back(f);
  }
  op.effectBegin = static_cast<std::uint32_t>(effects_.size());
  op.effectCount = static_cast<std::int32_t>(effects.size());
  for (const EffectSpec& spec : effects) {
    checkFact(spec.fact);
    EffectData e;
    e.condBegin = static_cast<std::uint32_t>(factPool_.size());
    e.condCount = static_cast<std::uint32_t>(spec.conditions.size());
    for (FactId f : spec.conditions) {
      checkFact(f);
      factPool_.push_back(f);
    }
    e.fact = spec.fact;
    e.isAdd = spec.isAdd;
    effects_.push_back(e);
  }
  op.argBegin = static_cast<std::uint32_t>(argPool_.size());
  op.argCount = static_cast<std::uint32_t>(arguments.size());
  argPool_.insert(argPool_.end(), arguments.begin(), arguments.end());
  operators_.push_back(std::move(op));
  return OperatorId(static_cast<OperatorId::rep>(operators_.size() - 1));
}

}  // namespace asymov::task
