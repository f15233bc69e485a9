#include "task/ground_reach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace asymov::task::grounding {

using normal::Cond;
using normal::isVariable;
using normal::Term;
using normal::variableOf;

namespace {

struct ArgAction {
  enum Kind : std::uint8_t { kConst, kBound, kBind, kRepeat };
  Kind kind;
  std::int32_t value;  // object for kConst, variable otherwise
};

struct Step {
  enum Kind : std::uint8_t {
    kMatch,      // join a literal through an index
    kLookup,     // a literal whose arguments are all bound: one table look-up
    kEnumerate,  // a parameter no positive literal binds: every object of its domain
    kAssign,     // a parameter equal to a bound term
    kCheckEqual,
    kCheckDistinct,
    kCheckNotStatic,  // a negative static literal
  };
  Kind kind = kMatch;
  std::int32_t literal = -1;    // index into the schema's positive (or negative) literals
  std::int32_t index = -1;      // kMatch: index into indexes_
  std::uint8_t orderLimit = 0;  // fluent literals: 0 none, 1 order < delta, 2 order <= delta
  bool fluent = false;
  std::vector<ArgAction> args;
  std::vector<std::int32_t> keyPositions;
  std::vector<std::pair<std::int32_t, std::int32_t>> typeChecks;  // (variable, domain)
  std::int32_t var = -1, domain = -1;                             // kEnumerate, kAssign
  Term a = 0, b = 0;                                              // checks, kAssign (source in b)
};

}  // namespace

struct Exploration::Plan {
  int schema = -1;
  int delta = -1;  // positive literal the delta atom is unified with, -1 for none
  std::vector<ArgAction> deltaArgs;
  std::vector<std::pair<std::int32_t, std::int32_t>> deltaTypeChecks;
  std::vector<Step> steps;
};

Exploration::Exploration(normal::Normalized& task) : task_(task), conditions_(task) {}
Exploration::~Exploration() = default;

// ---- plans

void Exploration::buildPlans() {
  const std::size_t numPredicates = task_.predicates.size();
  triggers_.assign(numPredicates, {});
  predicateIndexes_.assign(numPredicates, {});
  schemaPlanBase_.clear();
  for (std::size_t s = 0; s < task_.schemas.size(); ++s) {
    const normal::Schema& schema = task_.schemas[s];
    schemaPlanBase_.push_back(static_cast<int>(deltaPlan_.size()));
    bool anyFluent = false;
    for (std::size_t j = 0; j < schema.positive.size(); ++j) {
      const std::int32_t p = schema.positive[j].predicate;
      if (task_.isStatic[static_cast<std::size_t>(p)]) {
        deltaPlan_.push_back(-1);
        continue;
      }
      anyFluent = true;
      deltaPlan_.push_back(static_cast<int>(plans_.size()));
      plans_.push_back(buildPlan(static_cast<int>(s), static_cast<int>(j)));
      triggers_[static_cast<std::size_t>(p)].emplace_back(static_cast<int>(s), static_cast<int>(j));
    }
    if (!anyFluent) {
      staticPlans_.push_back(static_cast<int>(plans_.size()));
      plans_.push_back(buildPlan(static_cast<int>(s), -1));
    }
    // The complex conjuncts, and whether bindings give unique candidates.
    partIds_.push_back(static_cast<int>(complexOf_.empty() ? 0 : partIds_.back() + complexOf_.back().size()));
    std::vector<ComplexPart> parts;
    for (const Cond& c : schema.complex) {
      ComplexPart part{&c, grounding::freeVariables(c), false};
      part.cached = part.freeVars.size() < schema.parameters.size();
      parts.push_back(std::move(part));
    }
    complexOf_.push_back(std::move(parts));
    const normal::Action& action = task_.actions[static_cast<std::size_t>(schema.action)];
    int schemasOfAction = 0;
    for (const normal::Schema& other : task_.schemas) schemasOfAction += other.action == schema.action;
    uniqueCandidates_.push_back(schema.complex.empty() && schemasOfAction == 1 &&
                                static_cast<int>(schema.parameters.size()) == action.numParameters);
  }
}

