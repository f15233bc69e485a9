#pragma once
// Relaxed reachability over the normalised schemas (normalize.hpp), the second step of grounding.
//
// A fixpoint in the delete relaxation, evaluated like datalog: every newly reached fluent atom is
// joined, semi-naively, against the facts reached before it, for each schema literal it can
// match; the join order of the other literals is chosen greedily by bound variables and estimated
// selectivity, with equalities, inequalities and static negative literals checked as soon as
// their variables are bound. A complete binding is an action instance; its complex conjuncts are
// expanded into ground DNF, each disjunct a candidate operator that fires once its positive
// fluent atoms are reached (counters per candidate, watch lists per atom). Firing expands the
// instance's effects (forall and when, per object) and reaches its add effects, conditional ones
// once their conditions are reached. Deletes are relaxed away except for one use: a negative fluent
// literal holds once its atom can be false (not in the init, or deleted by a fired effect), and a
// precondition with a literal and its negation never fires. Static facts are looked up, never reached.
#include <cstdint>
#include <vector>

#include "task/ground_dnf.hpp"
#include "task/ground_tables.hpp"
#include "task/normalize.hpp"

namespace asymov::task::grounding {

struct GroundEffect {
  std::int32_t atom;
  bool isAdd;
  std::uint32_t condBegin, condCount;  // literals in Exploration::condPool()
};

// An action with objects bound to its parameters.
struct Instance {
  std::int32_t action = -1;
  std::uint32_t effectBegin = 0, effectCount = 0;
  std::int64_t cost = 0;
  bool expanded = false;  // effects and cost computed (on the first firing)
};

// One conjunctive precondition of an instance.
struct Candidate {
  std::int32_t instance = -1;
  std::uint32_t litBegin = 0, litCount = 0;  // literals in Exploration::litPool()
  bool fired = false;
};

class Exploration {
 public:
  explicit Exploration(normal::Normalized& task);
  ~Exploration();
  Exploration(const Exploration&) = delete;
  Exploration& operator=(const Exploration&) = delete;

  // Runs the fixpoint; throws InputError for undefined cost values or a DNF blow-up.
  void run();

  bool reached(std::int32_t atom) const {
    return static_cast<std::size_t>(atom) < order_.size() && order_[static_cast<std::size_t>(atom)] >= 0;
  }
  // Whether the atom can be false: it is not in the init, or some reachable effect deletes it.
  bool complementReached(std::int32_t atom) const {
    return static_cast<std::size_t>(atom) >= complementReached_.size() ||
           complementReached_[static_cast<std::size_t>(atom)] != 0;
  }
  int numReached() const { return static_cast<int>(reached_.size()); }

  const std::vector<Instance>& instances() const { return instances_; }
  std::span<const std::int32_t> instanceArguments(std::int32_t instance) const {
    return instanceTable_.values(instance);
  }
  const std::vector<Candidate>& candidates() const { return candidates_; }
  const std::vector<Lit>& litPool() const { return litPool_; }
  const std::vector<GroundEffect>& effects() const { return effects_; }
  const std::vector<Lit>& condPool() const { return condPool_; }

 private:
  struct Plan;
  struct PlanBuilder;  // buildPlan's state (ground_reach.cpp)
  struct Rule {
    std::int32_t remaining;
    std::int32_t target;  // candidate, or the literal to reach
    bool isCandidate;
  };

  void buildPlans();
  Plan buildPlan(int schema, int delta);
  void reach(std::int32_t atom);
  void reachComplement(std::int32_t atom);
  void reachLiteral(Lit l) { litNegated(l) ? reachComplement(litAtom(l)) : reach(litAtom(l)); }
  bool literalReached(Lit l) const {
    return litNegated(l) ? complementReached_[static_cast<std::size_t>(litAtom(l))] != 0
                         : order_[static_cast<std::size_t>(litAtom(l))] >= 0;
  }
  void wakeWatchers(Lit l);
  // A rule firing `target` (a candidate, or a literal to reach) once every literal of
  // [begin, end) is reached; fires at once when they already are.
  void await(const Lit* begin, const Lit* end, std::int32_t target, bool isCandidate);
  void ensureAtomArrays();
  void execute(const Plan& plan, std::size_t step);
  bool unifyDelta(const Plan& plan, std::int32_t atom);
  void instantiate(int schema);
  void addCandidate(std::int32_t instance, const std::vector<Lit>& lits, bool unique);
  void watch(Lit l, std::int32_t rule);
  void fire(std::int32_t candidate);
  void expand(std::int32_t instance);
  void expandGroup(const normal::Action& action, const normal::EffectGroup& group, std::size_t varIndex);
  std::int64_t instanceCost(const normal::Action& action);

  normal::Normalized& task_;
  ConditionGrounder conditions_;

  // Join machinery.
  std::vector<Plan> plans_;                                 // see buildPlans
  std::vector<std::vector<std::pair<int, int>>> triggers_;  // per predicate: (schema, literal)
  std::vector<int> deltaPlan_;                              // per (schema, literal) flattened
  std::vector<int> schemaPlanBase_;
  std::vector<int> staticPlans_;  // plans run once, no fluent literal
  std::vector<JoinIndex> indexes_;
  std::vector<std::vector<int>> predicateIndexOwners_;     // per predicate: its indexes
  std::vector<std::vector<int>> predicateIndexes_;         // per predicate: fluent indexes to fill
  std::vector<std::int64_t> predicateSize_;                // init atoms per predicate
  std::vector<std::vector<std::int64_t>> distinctValues_;  // per predicate and position
  // A complex conjunct of a schema. Its DNF depends only on its free variables; when those are
  // fewer than the schema's parameters, it is cached per their values.
  struct ComplexPart {
    const normal::Cond* cond;
    std::vector<int> freeVars;
    bool cached;
  };
  std::vector<std::vector<ComplexPart>> complexOf_;  // per schema
  TupleTable dnfCacheKeys_;                          // (part id, free values) -> cache
  std::vector<Dnf> dnfCache_;
  std::vector<int> partIds_;                    // per schema: id of its first part
  std::vector<std::uint8_t> uniqueCandidates_;  // per schema
  std::vector<std::int32_t> env_;               // the binding of the join in progress
  std::vector<std::int32_t> expandEnv_;         // effects and costs (expanded from inside a join)
  std::vector<std::int32_t> key_, costKey_;
  std::int32_t deltaOrder_ = 0;

  // Reachability.
  std::vector<std::int32_t> order_;  // per atom: position in reached_, -1 when unreached
  std::vector<std::int32_t> reached_;
  std::vector<std::uint8_t> complementReached_;                      // per atom
  std::vector<std::int32_t> complementQueue_;                        // atoms whose complement was reached, in order
  std::vector<std::int32_t> watchHead_;                              // per literal
  std::vector<std::pair<std::int32_t, std::int32_t>> watchEntries_;  // (rule, next)
  std::vector<Rule> rules_;

  // Results.
  TupleTable instanceTable_;   // (action, parameter objects)
  TupleTable candidateTable_;  // (instance, literals)
  std::vector<Instance> instances_;
  std::vector<Candidate> candidates_;
  std::vector<Lit> litPool_;
  std::vector<GroundEffect> effects_;
  std::vector<Lit> condPool_;
  std::vector<Lit> lits_;
  Dnf dnf_, partDnf_;
};

}  // namespace asymov::task::grounding
