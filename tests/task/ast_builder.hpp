#pragma once
// Helpers to build small PDDL syntax trees (pddl/ast.hpp) by hand in tests, without the parser.
//
// Terms are strings: "?x" is a variable, anything else an object or constant. Typed names are
// written "?x - truck" or "?x - (either truck car)"; without " - " the type is object.
#include <initializer_list>
#include <string>
#include <vector>

#include "pddl/ast.hpp"

namespace asymov::test {

inline pddl::Term term(const std::string& s) {
  pddl::Term t;
  t.isVariable = !s.empty() && s[0] == '?';
  t.name = s;
  return t;
}

inline pddl::TypedName typed(const std::string& spec) {
  pddl::TypedName out;
  const auto dash = spec.find(" - ");
  out.name = spec.substr(0, dash);
  if (dash == std::string::npos) return out;
  std::string type = spec.substr(dash + 3);
  if (type.rfind("(either ", 0) == 0) {
    type = type.substr(8, type.size() - 9);
    std::size_t start = 0;
    while (start < type.size()) {
      std::size_t end = type.find(' ', start);
      if (end == std::string::npos) end = type.size();
      if (end > start) out.types.push_back(type.substr(start, end - start));
      start = end + 1;
    }
  } else {
    out.types.push_back(type);
  }
  return out;
}

inline std::vector<pddl::TypedName> typedList(std::initializer_list<std::string> specs) {
  std::vector<pddl::TypedName> out;
  for (const std::string& s : specs) out.push_back(typed(s));
  return out;
}

inline pddl::Atom atomOf(const std::string& predicate, std::initializer_list<std::string> args) {
  pddl::Atom a;
  a.predicate = predicate;
  for (const std::string& s : args) a.arguments.push_back(term(s));
  return a;
}

// ---- conditions

using Cond = pddl::Condition;

inline Cond atom(const std::string& predicate, std::initializer_list<std::string> args = {}) {
  Cond c;
  c.kind = Cond::Kind::kAtom;
  c.atom = atomOf(predicate, args);
  return c;
}

inline Cond eq(const std::string& a, const std::string& b) {
  Cond c;
  c.kind = Cond::Kind::kEquals;
  c.atom = atomOf("=", {a, b});
  return c;
}

inline Cond junction(Cond::Kind kind, std::vector<Cond> children) {
  Cond c;
  c.kind = kind;
  c.children = std::move(children);
  return c;
}

inline Cond and_(std::vector<Cond> children) { return junction(Cond::Kind::kAnd, std::move(children)); }
inline Cond or_(std::vector<Cond> children) { return junction(Cond::Kind::kOr, std::move(children)); }
inline Cond not_(Cond child) { return junction(Cond::Kind::kNot, {std::move(child)}); }
inline Cond imply(Cond a, Cond b) { return junction(Cond::Kind::kImply, {std::move(a), std::move(b)}); }

inline Cond quantified(Cond::Kind kind, std::initializer_list<std::string> vars, Cond body) {
  Cond c = junction(kind, {std::move(body)});
  c.variables = typedList(vars);
  return c;
}
inline Cond exists(std::initializer_list<std::string> vars, Cond body) {
  return quantified(Cond::Kind::kExists, vars, std::move(body));
}
inline Cond forall(std::initializer_list<std::string> vars, Cond body) {
  return quantified(Cond::Kind::kForall, vars, std::move(body));
}

// ---- effects

using Eff = pddl::Effect;

inline Eff add(const std::string& predicate, std::initializer_list<std::string> args = {}) {
  Eff e;
  e.kind = Eff::Kind::kAdd;
  e.atom = atomOf(predicate, args);
  return e;
}

inline Eff del(const std::string& predicate, std::initializer_list<std::string> args = {}) {
  Eff e = add(predicate, args);
  e.kind = Eff::Kind::kDelete;
  return e;
}

inline Eff all(std::vector<Eff> children) {
  Eff e;
  e.kind = Eff::Kind::kAnd;
  e.children = std::move(children);
  return e;
}

inline Eff forallEffect(std::initializer_list<std::string> vars, Eff body) {
  Eff e;
  e.kind = Eff::Kind::kForall;
  e.variables = typedList(vars);
  e.children.push_back(std::move(body));
  return e;
}

inline Eff when(Cond condition, Eff body) {
  Eff e;
  e.kind = Eff::Kind::kWhen;
  e.condition = std::move(condition);
  e.children.push_back(std::move(body));
  return e;
}

inline Eff increase(double amount) {
  Eff e;
  e.kind = Eff::Kind::kIncrease;
  e.amount.kind = pddl::NumericExpression::Kind::kNumber;
  e.amount.number = amount;
  return e;
}

inline Eff increaseBy(const std::string& function, std::initializer_list<std::string> args) {
  Eff e;
  e.kind = Eff::Kind::kIncrease;
  e.amount.kind = pddl::NumericExpression::Kind::kFunction;
  e.amount.function = atomOf(function, args);
  return e;
}

// ---- domains and problems

class DomainBuilder {
 public:
  explicit DomainBuilder(const std::string& name) {
    d_.name = name;
    d_.file = name + ".pddl";
  }
  // type("truck - vehicle"), type("car - (either a b)"), type("place").
  DomainBuilder& type(const std::string& spec) {
    pddl::TypedName t = typed(spec);
    pddl::TypeDecl decl;
    decl.name = t.name;
    decl.parents = t.types.empty() ? std::vector<std::string>{"object"} : t.types;
    d_.types.push_back(decl);
    return *this;
  }
  DomainBuilder& constant(const std::string& spec) {
    d_.constants.push_back(typed(spec));
    return *this;
  }
  DomainBuilder& predicate(const std::string& name, std::initializer_list<std::string> params = {}) {
    pddl::PredicateDecl p;
    p.name = name;
    p.parameters = typedList(params);
    d_.predicates.push_back(p);
    return *this;
  }
  DomainBuilder& function(const std::string& name, std::initializer_list<std::string> params = {}) {
    pddl::FunctionDecl f;
    f.name = name;
    f.parameters = typedList(params);
    d_.functions.push_back(f);
    return *this;
  }
  DomainBuilder& action(const std::string& name, std::initializer_list<std::string> params, Cond precondition,
                        Eff effect) {
    pddl::ActionDecl a;
    a.name = name;
    a.parameters = typedList(params);
    a.precondition = std::move(precondition);
    a.effect = std::move(effect);
    a.where = {d_.file, static_cast<int>(d_.actions.size()) + 10, 1};
    d_.actions.push_back(std::move(a));
    return *this;
  }
  pddl::Domain build() const { return d_; }