// The join plan of one schema while buildPlan makes it: the variables bound so far, and which
// of the schema's equalities, distinctions and negative static literals have their check.
struct Exploration::PlanBuilder {
  PlanBuilder(Exploration& exploration, int schemaIndex, int delta)
      : ex(exploration),
        schema(ex.task_.schemas[static_cast<std::size_t>(schemaIndex)]),
        action(ex.task_.actions[static_cast<std::size_t>(schema.action)]),
        bound(action.varDomain.size(), 0),
        equalDone(schema.equal.size(), 0),
        distinctDone(schema.distinct.size(), 0),
        negativeDone(schema.negative.size(), 0) {
    plan.schema = schemaIndex;
    plan.delta = delta;
  }

  bool needsTypeCheck(int var) const {
    return !ex.task_.domains[static_cast<std::size_t>(action.varDomain[static_cast<std::size_t>(var)])].all;
  }
  std::int32_t domainOf(int var) const { return action.varDomain[static_cast<std::size_t>(var)]; }
  bool isBound(Term t) const { return !isVariable(t) || bound[static_cast<std::size_t>(variableOf(t))]; }

  // Unification of a literal's arguments with an atom: what to do per position.
  void argActions(const normal::Atom& a, std::vector<ArgAction>& out,
                  std::vector<std::pair<std::int32_t, std::int32_t>>& checks) {
    out.clear();
    for (Term t : a.args) {
      if (!isVariable(t)) {
        out.push_back({ArgAction::kConst, t});
      } else {
        const int v = variableOf(t);
        if (bound[static_cast<std::size_t>(v)]) {
          const bool bindsHere = std::any_of(
              out.begin(), out.end(), [&](const ArgAction& x) { return x.kind == ArgAction::kBind && x.value == v; });
          out.push_back({bindsHere ? ArgAction::kRepeat : ArgAction::kBound, v});
        } else {
          out.push_back({ArgAction::kBind, v});
          bound[static_cast<std::size_t>(v)] = 1;
          if (needsTypeCheck(v)) checks.emplace_back(v, domainOf(v));
        }
      }
    }
  }

  // Every variable of the delta literal is bound by the delta atom itself.
  void bindDelta() {
    const normal::Atom& a = schema.positive[static_cast<std::size_t>(plan.delta)];
    plan.deltaArgs.clear();
    for (Term t : a.args) {
      if (!isVariable(t)) {
        plan.deltaArgs.push_back({ArgAction::kConst, t});
        continue;
      }
      const int v = variableOf(t);
      if (bound[static_cast<std::size_t>(v)]) {
        plan.deltaArgs.push_back({ArgAction::kRepeat, v});
      } else {
        plan.deltaArgs.push_back({ArgAction::kBind, v});
        bound[static_cast<std::size_t>(v)] = 1;
        if (needsTypeCheck(v)) plan.deltaTypeChecks.emplace_back(v, domainOf(v));
      }
    }
  }

  // Places every check whose terms are bound, until an assignment binds nothing more.
  void flushChecks() {
    bool progress = true;
    while (progress) {
      progress = placeEqualities();
      placeDistinctions();
      placeNegativeStatics();
    }
  }

  // An equality of two bound terms is checked, one with a single bound term assigns the other;
  // true when a variable got bound.
  bool placeEqualities() {
    bool progress = false;
    for (std::size_t i = 0; i < schema.equal.size(); ++i) {
      if (equalDone[i]) continue;
      auto [a, b] = schema.equal[i];
      if (isBound(a) && isBound(b)) {
        Step s;
        s.kind = Step::kCheckEqual;
        s.a = a;
        s.b = b;
        plan.steps.push_back(std::move(s));
        equalDone[i] = 1;
      } else if (isBound(a) || isBound(b)) {
        if (!isBound(a)) std::swap(a, b);  // b is now the unbound variable
        Step s;
        s.kind = Step::kAssign;
        s.var = variableOf(b);
        s.domain = needsTypeCheck(s.var) ? domainOf(s.var) : -1;
        s.b = a;
        plan.steps.push_back(std::move(s));
        bound[static_cast<std::size_t>(variableOf(b))] = 1;
        equalDone[i] = 1;
        progress = true;
      }
    }
    return progress;
  }

