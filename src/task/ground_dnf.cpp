#include "task/ground_dnf.hpp"

#include <algorithm>

namespace asymov::task::grounding {

using normal::Cond;
using Kind = normal::Cond::Kind;

namespace {

// Sorted union of a and b; false when it holds a literal and its negation.
bool mergeConjunctions(const Conjunction& a, const Conjunction& b, Conjunction& out) {
  out.clear();
  out.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  for (std::size_t i = 1; i < out.size(); ++i)
    if (litAtom(out[i]) == litAtom(out[i - 1])) return false;
  return true;
}

bool isSubset(const Conjunction& small, const Conjunction& large) {
  return std::includes(large.begin(), large.end(), small.begin(), small.end());
}

void collectFree(const Cond& c, std::vector<int>& bound, std::vector<int>& out) {
  if (c.kind == Kind::kAtom || c.kind == Kind::kEquals) {
    for (normal::Term t : c.atom.args) {
      if (!normal::isVariable(t)) continue;
      const int v = normal::variableOf(t);
      if (std::find(bound.begin(), bound.end(), v) == bound.end()) out.push_back(v);
    }
    return;
  }
  const std::size_t mark = bound.size();
  bound.insert(bound.end(), c.vars.begin(), c.vars.end());
  for (const Cond& child : c.children) collectFree(child, bound, out);
  bound.resize(mark);
}

}  // namespace

std::vector<int> freeVariables(const Cond& c) {
  std::vector<int> bound, out;
  collectFree(c, bound, out);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::int32_t ConditionGrounder::atomOf(const normal::Atom& a, const std::vector<std::int32_t>& env, bool intern) {
  args_.clear();
  for (normal::Term t : a.args)
    args_.push_back(normal::isVariable(t) ? env[static_cast<std::size_t>(normal::variableOf(t))] : t);
  if (task_.isStatic[static_cast<std::size_t>(a.predicate)]) return -1;
  return intern ? task_.atoms.intern(a.predicate, args_) : task_.atoms.find(a.predicate, args_);
}

int ConditionGrounder::literal(const Cond& c, Lit* lit) {
  auto value = [&](normal::Term t) {
    return normal::isVariable(t) ? (*env_)[static_cast<std::size_t>(normal::variableOf(t))] : t;
  };
  if (c.kind == Kind::kEquals) return (value(c.atom.args[0]) == value(c.atom.args[1])) != c.negated ? 1 : 0;
  const std::int32_t atom = atomOf(c.atom, *env_, true);
  if (atom < 0) return task_.staticTrue(c.atom.predicate, args_) != c.negated ? 1 : 0;
  *lit = makeLit(atom, c.negated);
  return -1;
}

void ConditionGrounder::ground(const Cond& c, std::vector<std::int32_t>& env, const std::vector<int>& varDomain,
                               Dnf& out) {
  env_ = &env;
  varDomain_ = &varDomain;
  dnf(c, out);
}

void ConditionGrounder::simplify(Dnf& d) {
  if (d.size() < 2) return;
  std::sort(d.begin(), d.end(), [](const Conjunction& a, const Conjunction& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  d.erase(std::unique(d.begin(), d.end()), d.end());
  if (d.front().empty()) {
    d.resize(1);
    return;
  }
  if (d.size() > 256) return;  // absorption is quadratic; exact duplicates are gone already
  std::vector<Conjunction> kept;
  for (Conjunction& t : d) {
    bool absorbed = false;
    for (const Conjunction& k : kept)
      if (isSubset(k, t)) {
        absorbed = true;
        break;
      }
    if (!absorbed) kept.push_back(std::move(t));
  }
  d.swap(kept);
}

void ConditionGrounder::andInto(Dnf& acc, const Dnf& factor) {
  if (factor.size() == 1 && factor.front().empty()) return;
  if (factor.size() == 1) {
    // One conjunction: merged into every term in place.
    const Conjunction& f = factor.front();
    std::size_t w = 0;
    for (std::size_t i = 0; i < acc.size(); ++i) {
      if (!mergeConjunctions(acc[i], f, scratch_)) continue;
      acc[w].swap(scratch_);
      ++w;
    }
    acc.resize(w);
    simplify(acc);
    return;
  }
  Dnf product;
  Conjunction merged;
  for (const Conjunction& a : acc)
    for (const Conjunction& b : factor)
      if (mergeConjunctions(a, b, merged)) {
        product.push_back(merged);
        if (product.size() > limit_) throw DnfTooLarge{};
      }
  simplify(product);
  acc.swap(product);
}

void ConditionGrounder::quantify(const Cond& c, std::size_t varIndex, bool isForall, Dnf& acc, bool& done) {
  if (varIndex == c.vars.size()) {
    Dnf body;
    dnf(c.children.front(), body);
    if (isForall) {
      if (body.empty()) {
        acc.clear();
        done = true;
      } else {
        andInto(acc, body);
        if (acc.empty()) done = true;
      }
    } else {
      for (Conjunction& t : body) {
        if (t.empty()) {
          acc.assign(1, Conjunction{});
          done = true;
          return;
        }
        acc.push_back(std::move(t));
      }
      if (acc.size() > limit_) throw DnfTooLarge{};
    }
    return;
  }
  const int var = c.vars[varIndex];
  const normal::TypeDomain& domain =
      task_.domains[static_cast<std::size_t>((*varDomain_)[static_cast<std::size_t>(var)])];
  for (std::int32_t o : domain.objects) {
    (*env_)[static_cast<std::size_t>(var)] = o;
    quantify(c, varIndex + 1, isForall, acc, done);
    if (done) return;
  }
}

void ConditionGrounder::dnf(const Cond& c, Dnf& out) {
  out.clear();
  switch (c.kind) {
    case Kind::kTrue: out.emplace_back(); return;
    case Kind::kFalse: return;
    case Kind::kAtom:
    case Kind::kEquals: {
      Lit lit = 0;
      const int v = literal(c, &lit);
      if (v == 1) out.emplace_back();
      if (v == -1) out.push_back({lit});
      return;
    }
    case Kind::kAnd: {
      // Literal children first, as one conjunction; then the others multiplied in.
      Conjunction base;
      for (const Cond& child : c.children) {
        if (child.kind != Kind::kAtom && child.kind != Kind::kEquals) continue;
        Lit lit = 0;
        const int v = literal(child, &lit);
        if (v == 0) return;
        if (v == -1) base.push_back(lit);
      }
      std::sort(base.begin(), base.end());
      base.erase(std::unique(base.begin(), base.end()), base.end());
      for (std::size_t i = 1; i < base.size(); ++i)
        if (litAtom(base[i]) == litAtom(base[i - 1])) return;
      out.push_back(std::move(base));
      Dnf factor;
      for (const Cond& child : c.children) {
        if (child.kind == Kind::kAtom || child.kind == Kind::kEquals) continue;
        dnf(child, factor);
        if (factor.empty()) {
          out.clear();
          return;
        }
        andInto(out, factor);
        if (out.empty()) return;
      }
      return;
    }
    case Kind::kOr: {
      Dnf part;
      for (const Cond& child : c.children) {
        dnf(child, part);
        for (Conjunction& t : part) {
          if (t.empty()) {
            out.assign(1, Conjunction{});
            return;
          }
          out.push_back(std::move(t));
        }
        if (out.size() > limit_) throw DnfTooLarge{};
      }
      simplify(out);
      return;
    }
    case Kind::kForall: {
      out.emplace_back();
      bool done = false;
      quantify(c, 0, true, out, done);
      return;
    }
    case Kind::kExists: {
      bool done = false;
      quantify(c, 0, false, out, done);
      simplify(out);
      return;
    }
  }
}

}  // namespace asymov::task::grounding
