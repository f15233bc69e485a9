#pragma once
// Normalisation of a parsed PDDL domain and problem, the first half of grounding (grounder.hpp).
//
// Names become integers: objects (domain constants, then problem objects), predicates, functions,
// and per action a table of variables (its parameters, then every quantified variable), each with
// the set of objects of its type ("either" and subtypes resolved). Conditions are put in negation
// normal form (imply removed, negation pushed down to atoms and equalities) and simplified by what
// is already known: static atoms and equalities with only objects in them are decided.
//
// Each action's precondition is split into conjunctive schemas for the relaxed exploration:
// existential quantifiers at the top become extra parameters, and a disjunction is distributed
// (one schema per disjunct) only where it is needed to bind a parameter by a join. What remains
// (universal quantifiers, the other disjunctions) is kept as "complex" conjuncts that the grounder
// expands per ground instance, after static facts have decided most of it. Effects are flattened
// into groups sharing the same forall variables and condition; unconditional increases of
// total-cost become the action's cost terms.
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "pddl/ast.hpp"
#include "task/ground_tables.hpp"

namespace asymov::task::normal {

// A term: an object index (>= 0) or a variable (< 0, see variableTerm).
using Term = std::int32_t;
constexpr Term variableTerm(int v) { return -1 - v; }
constexpr bool isVariable(Term t) { return t < 0; }
constexpr int variableOf(Term t) { return -1 - t; }

struct Atom {
  std::int32_t predicate = -1;
  std::vector<Term> args;
};

// A condition in negation normal form.
struct Cond {
  enum class Kind : std::uint8_t { kTrue, kFalse, kAtom, kEquals, kAnd, kOr, kForall, kExists };
  Kind kind = Kind::kTrue;
  bool negated = false;        // kAtom, kEquals
  Atom atom;                   // kAtom; kEquals keeps its two terms in atom.args
  std::vector<Cond> children;  // kAnd, kOr; the body for kForall and kExists
  std::vector<int> vars;       // kForall, kExists

  static Cond constant(bool value) {
    Cond c;
    c.kind = value ? Kind::kTrue : Kind::kFalse;
    return c;
  }
};

// Add and delete effects under the same forall variables and condition.
struct EffectGroup {
  std::vector<int> vars;  // forall variables, enumerated over their domains
  Cond condition;         // kTrue when unconditional
  std::vector<Atom> adds, deletes;
};

// One summand of an action's cost: a number, or a function value looked up in the init.
struct CostTerm {
  std::int64_t number = 0;
  std::int32_t function = -1;  // index into Normalized::functions, -1 for a number
  std::vector<Term> args;
  SourceLocation where;
};

struct Action {
  std::string name;
  int numParameters = 0;
  std::vector<int> varDomain;  // per variable: index into Normalized::domains
  std::vector<EffectGroup> effects;
  std::vector<CostTerm> cost;
  SourceLocation where;
};

// A conjunctive part of an action's precondition.
struct Schema {
  int action = -1;
  std::vector<int> parameters;  // the variables the join binds: the action's, then existential
  std::vector<Atom> positive;   // static and fluent
  std::vector<Atom> negative;   // static and fluent
  std::vector<std::pair<Term, Term>> equal, distinct;
  std::vector<Cond> complex;  // expanded per ground instance
};

struct TypeDomain {
  std::vector<std::int32_t> objects;
  std::vector<std::uint8_t> member;  // per object
  bool all = false;                  // every object
};

struct Normalized {
  std::vector<std::string> objects;
  std::vector<TypeDomain> domains;  // domains[0] holds every object
  std::vector<std::string> predicates;
  std::vector<int> arity;
  std::vector<std::uint8_t> isStatic;  // no action adds or deletes it
  std::vector<std::string> functions;

  // Ground atoms, keyed by predicate. The init atoms are interned first; a static atom is true
  // exactly when it is in this table (the grounder interns fluent atoms only).
  grounding::TupleTable atoms;
  std::vector<std::int32_t> init;  // fluent init atoms
  std::int64_t staticInitAtoms = 0;
  grounding::TupleTable functionKeys;  // (function, objects) -> index into functionValues
  std::vector<double> functionValues;
  std::vector<SourceLocation> functionValueWhere;

  std::vector<Action> actions;
  std::vector<Schema> schemas;

  Cond goal;
  Cond goalUnfolded;  // the goal without static atoms decided, to name unreachable goal atoms
  std::vector<int> goalVarDomain;

  bool minimizeCost = false;
  SourceLocation problemWhere;
  std::string problemName;

  bool staticTrue(std::int32_t predicate, std::span<const std::int32_t> args) const {
    return atoms.find(predicate, args) >= 0;
  }
};

// Throws InputError for what only becomes visible here (unsupported increases, bad costs).
Normalized normalize(const pddl::Domain& domain, const pddl::Problem& problem);

}  // namespace asymov::task::normal