  void placeDistinctions() {
    for (std::size_t i = 0; i < schema.distinct.size(); ++i) {
      if (distinctDone[i]) continue;
      auto [a, b] = schema.distinct[i];
      if (isBound(a) && isBound(b)) {
        Step s;
        s.kind = Step::kCheckDistinct;
        s.a = a;
        s.b = b;
        plan.steps.push_back(std::move(s));
        distinctDone[i] = 1;
      }
    }
  }

  void placeNegativeStatics() {
    for (std::size_t i = 0; i < schema.negative.size(); ++i) {
      const normal::Atom& a = schema.negative[i];
      if (negativeDone[i] || !ex.task_.isStatic[static_cast<std::size_t>(a.predicate)]) continue;
      if (std::all_of(a.args.begin(), a.args.end(), [this](Term t) { return isBound(t); })) {
        Step s;
        s.kind = Step::kCheckNotStatic;
        s.literal = static_cast<std::int32_t>(i);
        for (Term t : a.args)
          s.args.push_back(isVariable(t) ? ArgAction{ArgAction::kBound, variableOf(t)}
                                         : ArgAction{ArgAction::kConst, t});
        plan.steps.push_back(std::move(s));
        negativeDone[i] = 1;
      }
    }
  }

  // Selectivity estimates from the init: atoms per predicate, distinct values per position.
  double estimate(const normal::Atom& a) const {
    const auto p = static_cast<std::size_t>(a.predicate);
    double est = std::max<double>(1.0, static_cast<double>(ex.predicateSize_[p]));
    for (std::size_t i = 0; i < a.args.size(); ++i)
      if (isBound(a.args[i])) est /= std::max<double>(1.0, static_cast<double>(ex.distinctValues_[p][i]));
    if (!ex.task_.isStatic[p]) est = est * 2.0 + 1.0;  // fluent extents grow during the fixpoint
    return est;
  }

  // The next literal of `remaining` to join: fully bound first, then connected ones, then by
  // estimated size.
  std::size_t pickNext(const std::vector<int>& remaining) const {
    std::size_t best = 0;
    double bestScore = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < remaining.size(); ++r) {
      const normal::Atom& a = schema.positive[static_cast<std::size_t>(remaining[r])];
      bool anyBound = false, allBound = true;
      for (Term t : a.args) {
        if (isBound(t))
          anyBound = true;
        else
          allBound = false;
      }
      double score = estimate(a);
      if (allBound)
        score -= 1e18;
      else if (!anyBound && !a.args.empty())
        score += 1e12;
      if (score < bestScore) {
        bestScore = score;
        best = r;
      }
    }
    return best;
  }

  // The step joining positive literal j: a look-up when all its arguments are bound, else a
  // match through the index of its predicate over the bound positions.
  void addLiteralStep(int j) {
    const normal::Atom& a = schema.positive[static_cast<std::size_t>(j)];
    Step s;
    s.literal = j;
    s.fluent = !ex.task_.isStatic[static_cast<std::size_t>(a.predicate)];
    if (s.fluent && plan.delta >= 0) s.orderLimit = j < plan.delta ? 1 : 2;
    argActions(a, s.args, s.typeChecks);
    bool allBound = true;
    for (std::size_t i = 0; i < s.args.size(); ++i) {
      if (s.args[i].kind == ArgAction::kConst || s.args[i].kind == ArgAction::kBound)
        s.keyPositions.push_back(static_cast<std::int32_t>(i));
      else
        allBound = false;
    }
    if (allBound) {
      s.kind = Step::kLookup;
    } else {
      s.kind = Step::kMatch;
      s.index = indexFor(static_cast<std::size_t>(a.predicate), s.keyPositions, s.fluent);
    }
    plan.steps.push_back(std::move(s));
  }

  // The index of predicate p over these positions, made when there is none yet.
  std::int32_t indexFor(std::size_t p, const std::vector<std::int32_t>& positions, bool fluent) {
    std::int32_t found = -1;
    for (int idx : ex.predicateIndexOwners_[p])
      if (ex.indexes_[static_cast<std::size_t>(idx)].positions() == positions) found = idx;
    if (found < 0) {
      found = static_cast<std::int32_t>(ex.indexes_.size());
      ex.indexes_.emplace_back(positions);
      ex.predicateIndexOwners_[p].push_back(found);
      if (fluent) ex.predicateIndexes_[p].push_back(found);
    }
    return found;
  }

  Exploration& ex;
  const normal::Schema& schema;
  const normal::Action& action;
  Plan plan;
  std::vector<std::uint8_t> bound;
  std::vector<std::uint8_t> equalDone, distinctDone, negativeDone;
};

