#pragma once
// The grounded planning task: flat, index-based data read through cheap views.
//
// After grounding (grounder.hpp) a task is propositional STRIPS with conditional effects and
// non-negative integer action costs:
//   - facts are numbered 0..numFacts()-1; every precondition and effect condition is a set of
//     facts that must be true (negative literals were compiled into complement facts "(not p)"
//     that the effects keep in step);
//   - applying an operator evaluates every effect condition in the old state, then applies the
//     deletes, then the adds (so an add wins over a delete of the same fact, as in PDDL);
//   - the goal is a set of facts.
// Static facts are compiled away. Names keep the PDDL spelling for output, and each fact and
// operator remembers its predicate/schema and objects so that the hybrid layer can read them.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/strong_id.hpp"

namespace asymov::task {

using FactId = StrongId<struct FactTag>;
using OperatorId = StrongId<struct OperatorTag>;
using Cost = std::int64_t;

// A (possibly conditional) effect of an operator: when every fact of `conditions` holds in the
// state the operator is applied to, `fact` is added (isAdd) or deleted.
struct EffectView {
  std::span<const FactId> conditions;
  FactId fact;
  bool isAdd;
};

class Task {
 public:
  struct FactInfo {
    std::string name;                     // "(at truck1 depot)"; "(not (at truck1 depot))" for complements
    std::int32_t predicate = -1;          // index into predicateNames(), -1 for internal facts
    std::vector<std::int32_t> arguments;  // indices into objectNames()
    bool negated = false;                 // a complement fact
  };

  // ---- facts
  int numFacts() const { return static_cast<int>(facts_.size()); }
  const FactInfo& fact(FactId f) const { return facts_[f.index()]; }
  const std::string& factName(FactId f) const { return facts_[f.index()].name; }

  // ---- operators
  int numOperators() const { return static_cast<int>(operators_.size()); }
  const std::string& operatorName(OperatorId o) const { return operators_[o.index()].name; }
  Cost operatorCost(OperatorId o) const { return operators_[o.index()].cost; }
  std::span<const FactId> preconditions(OperatorId o) const;
  int numEffects(OperatorId o) const { return operators_[o.index()].effectCount; }
  EffectView effect(OperatorId o, int i) const;
  // Schema (action) index into schemaNames() and the objects bound to its parameters.
  std::int32_t operatorSchema(OperatorId o) const { return operators_[o.index()].schema; }
  std::span<const std::int32_t> operatorArguments(OperatorId o) const;
  // Internal operators (introduced by normalisation, e.g. to reach a disjunctive goal) are not
  // printed in plans.
  bool isInternal(OperatorId o) const { return operators_[o.index()].schema < 0; }

  // ---- initial state and goal
  const std::vector<FactId>& initialFacts() const { return initial_; }
  const std::vector<FactId>& goal() const { return goal_; }

  // ---- names
  const std::vector<std::string>& objectNames() const { return objects_; }
  const std::vector<std::string>& predicateNames() const { return predicates_; }
  const std::vector<std::string>& schemaNames() const { return schemas_; }

  // True when the problem minimises total-cost (costs come from increase effects); otherwise
  // every non-internal operator costs 1 and internal ones 0.
  bool usesActionCosts() const { return actionCosts_; }

  // ---- construction (used by the grounder and by tests that build tasks by hand)
  void setNames(std::vector<std::string> objects, std::vector<std::string> predicates,
                std::vector<std::string> schemas);
  FactId addFact(FactInfo info);
  struct EffectSpec {
    std::vector<FactId> conditions;
    FactId fact;
    bool isAdd = true;
  };
  OperatorId addOperator(std::string name, Cost cost, const std::vector<FactId>& preconditions,
                         const std::vector<EffectSpec>& effects, std::int32_t schema = 0,
                         const std::vector<std::int32_t>& arguments = {});
  void setInitial(std::vector<FactId> facts) { initial_ = std::move(facts); }
  void setGoal(std::vector<FactId> facts) { goal_ = std::move(facts); }
  void setUsesActionCosts(bool b) { actionCosts_ = b; }

 private:
  struct OperatorData {
    std::string name;
    Cost cost = 1;
    std::uint32_t preBegin = 0, preCount = 0;
    std::uint32_t effectBegin = 0;
    std::int32_t effectCount = 0;
    std::int32_t schema = 0;
    std::uint32_t argBegin = 0, argCount = 0;
  };
  struct EffectData {
    std::uint32_t condBegin = 0, condCount = 0;
    FactId fact;
    bool isAdd = true;
  };

  std::vector<FactInfo> facts_;
  std::vector<OperatorData> operators_;
  std::vector<EffectData> effects_;
  std::vector<FactId> factPool_;  // preconditions and effect conditions
  std::vector<std::int32_t> argPool_;
  std::vector<FactId> initial_, goal_;
  std::vector<std::string> objects_, predicates_, schemas_;
  bool actionCosts_ = false;
};

}  // namespace asymov::task