 private:
  pddl::Domain d_;
};

class ProblemBuilder {
 public:
  explicit ProblemBuilder(const std::string& name) {
    p_.name = name;
    p_.file = name + ".pddl";
    p_.where = {p_.file, 1, 1};
    p_.goal = and_({});
  }
  ProblemBuilder& object(const std::string& spec) {
    p_.objects.push_back(typed(spec));
    return *this;
  }
  ProblemBuilder& objects(std::initializer_list<std::string> specs) {
    for (const std::string& s : specs) object(s);
    return *this;
  }
  ProblemBuilder& init(const std::string& predicate, std::initializer_list<std::string> args = {}) {
    p_.init.push_back(atomOf(predicate, args));
    return *this;
  }
  ProblemBuilder& value(const std::string& function, std::initializer_list<std::string> args, double v) {
    pddl::FunctionValue fv;
    fv.function = atomOf(function, args);
    fv.value = v;
    fv.where = {p_.file, 20 + static_cast<int>(p_.initValues.size()), 3};
    p_.initValues.push_back(fv);
    return *this;
  }
  ProblemBuilder& goal(Cond g) {
    p_.goal = std::move(g);
    return *this;
  }
  ProblemBuilder& minimizeCost() {
    p_.minimizeTotalCost = true;
    return *this;
  }
  pddl::Problem build() const { return p_; }

 private:
  pddl::Problem p_;
};

}  // namespace asymov::test