Exploration::Plan Exploration::buildPlan(int schemaIndex, int delta) {
  PlanBuilder b(*this, schemaIndex, delta);
  if (delta >= 0) b.bindDelta();
  std::vector<int> remaining;
  for (std::size_t j = 0; j < b.schema.positive.size(); ++j)
    if (static_cast<int>(j) != delta) remaining.push_back(static_cast<int>(j));

  b.flushChecks();
  while (!remaining.empty()) {
    const std::size_t best = b.pickNext(remaining);
    const int j = remaining[best];
    remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(best));
    b.addLiteralStep(j);
    b.flushChecks();
  }
  for (int v : b.schema.parameters) {
    if (b.bound[static_cast<std::size_t>(v)]) continue;
    Step s;
    s.kind = Step::kEnumerate;
    s.var = v;
    s.domain = b.domainOf(v);
    b.plan.steps.push_back(std::move(s));
    b.bound[static_cast<std::size_t>(v)] = 1;
    b.flushChecks();
  }
  return std::move(b.plan);
}

// ---- the fixpoint

void Exploration::ensureAtomArrays() {
  const auto n = static_cast<std::size_t>(task_.atoms.size());
  if (order_.size() < n) {
    order_.resize(n, -1);
    complementReached_.resize(n, 1);  // atoms interned after the init are false initially
    watchHead_.resize(2 * n, -1);
  }
}

void Exploration::reach(std::int32_t atom) {
  ensureAtomArrays();
  if (order_[static_cast<std::size_t>(atom)] >= 0) return;
  order_[static_cast<std::size_t>(atom)] = static_cast<std::int32_t>(reached_.size());
  reached_.push_back(atom);
  const auto p = static_cast<std::size_t>(task_.atoms.key(atom));
  for (int idx : predicateIndexes_[p]) indexes_[static_cast<std::size_t>(idx)].add(atom, task_.atoms.values(atom));
}

void Exploration::reachComplement(std::int32_t atom) {
  ensureAtomArrays();
  if (complementReached_[static_cast<std::size_t>(atom)]) return;
  complementReached_[static_cast<std::size_t>(atom)] = 1;
  complementQueue_.push_back(atom);
}

void Exploration::wakeWatchers(Lit l) {
  for (std::int32_t e = watchHead_[static_cast<std::size_t>(l)]; e >= 0;
       e = watchEntries_[static_cast<std::size_t>(e)].second) {
    Rule& rule = rules_[static_cast<std::size_t>(watchEntries_[static_cast<std::size_t>(e)].first)];
    if (--rule.remaining == 0) {
      const Rule done = rule;  // fire() may grow rules_
      if (done.isCandidate)
        fire(done.target);
      else
        reachLiteral(done.target);
    }
  }
}

