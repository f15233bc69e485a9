#include "task/normalize.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace asymov::task::normal {

namespace {

using Kind = Cond::Kind;
using PKind = pddl::Condition::Kind;
using EKind = pddl::Effect::Kind;

// Schemas are split at most this many ways by distributing disjunctions at the schema level.
constexpr std::size_t kMaxSchemaSplit = 64;

bool mentions(const Cond& c, int var) {
  const Term t = variableTerm(var);
  if (c.kind == Kind::kAtom || c.kind == Kind::kEquals)
    return std::find(c.atom.args.begin(), c.atom.args.end(), t) != c.atom.args.end();
  for (const Cond& child : c.children)
    if (mentions(child, var)) return true;
  return false;
}

// and/or of `children`, flattened and folded.
Cond junction(Kind kind, std::vector<Cond> children) {
  const Kind identity = kind == Kind::kAnd ? Kind::kTrue : Kind::kFalse;
  const Kind annihilator = kind == Kind::kAnd ? Kind::kFalse : Kind::kTrue;
  Cond out;
  out.kind = kind;
  for (Cond& child : children) {
    if (child.kind == identity) continue;
    if (child.kind == annihilator) return Cond::constant(annihilator == Kind::kTrue);
    if (child.kind == kind) {
      for (Cond& grandChild : child.children) out.children.push_back(std::move(grandChild));
    } else {
      out.children.push_back(std::move(child));
    }
  }
  if (out.children.empty()) return Cond::constant(identity == Kind::kTrue);
  if (out.children.size() == 1) return std::move(out.children.front());
  return out;
}

// A literal-level conjunct collected from the top of a precondition (or of one disjunct).
struct Part {
  std::vector<const Cond*> literals;  // kAtom and kEquals
  std::vector<const Cond*> complex;   // kForall, and kOr that are not distributed
  std::vector<int> exists;            // existential variables turned into parameters
};

void mergeInto(Part& into, const Part& from) {
  into.literals.insert(into.literals.end(), from.literals.begin(), from.literals.end());
  into.complex.insert(into.complex.end(), from.complex.begin(), from.complex.end());
  into.exists.insert(into.exists.end(), from.exists.begin(), from.exists.end());
}

// Schema-level DNF of `c`, with universal quantifiers kept opaque. False when it would exceed
// kMaxSchemaSplit parts.
bool schemaDnf(const Cond& c, std::vector<Part>& out) {
  out.clear();
  switch (c.kind) {
    case Kind::kTrue: out.emplace_back(); return true;
    case Kind::kFalse: return true;
    case Kind::kAtom:
    case Kind::kEquals: out.emplace_back().literals.push_back(&c); return true;
    case Kind::kForall: out.emplace_back().complex.push_back(&c); return true;
    case Kind::kExists:
      if (!schemaDnf(c.children.front(), out)) return false;
      for (Part& p : out) p.exists.insert(p.exists.end(), c.vars.begin(), c.vars.end());
      return true;
    case Kind::kOr: {
      std::vector<Part> sub;
      for (const Cond& child : c.children) {
        if (!schemaDnf(child, sub)) return false;
        out.insert(out.end(), sub.begin(), sub.end());
        if (out.size() > kMaxSchemaSplit) return false;
      }
      return true;
    }
    case Kind::kAnd: {
      out.emplace_back();
      std::vector<Part> sub, product;
      for (const Cond& child : c.children) {
        if (!schemaDnf(child, sub)) return false;
        if (out.size() * sub.size() > kMaxSchemaSplit) return false;
        product.clear();
        for (const Part& a : out)
          for (const Part& b : sub) {
            Part merged = a;
            mergeInto(merged, b);
            product.push_back(std::move(merged));
          }
        out.swap(product);
      }
      return true;
    }
  }
  return true;
}

// Does `c` contain, outside universal quantifiers, a positive atom on one of `vars`?
bool bindsSome(const Cond& c, const std::vector<std::uint8_t>& unbound) {
  switch (c.kind) {
    case Kind::kAtom:
      if (c.negated) return false;
      for (Term t : c.atom.args)
        if (isVariable(t) && unbound[static_cast<std::size_t>(variableOf(t))]) return true;
      return false;
    case Kind::kAnd:
    case Kind::kOr:
    case Kind::kExists:
      for (const Cond& child : c.children)
        if (bindsSome(child, unbound)) return true;
      return false;
    default: return false;
  }
}

class Normalizer {
 public:
  Normalizer(const pddl::Domain& d, const pddl::Problem& p, Normalized& out) : domain_(d), problem_(p), out_(out) {}

