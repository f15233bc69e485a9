#pragma once
// Ground-level expansion of a normalised condition (normalize.hpp) into disjunctive normal form,
// for one binding of its free variables: quantifiers are expanded over the objects of their
// domains, static atoms and equalities are decided, and fluent atoms are interned.
#include <cstdint>
#include <vector>

#include "task/normalize.hpp"

namespace asymov::task::grounding {

// A literal on a fluent atom: atom * 2 + 1 when negated.
using Lit = std::int32_t;
constexpr Lit makeLit(std::int32_t atom, bool negated) { return atom * 2 + (negated ? 1 : 0); }
constexpr std::int32_t litAtom(Lit l) { return l >> 1; }
constexpr bool litNegated(Lit l) { return (l & 1) != 0; }

// A disjunction of conjunctions; every conjunction is sorted, without duplicates or a literal
// together with its negation. No conjunction: false; one empty conjunction: true.
using Conjunction = std::vector<Lit>;
using Dnf = std::vector<Conjunction>;

// Thrown when a DNF would exceed the size limit.
struct DnfTooLarge {};

// The variables of `c` that no quantifier inside it binds, sorted.
std::vector<int> freeVariables(const normal::Cond& c);

class ConditionGrounder {
 public:
  ConditionGrounder(normal::Normalized& task, std::size_t limit = 20000) : task_(task), limit_(limit) {}

  // DNF of `c` where every free variable v has its object in env[v]; `varDomain` gives the
  // domain of each quantified variable (env is used as scratch for them).
  void ground(const normal::Cond& c, std::vector<std::int32_t>& env, const std::vector<int>& varDomain, Dnf& out);

  // acc := acc and factor, in DNF.
  void conjoin(Dnf& acc, const Dnf& factor) { andInto(acc, factor); }

  // The atom of `a` under env: interned when fluent, -1 when static (see staticValue).
  std::int32_t atomOf(const normal::Atom& a, const std::vector<std::int32_t>& env, bool intern);
  const std::vector<std::int32_t>& lastArgs() const { return args_; }

 private:
  void dnf(const normal::Cond& c, Dnf& out);
  // Literal value: 1 true, 0 false, -1 a fluent literal (in *lit).
  int literal(const normal::Cond& c, Lit* lit);
  void andInto(Dnf& acc, const Dnf& factor);
  void quantify(const normal::Cond& c, std::size_t varIndex, bool isForall, Dnf& acc, bool& done);
  void simplify(Dnf& d);

  normal::Normalized& task_;
  std::size_t limit_;
  std::vector<std::int32_t>* env_ = nullptr;
  const std::vector<int>* varDomain_ = nullptr;
  std::vector<std::int32_t> args_;
  Conjunction scratch_;
};

}  // namespace asymov::task::grounding