void Exploration::run() {
  // Statistics of the init for join ordering, then the plans.
  const std::size_t numPredicates = task_.predicates.size();
  predicateSize_.assign(numPredicates, 0);
  distinctValues_.assign(numPredicates, {});
  predicateIndexOwners_.assign(numPredicates, {});
  {
    std::vector<std::vector<std::vector<std::uint8_t>>> seen(numPredicates);
    for (std::size_t p = 0; p < numPredicates; ++p) {
      distinctValues_[p].assign(static_cast<std::size_t>(task_.arity[p]), 0);
      seen[p].assign(static_cast<std::size_t>(task_.arity[p]), std::vector<std::uint8_t>(task_.objects.size(), 0));
    }
    for (std::int32_t atom = 0; atom < task_.atoms.size(); ++atom) {
      const auto p = static_cast<std::size_t>(task_.atoms.key(atom));
      ++predicateSize_[p];
      const auto args = task_.atoms.values(atom);
      for (std::size_t i = 0; i < args.size(); ++i) {
        auto& flag = seen[p][i][static_cast<std::size_t>(args[i])];
        if (!flag) {
          flag = 1;
          ++distinctValues_[p][i];
        }
      }
    }
  }
  buildPlans();
  // Static indexes are filled once from the init; fluent ones as atoms are reached.
  for (std::size_t p = 0; p < numPredicates; ++p) {
    if (!task_.isStatic[p]) continue;
    for (int idx : predicateIndexOwners_[p]) {
      JoinIndex& index = indexes_[static_cast<std::size_t>(idx)];
      for (std::int32_t atom = 0; atom < task_.atoms.size(); ++atom)
        if (task_.atoms.key(atom) == static_cast<std::int32_t>(p)) index.add(atom, task_.atoms.values(atom));
    }
  }
  std::size_t maxVars = 0;
  for (const normal::Action& a : task_.actions) maxVars = std::max(maxVars, a.varDomain.size());
  env_.assign(maxVars, 0);
  expandEnv_.assign(maxVars, 0);

  ensureAtomArrays();
  for (std::int32_t atom : task_.init) complementReached_[static_cast<std::size_t>(atom)] = 0;
  for (std::int32_t atom : task_.init) reach(atom);
  deltaOrder_ = std::numeric_limits<std::int32_t>::max();
  for (int p : staticPlans_) execute(plans_[static_cast<std::size_t>(p)], 0);

  std::size_t pos = 0, complementPos = 0;
  while (pos < reached_.size() || complementPos < complementQueue_.size()) {
    while (complementPos < complementQueue_.size()) wakeWatchers(makeLit(complementQueue_[complementPos++], true));
    if (pos == reached_.size()) continue;
    const std::int32_t atom = reached_[pos];
    wakeWatchers(makeLit(atom, false));
    const auto p = static_cast<std::size_t>(task_.atoms.key(atom));
    for (const auto& [schema, literal] : triggers_[p]) {
      const Plan& plan = plans_[static_cast<std::size_t>(
          deltaPlan_[static_cast<std::size_t>(schemaPlanBase_[static_cast<std::size_t>(schema)] + literal)])];
      deltaOrder_ = static_cast<std::int32_t>(pos);
      if (unifyDelta(plan, atom)) execute(plan, 0);
    }
    ++pos;
  }
}

bool Exploration::unifyDelta(const Plan& plan, std::int32_t atom) {
  const auto args = task_.atoms.values(atom);
  for (std::size_t i = 0; i < plan.deltaArgs.size(); ++i) {
    const ArgAction& x = plan.deltaArgs[i];
    switch (x.kind) {
      case ArgAction::kConst:
        if (args[i] != x.value) return false;
        break;
      case ArgAction::kBind: env_[static_cast<std::size_t>(x.value)] = args[i]; break;
      default:
        if (env_[static_cast<std::size_t>(x.value)] != args[i]) return false;
        break;
    }
  }
  for (const auto& [var, domain] : plan.deltaTypeChecks)
    if (!task_.domains[static_cast<std::size_t>(domain)]
             .member[static_cast<std::size_t>(env_[static_cast<std::size_t>(var)])])
      return false;
  return true;
}