  void run() {
    out_.minimizeCost = problem_.minimizeTotalCost;
    out_.problemWhere = problem_.where;
    out_.problemName = problem_.name;
    setUpTypes();
    setUpObjects();
    setUpPredicates();
    setUpInit();
    for (std::size_t a = 0; a < domain_.actions.size(); ++a) normalizeAction(static_cast<int>(a));
    // The goal.
    vars_ = &out_.goalVarDomain;
    scope_.clear();
    out_.goal = convert(problem_.goal, false);
    foldStatic_ = false;
    scope_.clear();
    out_.goalUnfolded = convert(problem_.goal, false);
    foldStatic_ = true;
  }

 private:
  // ---- types and objects

  int typeIndex(const std::string& name) {
    auto it = typeIndex_.find(name);
    if (it != typeIndex_.end()) return it->second;
    const int index = static_cast<int>(typeParents_.size());
    typeIndex_.emplace(name, index);
    typeParents_.emplace_back();
    if (index != 0) typeParents_.back().push_back(0);
    return index;
  }

  void setUpTypes() {
    typeIndex("object");
    for (const pddl::TypeDecl& t : domain_.types) typeIndex(t.name);
    for (const pddl::TypeDecl& t : domain_.types) {
      const int index = typeIndex(t.name);
      if (index == 0) continue;
      typeParents_[static_cast<std::size_t>(index)].clear();
      for (const std::string& parent : t.parents)
        typeParents_[static_cast<std::size_t>(index)].push_back(typeIndex(parent));
      if (t.parents.empty()) typeParents_[static_cast<std::size_t>(index)].push_back(0);
    }
    // Ancestor closure (types graphs are small; the parser rejects cycles, but be safe).
    const std::size_t n = typeParents_.size();
    ancestors_.assign(n, std::vector<std::uint8_t>(n, 0));
    for (std::size_t t = 0; t < n; ++t) {
      std::vector<int> stack{static_cast<int>(t)};
      while (!stack.empty()) {
        const int u = stack.back();
        stack.pop_back();
        if (ancestors_[t][static_cast<std::size_t>(u)]) continue;
        ancestors_[t][static_cast<std::size_t>(u)] = 1;
        for (int parent : typeParents_[static_cast<std::size_t>(u)]) stack.push_back(parent);
      }
    }
  }

  void addObject(const pddl::TypedName& o) {
    auto [it, isNew] = objectIndex_.emplace(o.name, static_cast<int>(out_.objects.size()));
    if (isNew) {
      out_.objects.push_back(o.name);
      objectTypes_.emplace_back();
    }
    auto& types = objectTypes_[static_cast<std::size_t>(it->second)];
    if (o.types.empty()) types.push_back(0);
    for (const std::string& t : o.types) types.push_back(typeIndex(t));
  }

  void setUpObjects() {
    for (const pddl::TypedName& c : domain_.constants) addObject(c);
    for (const pddl::TypedName& o : problem_.objects) addObject(o);
    // Types mentioned only now (an undeclared type of an object) got indices after the closure.
    if (typeParents_.size() != ancestors_.size()) setUpTypes();
    TypeDomain all;
    all.all = true;
    all.member.assign(out_.objects.size(), 1);
    for (std::size_t o = 0; o < out_.objects.size(); ++o) all.objects.push_back(static_cast<std::int32_t>(o));
    out_.domains.push_back(std::move(all));
  }

