#pragma once
// The typed syntax tree of a PDDL 2.1 domain and problem, as the parser produces it.
//
// Every name is lower-case (PDDL is case-insensitive). Every node keeps the place in the source
// it came from, so that later stages (grounding, validation, the hybrid layer) can still point
// the user at the right line. The tree is already checked: predicates and objects exist, arities
// match, variables are bound, types are declared (see parser.hpp).
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace asymov::pddl {

// A name with its (possibly "either") type list, as in "?x - (either truck car)".
// An empty type list means the root type "object".
struct TypedName {
  std::string name;
  std::vector<std::string> types;
  SourceLocation where;
};

struct TypeDecl {
  std::string name;
  std::vector<std::string> parents;  // "object" when none was given; several for "either"
  SourceLocation where;
};

struct PredicateDecl {
  std::string name;
  std::vector<TypedName> parameters;
  SourceLocation where;
};

// A numeric function. Only what :action-costs allows is accepted: (total-cost) and functions
// whose values are fixed in the problem's init and used as increase amounts.
struct FunctionDecl {
  std::string name;
  std::vector<TypedName> parameters;
  SourceLocation where;
};

// A term in an atom: a variable ("?x") or an object/constant name.
struct Term {
  bool isVariable = false;
  std::string name;  // with the leading '?' for variables
  SourceLocation where;
};

// A predicate applied to terms; also used for ground atoms in the problem's init.
struct Atom {
  std::string predicate;
  std::vector<Term> arguments;
  SourceLocation where;
};

// A goal description (precondition, goal, condition of a conditional effect).
struct Condition {
  enum class Kind {
    kAtom,    // atom
    kEquals,  // (= t1 t2), needs :equality; atom.arguments holds both terms
    kNot,     // children[0]
    kAnd,     // children (empty = true)
    kOr,      // children (empty = false)
    kImply,   // children[0] -> children[1]
    kExists,  // variables, children[0]
    kForall,  // variables, children[0]
  };
  Kind kind = Kind::kAnd;
  Atom atom;
  std::vector<Condition> children;
  std::vector<TypedName> variables;
  SourceLocation where;
};

// A numeric expression, as allowed in an increase of total-cost.
struct NumericExpression {
  enum class Kind { kNumber, kFunction };
  Kind kind = Kind::kNumber;
  double number = 0.0;
  Atom function;  // function name in `predicate`, its arguments
  SourceLocation where;
};

struct Effect {
  enum class Kind {
    kAnd,       // children
    kAdd,       // atom
    kDelete,    // (not atom)
    kForall,    // variables, children[0]
    kWhen,      // condition, children[0]
    kIncrease,  // (increase (total-cost) amount)
  };
  Kind kind = Kind::kAnd;
  Atom atom;
  std::vector<Effect> children;
  std::vector<TypedName> variables;
  std::optional<Condition> condition;
  NumericExpression amount;
  SourceLocation where;
};

struct ActionDecl {
  std::string name;
  std::vector<TypedName> parameters;
  Condition precondition;  // kAnd with no children when absent
  Effect effect;           // kAnd with no children when absent
  SourceLocation where;
};

struct Domain {
  std::string name;
  std::string file;
  std::vector<std::string> requirements;  // without the leading ':'
  std::vector<TypeDecl> types;            // declared types, "object" not included
  std::vector<TypedName> constants;
  std::vector<PredicateDecl> predicates;
  std::vector<FunctionDecl> functions;
  std::vector<ActionDecl> actions;
  SourceLocation where;

  bool hasRequirement(const std::string& r) const;
  const PredicateDecl* findPredicate(const std::string& name) const;
  const FunctionDecl* findFunction(const std::string& name) const;
  const ActionDecl* findAction(const std::string& name) const;
  // True when `type` equals `ancestor` or descends from it.
  bool isSubtype(const std::string& type, const std::string& ancestor) const;
};

// (= (f o1 o2) 3) in the problem's init.
struct FunctionValue {
  Atom function;  // ground arguments
  double value = 0.0;
  SourceLocation where;
};

struct Problem {
  std::string name;
  std::string file;
  std::string domainName;
  std::vector<TypedName> objects;
  std::vector<Atom> init;  // ground atoms, true initially
  std::vector<FunctionValue> initValues;
  Condition goal;
  bool minimizeTotalCost = false;  // (:metric minimize (total-cost))
  SourceLocation where;
};

}  // namespace asymov::pddl