void Exploration::execute(const Plan& plan, std::size_t stepIndex) {
  if (stepIndex == plan.steps.size()) {
    instantiate(plan.schema);
    return;
  }
  const Step& s = plan.steps[stepIndex];
  auto value = [&](Term t) { return isVariable(t) ? env_[static_cast<std::size_t>(variableOf(t))] : t; };
  switch (s.kind) {
    case Step::kMatch: {
      const JoinIndex& index = indexes_[static_cast<std::size_t>(s.index)];
      key_.clear();
      for (std::int32_t pos : s.keyPositions) {
        const ArgAction& x = s.args[static_cast<std::size_t>(pos)];
        key_.push_back(x.kind == ArgAction::kConst ? x.value : env_[static_cast<std::size_t>(x.value)]);
      }
      for (std::int32_t e = index.first(key_); e >= 0; e = index.next(e)) {
        const std::int32_t atom = index.atom(e);
        if (s.orderLimit != 0) {
          const std::int32_t ord = order_[static_cast<std::size_t>(atom)];
          if (s.orderLimit == 1 ? ord >= deltaOrder_ : ord > deltaOrder_) break;
        }
        const auto args = task_.atoms.values(atom);
        bool ok = true;
        for (std::size_t i = 0; i < s.args.size() && ok; ++i) {
          const ArgAction& x = s.args[i];
          if (x.kind == ArgAction::kBind)
            env_[static_cast<std::size_t>(x.value)] = args[i];
          else if (x.kind == ArgAction::kRepeat)
            ok = env_[static_cast<std::size_t>(x.value)] == args[i];
        }
        if (!ok) continue;
        for (const auto& [var, domain] : s.typeChecks)
          if (!task_.domains[static_cast<std::size_t>(domain)]
                   .member[static_cast<std::size_t>(env_[static_cast<std::size_t>(var)])]) {
            ok = false;
            break;
          }
        if (ok) execute(plan, stepIndex + 1);
      }
      return;
    }
    case Step::kLookup: {
      key_.clear();
      for (const ArgAction& x : s.args)
        key_.push_back(x.kind == ArgAction::kConst ? x.value : env_[static_cast<std::size_t>(x.value)]);
      const normal::Atom& a =
          task_.schemas[static_cast<std::size_t>(plan.schema)].positive[static_cast<std::size_t>(s.literal)];
      const std::int32_t atom = task_.atoms.find(a.predicate, key_);
      if (atom < 0) return;
      if (s.fluent) {
        if (static_cast<std::size_t>(atom) >= order_.size()) return;
        const std::int32_t ord = order_[static_cast<std::size_t>(atom)];
        if (ord < 0) return;
        if (s.orderLimit == 1 && ord >= deltaOrder_) return;
        if (s.orderLimit == 2 && ord > deltaOrder_) return;
      }
      execute(plan, stepIndex + 1);
      return;
    }
    case Step::kEnumerate:
      for (std::int32_t o : task_.domains[static_cast<std::size_t>(s.domain)].objects) {
        env_[static_cast<std::size_t>(s.var)] = o;
        execute(plan, stepIndex + 1);
      }
      return;
    case Step::kAssign: {
      const std::int32_t o = value(s.b);
      if (s.domain >= 0 && !task_.domains[static_cast<std::size_t>(s.domain)].member[static_cast<std::size_t>(o)])
        return;
      env_[static_cast<std::size_t>(s.var)] = o;
      execute(plan, stepIndex + 1);
      return;
    }
    case Step::kCheckEqual:
      if (value(s.a) == value(s.b)) execute(plan, stepIndex + 1);
      return;
    case Step::kCheckDistinct:
      if (value(s.a) != value(s.b)) execute(plan, stepIndex + 1);
      return;
    case Step::kCheckNotStatic: {
      key_.clear();
      for (const ArgAction& x : s.args)
        key_.push_back(x.kind == ArgAction::kConst ? x.value : env_[static_cast<std::size_t>(x.value)]);
      const normal::Atom& a =
          task_.schemas[static_cast<std::size_t>(plan.schema)].negative[static_cast<std::size_t>(s.literal)];
      if (!task_.staticTrue(a.predicate, key_)) execute(plan, stepIndex + 1);
      return;
    }
  }
}

// ---- instances and candidates