  int domainOf(const std::vector<std::string>& typeNames) {
    std::vector<int> types;
    for (const std::string& name : typeNames) {
      auto it = typeIndex_.find(name);
      // A type nobody declared has no objects unless some object names it (then it is known).
      types.push_back(it == typeIndex_.end() ? -1 : it->second);
      if (types.back() == 0) return 0;
    }
    if (types.empty()) return 0;
    std::sort(types.begin(), types.end());
    types.erase(std::unique(types.begin(), types.end()), types.end());
    std::string key;
    for (int t : types) key += std::to_string(t) + ",";
    auto it = domainIndex_.find(key);
    if (it != domainIndex_.end()) return it->second;
    TypeDomain d;
    d.member.assign(out_.objects.size(), 0);
    for (std::size_t o = 0; o < out_.objects.size(); ++o) {
      bool member = false;
      for (int declared : objectTypes_[o])
        for (int t : types)
          if (t >= 0 && ancestors_[static_cast<std::size_t>(declared)][static_cast<std::size_t>(t)]) member = true;
      if (member) {
        d.member[o] = 1;
        d.objects.push_back(static_cast<std::int32_t>(o));
      }
    }
    d.all = d.objects.size() == out_.objects.size();
    const int index = static_cast<int>(out_.domains.size());
    out_.domains.push_back(std::move(d));
    domainIndex_.emplace(key, index);
    return index;
  }

  // ---- predicates, functions and the init

  void markFluents(const pddl::Effect& e) {
    if (e.kind == EKind::kAdd || e.kind == EKind::kDelete) {
      auto it = predicateIndex_.find(e.atom.predicate);
      if (it != predicateIndex_.end()) out_.isStatic[static_cast<std::size_t>(it->second)] = 0;
    }
    for (const pddl::Effect& child : e.children) markFluents(child);
  }

  void setUpPredicates() {
    for (const pddl::PredicateDecl& p : domain_.predicates) {
      predicateIndex_.emplace(p.name, static_cast<int>(out_.predicates.size()));
      out_.predicates.push_back(p.name);
      out_.arity.push_back(static_cast<int>(p.parameters.size()));
      out_.isStatic.push_back(1);
    }
    for (const pddl::ActionDecl& a : domain_.actions) markFluents(a.effect);
    for (const pddl::FunctionDecl& f : domain_.functions) {
      functionIndex_.emplace(f.name, static_cast<int>(out_.functions.size()));
      out_.functions.push_back(f.name);
    }
  }

  int predicateOf(const pddl::Atom& a) const {
    auto it = predicateIndex_.find(a.predicate);
    if (it == predicateIndex_.end()) throw InputError(a.where, "unknown predicate '" + a.predicate + "'");
    return it->second;
  }

  std::int32_t objectOf(const pddl::Term& t) const {
    auto it = objectIndex_.find(t.name);
    if (it == objectIndex_.end()) throw InputError(t.where, "unknown object '" + t.name + "'");
    return it->second;
  }

  void setUpInit() {
    std::vector<std::int32_t> args;
    for (const pddl::Atom& a : problem_.init) {
      const int p = predicateOf(a);
      args.clear();
      for (const pddl::Term& t : a.arguments) args.push_back(objectOf(t));
      bool isNew = false;
      const std::int32_t id = out_.atoms.intern(p, args, &isNew);
      if (!isNew) continue;
      if (out_.isStatic[static_cast<std::size_t>(p)])
        ++out_.staticInitAtoms;
      else
        out_.init.push_back(id);
    }
    for (const pddl::FunctionValue& v : problem_.initValues) {
      auto it = functionIndex_.find(v.function.predicate);
      if (it == functionIndex_.end()) continue;  // the parser checks; nothing to cost here
      args.clear();
      for (const pddl::Term& t : v.function.arguments) args.push_back(objectOf(t));
      bool isNew = false;
      const std::int32_t id = out_.functionKeys.intern(it->second, args, &isNew);
      if (isNew) {
        out_.functionValues.push_back(v.value);
        out_.functionValueWhere.push_back(v.where);
      } else {
        out_.functionValues[static_cast<std::size_t>(id)] = v.value;
        out_.functionValueWhere[static_cast<std::size_t>(id)] = v.where;
      }
    }
  }

  // ---- conditions

  int newVariable(const pddl::TypedName& v) {
    const int index = static_cast<int>(vars_->size());
    vars_->push_back(domainOf(v.types));
    scope_.emplace_back(v.name, index);
    return index;
  }