void Exploration::instantiate(int schemaIndex) {
  const normal::Schema& schema = task_.schemas[static_cast<std::size_t>(schemaIndex)];
  const normal::Action& action = task_.actions[static_cast<std::size_t>(schema.action)];
  lits_.clear();
  for (const normal::Atom& a : schema.positive) {
    const std::int32_t atom = conditions_.atomOf(a, env_, false);
    if (atom >= 0) lits_.push_back(makeLit(atom, false));
  }
  for (const normal::Atom& a : schema.negative) {
    const std::int32_t atom = conditions_.atomOf(a, env_, true);
    if (atom >= 0) lits_.push_back(makeLit(atom, true));
  }
  ensureAtomArrays();
  std::sort(lits_.begin(), lits_.end());
  lits_.erase(std::unique(lits_.begin(), lits_.end()), lits_.end());
  for (std::size_t i = 1; i < lits_.size(); ++i)
    if (litAtom(lits_[i]) == litAtom(lits_[i - 1])) return;  // p and not p

  const std::vector<ComplexPart>& complex = complexOf_[static_cast<std::size_t>(schemaIndex)];
  if (!complex.empty()) {
    dnf_.assign(1, Conjunction{});
    try {
      for (std::size_t i = 0; i < complex.size() && !dnf_.empty(); ++i) {
        const ComplexPart& part = complex[i];
        if (!part.cached) {
          conditions_.ground(*part.cond, env_, action.varDomain, partDnf_);
          conditions_.conjoin(dnf_, partDnf_);
          continue;
        }
        key_.clear();
        for (int v : part.freeVars) key_.push_back(env_[static_cast<std::size_t>(v)]);
        bool isNew = false;
        const std::int32_t id = dnfCacheKeys_.intern(
            partIds_[static_cast<std::size_t>(schemaIndex)] + static_cast<std::int32_t>(i), key_, &isNew);
        if (isNew) {
          dnfCache_.emplace_back();
          conditions_.ground(*part.cond, env_, action.varDomain, dnfCache_.back());
        }
        conditions_.conjoin(dnf_, dnfCache_[static_cast<std::size_t>(id)]);
      }
    } catch (const DnfTooLarge&) {
      throw InputError(
          action.where,
          "the precondition of action '" + action.name + "' is too large to expand into disjunctive normal form",
          /*unsupported=*/true);
    }
    ensureAtomArrays();
    if (dnf_.empty()) return;
  }

  bool isNew = false;
  const std::int32_t instance = instanceTable_.intern(
      schema.action, std::span<const std::int32_t>(env_.data(), static_cast<std::size_t>(action.numParameters)),
      &isNew);
  if (isNew) {
    Instance inst;
    inst.action = schema.action;
    instances_.push_back(inst);
  }
  const bool unique = uniqueCandidates_[static_cast<std::size_t>(schemaIndex)] != 0;
  if (complex.empty()) {
    addCandidate(instance, lits_, unique);
    return;
  }
  std::vector<Lit> merged;
  for (const Conjunction& conj : dnf_) {
    merged.clear();
    std::set_union(lits_.begin(), lits_.end(), conj.begin(), conj.end(), std::back_inserter(merged));
    bool contradiction = false;
    for (std::size_t i = 1; i < merged.size(); ++i)
      if (litAtom(merged[i]) == litAtom(merged[i - 1])) contradiction = true;
    if (!contradiction) addCandidate(instance, merged, false);
  }
}

void Exploration::addCandidate(std::int32_t instance, const std::vector<Lit>& lits, bool unique) {
  if (!unique) {
    bool isNew = false;
    candidateTable_.intern(instance, lits, &isNew);
    if (!isNew) return;
  }
  const auto id = static_cast<std::int32_t>(candidates_.size());
  Candidate c;
  c.instance = instance;
  c.litBegin = static_cast<std::uint32_t>(litPool_.size());
  c.litCount = static_cast<std::uint32_t>(lits.size());
  litPool_.insert(litPool_.end(), lits.begin(), lits.end());
  candidates_.push_back(c);
  await(lits.data(), lits.data() + lits.size(), id, true);
}

void Exploration::await(const Lit* begin, const Lit* end, std::int32_t target, bool isCandidate) {
  std::int32_t waiting = 0;
  for (const Lit* l = begin; l != end; ++l)
    if (!literalReached(*l)) ++waiting;
  if (waiting == 0) {
    if (isCandidate)
      fire(target);
    else
      reachLiteral(target);
    return;
  }
  const auto rule = static_cast<std::int32_t>(rules_.size());
  rules_.push_back({waiting, target, isCandidate});
  for (const Lit* l = begin; l != end; ++l)
    if (!literalReached(*l)) watch(*l, rule);
}

void Exploration::watch(Lit l, std::int32_t rule) {
  const auto e = static_cast<std::int32_t>(watchEntries_.size());
  watchEntries_.emplace_back(rule, watchHead_[static_cast<std::size_t>(l)]);
  watchHead_[static_cast<std::size_t>(l)] = e;
}

void Exploration::fire(std::int32_t candidate) {
  candidates_[static_cast<std::size_t>(candidate)].fired = true;
  const std::int32_t instance = candidates_[static_cast<std::size_t>(candidate)].instance;
  if (instances_[static_cast<std::size_t>(instance)].expanded) return;
  expand(instance);
  const Instance& inst = instances_[static_cast<std::size_t>(instance)];
  const std::uint32_t begin = inst.effectBegin, end = inst.effectBegin + inst.effectCount;
  for (std::uint32_t i = begin; i < end; ++i) {
    const GroundEffect e = effects_[i];
    if (!e.isAdd) {
      if (complementReached_[static_cast<std::size_t>(e.atom)]) continue;
      // A delete overridden by an unconditional add of the same atom changes nothing.
      bool overridden = false;
      for (std::uint32_t j = begin; j < end && !overridden; ++j)
        overridden = effects_[j].isAdd && effects_[j].atom == e.atom && effects_[j].condCount == 0;
      if (overridden) continue;
    }
    const Lit* cond = condPool_.data() + e.condBegin;
    await(cond, cond + e.condCount, makeLit(e.atom, !e.isAdd), false);
  }
}

void Exploration::expand(std::int32_t instance) {
  const normal::Action& action =
      task_.actions[static_cast<std::size_t>(instances_[static_cast<std::size_t>(instance)].action)];
  const auto args = instanceTable_.values(instance);
  std::copy(args.begin(), args.end(), expandEnv_.begin());
  const auto begin = static_cast<std::uint32_t>(effects_.size());
  for (const normal::EffectGroup& group : action.effects) {
    try {
      expandGroup(action, group, 0);
    } catch (const DnfTooLarge&) {
      throw InputError(
          action.where,
          "an effect condition of action '" + action.name + "' is too large to expand into disjunctive normal form",
          /*unsupported=*/true);
    }
  }
  ensureAtomArrays();
  Instance& done = instances_[static_cast<std::size_t>(instance)];
  done.effectBegin = begin;
  done.effectCount = static_cast<std::uint32_t>(effects_.size()) - begin;
  done.cost = task_.minimizeCost ? instanceCost(action) : 1;
  done.expanded = true;
}

void Exploration::expandGroup(const normal::Action& action, const normal::EffectGroup& group, std::size_t varIndex) {
  if (varIndex < group.vars.size()) {
    const int var = group.vars[varIndex];
    for (std::int32_t o :
         task_.domains[static_cast<std::size_t>(action.varDomain[static_cast<std::size_t>(var)])].objects) {
      expandEnv_[static_cast<std::size_t>(var)] = o;
      expandGroup(action, group, varIndex + 1);
    }
    return;
  }
  auto emit = [&](std::uint32_t condBegin, std::uint32_t condCount) {
    for (const normal::Atom& a : group.adds)
      effects_.push_back({conditions_.atomOf(a, expandEnv_, true), true, condBegin, condCount});
    for (const normal::Atom& a : group.deletes)
      effects_.push_back({conditions_.atomOf(a, expandEnv_, true), false, condBegin, condCount});
  };
  if (group.condition.kind == Cond::Kind::kTrue) {
    emit(0, 0);
    return;
  }
  Dnf dnf;
  conditions_.ground(group.condition, expandEnv_, action.varDomain, dnf);
  for (const Conjunction& conj : dnf) {
    const auto condBegin = static_cast<std::uint32_t>(condPool_.size());
    condPool_.insert(condPool_.end(), conj.begin(), conj.end());
    emit(condBegin, static_cast<std::uint32_t>(conj.size()));
  }
}

std::int64_t Exploration::instanceCost(const normal::Action& action) {
  std::int64_t cost = 0;
  for (const normal::CostTerm& term : action.cost) {
    if (term.function < 0) {
      cost += term.number;
      continue;
    }
    costKey_.clear();
    for (Term t : term.args)
      costKey_.push_back(isVariable(t) ? expandEnv_[static_cast<std::size_t>(variableOf(t))] : t);
    const std::int32_t id = task_.functionKeys.find(term.function, costKey_);
    if (id < 0) {
      std::string name = "(" + task_.functions[static_cast<std::size_t>(term.function)];
      for (std::int32_t o : costKey_) name += " " + task_.objects[static_cast<std::size_t>(o)];
      name += ")";
      throw InputError(task_.problemWhere, "the init of problem '" + task_.problemName + "' gives no value for " +
                                               name + ", needed by the cost of action '" + action.name + "'");
    }
    const double v = task_.functionValues[static_cast<std::size_t>(id)];
    if (!(v >= 0.0) || std::floor(v) != v || v > 1e15)
      throw InputError(task_.functionValueWhere[static_cast<std::size_t>(id)],
                       "action costs must be non-negative integers (found " + std::to_string(v) + ")");
    cost += static_cast<std::int64_t>(v);
  }
  return cost;
}

}  // namespace asymov::task::grounding