  Term term(const pddl::Term& t) const {
    if (t.isVariable) {
      for (auto it = scope_.rbegin(); it != scope_.rend(); ++it)
        if (it->first == t.name) return variableTerm(it->second);
      throw InputError(t.where, "unbound variable '" + t.name + "'");
    }
    return objectOf(t);
  }

  Atom atom(const pddl::Atom& a) const {
    Atom out;
    out.predicate = predicateOf(a);
    for (const pddl::Term& t : a.arguments) out.args.push_back(term(t));
    return out;
  }

  bool domainEmpty(int var) const {
    return out_.domains[static_cast<std::size_t>((*vars_)[static_cast<std::size_t>(var)])].objects.empty();
  }

  Cond quantifier(Kind kind, std::vector<int> vars, Cond body) const {
    for (int v : vars)
      if (domainEmpty(v)) return Cond::constant(kind == Kind::kForall);
    if (body.kind == Kind::kTrue || body.kind == Kind::kFalse) return body;
    std::vector<int> used;
    for (int v : vars)
      if (mentions(body, v)) used.push_back(v);
    if (used.empty()) return body;
    Cond out;
    out.kind = kind;
    out.vars = std::move(used);
    out.children.push_back(std::move(body));
    return out;
  }

  // NNF of `c`, negated when `negate`.
  Cond convert(const pddl::Condition& c, bool negate) {
    switch (c.kind) {
      case PKind::kAtom: {
        Cond out;
        out.kind = Kind::kAtom;
        out.negated = negate;
        out.atom = atom(c.atom);
        if (foldStatic_ && out_.isStatic[static_cast<std::size_t>(out.atom.predicate)] &&
            std::none_of(out.atom.args.begin(), out.atom.args.end(), isVariable))
          return Cond::constant(out_.staticTrue(out.atom.predicate, out.atom.args) != negate);
        return out;
      }
      case PKind::kEquals: {
        if (c.atom.arguments.size() != 2) throw InputError(c.where, "equality needs exactly two terms");
        Cond out;
        out.kind = Kind::kEquals;
        out.negated = negate;
        out.atom.args = {term(c.atom.arguments[0]), term(c.atom.arguments[1])};
        const Term a = out.atom.args[0], b = out.atom.args[1];
        if (a == b) return Cond::constant(!negate);
        if (!isVariable(a) && !isVariable(b)) return Cond::constant(negate);
        return out;
      }
      case PKind::kNot:
        if (c.children.size() != 1) throw InputError(c.where, "'not' needs exactly one argument");
        return convert(c.children.front(), !negate);
      case PKind::kAnd:
      case PKind::kOr: {
        const bool isAnd = (c.kind == PKind::kAnd) != negate;
        std::vector<Cond> children;
        for (const pddl::Condition& child : c.children) children.push_back(convert(child, negate));
        return junction(isAnd ? Kind::kAnd : Kind::kOr, std::move(children));
      }
      case PKind::kImply: {
        if (c.children.size() != 2) throw InputError(c.where, "'imply' needs exactly two arguments");
        std::vector<Cond> children;
        // a -> b  ==  (not a) or b;  not (a -> b)  ==  a and (not b)
        children.push_back(convert(c.children[0], !negate));
        children.push_back(convert(c.children[1], negate));
        return junction(negate ? Kind::kAnd : Kind::kOr, std::move(children));
      }
      case PKind::kExists:
      case PKind::kForall: {
        if (c.children.size() != 1) throw InputError(c.where, "a quantifier needs one body");
        const std::size_t scopeSize = scope_.size();
        std::vector<int> vars;
        for (const pddl::TypedName& v : c.variables) vars.push_back(newVariable(v));
        Cond body = convert(c.children.front(), negate);
        scope_.resize(scopeSize);
        const bool isExists = (c.kind == PKind::kExists) != negate;
        return quantifier(isExists ? Kind::kExists : Kind::kForall, std::move(vars), std::move(body));
      }
    }
    return Cond::constant(true);
  }

  // ---- effects

  std::int64_t costNumber(double value, const SourceLocation& where) const {
    if (!(value >= 0.0) || std::floor(value) != value || value > 1e15)
      throw InputError(where, "action costs must be non-negative integers (found " + std::to_string(value) + ")");
    return static_cast<std::int64_t>(value);
  }

  void flattenEffect(const pddl::Effect& e, Action& action, std::size_t group) {
    switch (e.kind) {
      case EKind::kAnd:
        for (const pddl::Effect& child : e.children) flattenEffect(child, action, group);
        return;
      case EKind::kAdd:
      case EKind::kDelete: {
        Atom a = atom(e.atom);
        EffectGroup& g = action.effects[group];
        (e.kind == EKind::kAdd ? g.adds : g.deletes).push_back(std::move(a));
        return;
      }
      case EKind::kForall: {
        const std::size_t scopeSize = scope_.size();
        EffectGroup inner;
        inner.vars = action.effects[group].vars;
        inner.condition = action.effects[group].condition;
        for (const pddl::TypedName& v : e.variables) inner.vars.push_back(newVariable(v));
        action.effects.push_back(std::move(inner));
        const std::size_t innerIndex = action.effects.size() - 1;
        for (const pddl::Effect& child : e.children) flattenEffect(child, action, innerIndex);
        scope_.resize(scopeSize);
        return;
      }
      case EKind::kWhen: {
        if (!e.condition) throw InputError(e.where, "'when' without a condition");
        EffectGroup inner;
        inner.vars = action.effects[group].vars;
        inner.condition = junction(Kind::kAnd, {action.effects[group].condition, convert(*e.condition, false)});
        if (inner.condition.kind == Kind::kFalse) return;
        action.effects.push_back(std::move(inner));
        const std::size_t innerIndex = action.effects.size() - 1;
        for (const pddl::Effect& child : e.children) flattenEffect(child, action, innerIndex);
        return;
      }
      case EKind::kIncrease: {
        if (!out_.minimizeCost) return;  // costs play no part without the metric
        const EffectGroup& g = action.effects[group];
        if (!g.vars.empty() || g.condition.kind != Kind::kTrue)
          throw InputError(e.where, "increase of total-cost inside a conditional or universal effect",
                           /*unsupported=*/true);
        CostTerm term;
        term.where = e.amount.where.line > 0 ? e.amount.where : e.where;
        if (e.amount.kind == pddl::NumericExpression::Kind::kNumber) {
          term.number = costNumber(e.amount.number, term.where);
        } else {
          auto it = functionIndex_.find(e.amount.function.predicate);
          if (it == functionIndex_.end())
            throw InputError(term.where, "unknown function '" + e.amount.function.predicate + "'");
          term.function = it->second;
          for (const pddl::Term& t : e.amount.function.arguments) term.args.push_back(this->term(t));
        }
        action.cost.push_back(std::move(term));
        return;
      }
    }
  }

  // ---- actions

  void normalizeAction(int index) {
    const pddl::ActionDecl& decl = domain_.actions[static_cast<std::size_t>(index)];
    Action action;
    action.name = decl.name;
    action.where = decl.where;
    action.numParameters = static_cast<int>(decl.parameters.size());
    vars_ = &action.varDomain;
    scope_.clear();
    for (const pddl::TypedName& p : decl.parameters) newVariable(p);
    for (int v = 0; v < action.numParameters; ++v)
      if (domainEmpty(v)) {
        out_.actions.push_back(std::move(action));  // no instance at all
        return;
      }

    const Cond pre = convert(decl.precondition, false);

    action.effects.emplace_back();  // group 0: unconditional, no variables
    flattenEffect(decl.effect, action, 0);
    std::erase_if(action.effects, [](const EffectGroup& g) {
      return (g.adds.empty() && g.deletes.empty()) || g.condition.kind == Kind::kFalse;
    });
    out_.actions.push_back(std::move(action));
    if (pre.kind != Kind::kFalse) splitIntoSchemas(index, pre);
  }

  void collectTop(const Cond& c, Part& part, std::vector<const Cond*>& ors, bool& dead) const {
    switch (c.kind) {
      case Kind::kTrue: return;
      case Kind::kFalse: dead = true; return;
      case Kind::kAnd:
        for (const Cond& child : c.children) collectTop(child, part, ors, dead);
        return;
      case Kind::kExists:
        part.exists.insert(part.exists.end(), c.vars.begin(), c.vars.end());
        collectTop(c.children.front(), part, ors, dead);
        return;
      case Kind::kAtom:
      case Kind::kEquals: part.literals.push_back(&c); return;
      case Kind::kOr: ors.push_back(&c); return;
      case Kind::kForall: part.complex.push_back(&c); return;
    }
  }

  void splitIntoSchemas(int actionIndex, const Cond& pre) {
    const Action& action = out_.actions[static_cast<std::size_t>(actionIndex)];
    Part top;
    std::vector<const Cond*> ors;
    bool dead = false;
    collectTop(pre, top, ors, dead);
    if (dead) return;

    // Variables to bind that no positive top-level atom binds.
    std::vector<std::uint8_t> unbound(action.varDomain.size(), 0);
    for (int v = 0; v < action.numParameters; ++v) unbound[static_cast<std::size_t>(v)] = 1;
    for (int v : top.exists) unbound[static_cast<std::size_t>(v)] = 1;
    for (const Cond* lit : top.literals)
      if (lit->kind == Kind::kAtom && !lit->negated)
        for (Term t : lit->atom.args)
          if (isVariable(t)) unbound[static_cast<std::size_t>(variableOf(t))] = 0;

    std::vector<std::vector<Part>> splits;
    std::size_t product = 1;
    for (const Cond* o : ors) {
      std::vector<Part> parts;
      if (bindsSome(*o, unbound) && schemaDnf(*o, parts) &&
          product * std::max<std::size_t>(parts.size(), 1) <= kMaxSchemaSplit) {
        if (parts.empty()) return;  // the disjunction is false
        product *= parts.size();
        splits.push_back(std::move(parts));
      } else {
        top.complex.push_back(o);
      }
    }

    std::vector<std::size_t> choice(splits.size(), 0);
    while (true) {
      Part merged = top;
      for (std::size_t i = 0; i < splits.size(); ++i) mergeInto(merged, splits[i][choice[i]]);
      out_.schemas.push_back(makeSchema(actionIndex, merged));
      std::size_t i = 0;
      while (i < splits.size() && ++choice[i] == splits[i].size()) choice[i++] = 0;
      if (i == splits.size()) break;
    }
  }

  Schema makeSchema(int actionIndex, const Part& part) const {
    const Action& action = out_.actions[static_cast<std::size_t>(actionIndex)];
    Schema s;
    s.action = actionIndex;
    for (int v = 0; v < action.numParameters; ++v) s.parameters.push_back(v);
    for (int v : part.exists)
      if (std::find(s.parameters.begin(), s.parameters.end(), v) == s.parameters.end()) s.parameters.push_back(v);
    for (const Cond* lit : part.literals) {
      if (lit->kind == Kind::kAtom) {
        (lit->negated ? s.negative : s.positive).push_back(lit->atom);
      } else {
        (lit->negated ? s.distinct : s.equal).emplace_back(lit->atom.args[0], lit->atom.args[1]);
      }
    }
    for (const Cond* c : part.complex) s.complex.push_back(*c);
    return s;
  }

  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  Normalized& out_;

  std::unordered_map<std::string, int> typeIndex_, objectIndex_, predicateIndex_, functionIndex_, domainIndex_;
  std::vector<std::vector<int>> typeParents_;
  std::vector<std::vector<std::uint8_t>> ancestors_;  // ancestors_[t][u]: u is t or above it
  std::vector<std::vector<int>> objectTypes_;

  std::vector<int>* vars_ = nullptr;  // the variable table being filled
  bool foldStatic_ = true;            // decide ground static atoms while converting
  std::vector<std::pair<std::string, int>> scope_;
};

}  // namespace

Normalized normalize(const pddl::Domain& domain, const pddl::Problem& problem) {
  Normalized out;
  Normalizer(domain, problem, out).run();
  return out;
}

}  // namespace asymov::task::normal
