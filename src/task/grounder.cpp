#include "task/grounder.hpp"

#include <algorithm>
#include <numeric>
#include <string>

#include "task/ground_dnf.hpp"
#include "task/ground_reach.hpp"
#include "task/normalize.hpp"

namespace asymov::task {

namespace {

using grounding::Conjunction;
using grounding::Dnf;
using grounding::Lit;
using grounding::litAtom;
using grounding::litNegated;
using grounding::makeLit;

// Literal-level operators: a "fact" is a literal code (atom * 2, or atom * 2 + 1 for the
// complement "(not atom)"); every precondition and condition is a sorted set of them.
struct EffectScratch {
  std::int32_t fact = 0;
  bool add = true;
  bool dead = false;
  std::vector<Lit> cond;
};

struct OpScratch {
  std::vector<Lit> pre;
  std::vector<EffectScratch> effects;
  std::size_t count = 0;

  void clear() {
    pre.clear();
    count = 0;
  }
  EffectScratch& addEffect(std::int32_t fact, bool add) {
    if (count == effects.size()) effects.emplace_back();
    EffectScratch& e = effects[count++];
    e.fact = fact;
    e.add = add;
    e.dead = false;
    e.cond.clear();
    return e;
  }
};

struct OpStore {
  struct Op {
    std::int32_t instance;  // >= 0: Exploration instance; < 0: internal goal operator -1 - i
    std::int64_t cost;
    std::uint32_t preBegin, preCount, effBegin, effCount;
  };
  struct Eff {
    std::int32_t fact;
    bool add;
    std::uint32_t condBegin, condCount;
  };
  std::vector<Op> ops;
  std::vector<Eff> effs;
  std::vector<Lit> pool;

  void push(const OpScratch& s, std::int32_t instance, std::int64_t cost) {
    Op op{instance,
          cost,
          static_cast<std::uint32_t>(pool.size()),
          static_cast<std::uint32_t>(s.pre.size()),
          static_cast<std::uint32_t>(effs.size()),
          0};
    pool.insert(pool.end(), s.pre.begin(), s.pre.end());
    for (std::size_t i = 0; i < s.count; ++i) {
      const EffectScratch& e = s.effects[i];
      if (e.dead) continue;
      effs.push_back(
          {e.fact, e.add, static_cast<std::uint32_t>(pool.size()), static_cast<std::uint32_t>(e.cond.size())});
      pool.insert(pool.end(), e.cond.begin(), e.cond.end());
      ++op.effCount;
    }
    ops.push_back(op);
  }
  void load(std::size_t i, OpScratch& s) const {
    const Op& op = ops[i];
    s.clear();
    s.pre.assign(pool.begin() + op.preBegin, pool.begin() + op.preBegin + op.preCount);
    for (std::uint32_t k = op.effBegin; k < op.effBegin + op.effCount; ++k) {
      EffectScratch& e = s.addEffect(effs[k].fact, effs[k].add);
      e.cond.assign(pool.begin() + effs[k].condBegin, pool.begin() + effs[k].condBegin + effs[k].condCount);
    }
  }
};

bool contains(const std::vector<Lit>& sorted, Lit l) { return std::binary_search(sorted.begin(), sorted.end(), l); }

void sortUnique(std::vector<Lit>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

// Removes what an operator's effects cannot change. `complement(f)` is the fact that is true
// exactly when f is false, or -1. Returns false when no effect is left.
template <typename Complement>
bool simplifyOperator(OpScratch& s, Complement complement) {
  auto inPre = [&](Lit f) { return contains(s.pre, f); };
  for (std::size_t i = 0; i < s.count; ++i) {
    EffectScratch& e = s.effects[i];
    std::size_t w = 0;
    for (Lit c : e.cond) {
      if (inPre(c)) continue;
      const Lit cc = complement(c);
      if (cc >= 0 && inPre(cc)) {
        e.dead = true;
        break;
      }
      e.cond[w++] = c;
    }
    if (e.dead) continue;
    e.cond.resize(w);
    sortUnique(e.cond);
    for (Lit c : e.cond) {
      const Lit cc = complement(c);
      if (cc >= 0 && contains(e.cond, cc)) {
        e.dead = true;
        break;
      }
    }
    if (e.dead) continue;
    if (!e.add) {  // deleting what is already false
      const Lit cf = complement(e.fact);
      if (cf >= 0 && (inPre(cf) || contains(e.cond, cf))) e.dead = true;
    }
  }
  // Group the effects by fact.
  std::vector<std::uint32_t> order;
  order.reserve(s.count);
  for (std::size_t i = 0; i < s.count; ++i)
    if (!s.effects[i].dead) order.push_back(static_cast<std::uint32_t>(i));
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const EffectScratch& x = s.effects[a];
    const EffectScratch& y = s.effects[b];
    if (x.fact != y.fact) return x.fact < y.fact;
    if (x.add != y.add) return x.add > y.add;
    return x.cond < y.cond;
  });
  for (std::size_t g = 0; g < order.size();) {
    std::size_t end = g;
    while (end < order.size() && s.effects[order[end]].fact == s.effects[order[g]].fact) ++end;
    // Duplicates.
    for (std::size_t i = g + 1; i < end; ++i) {
      const EffectScratch& a = s.effects[order[i - 1]];
      EffectScratch& b = s.effects[order[i]];
      if (a.add == b.add && a.cond == b.cond) b.dead = true;
    }
    // A delete under a condition implying an add's condition never takes effect (adds win).
    for (std::size_t i = g; i < end; ++i) {
      EffectScratch& d = s.effects[order[i]];
      if (d.dead || d.add) continue;
      for (std::size_t j = g; j < end; ++j) {
        const EffectScratch& a = s.effects[order[j]];
        if (!a.dead && a.add && std::includes(d.cond.begin(), d.cond.end(), a.cond.begin(), a.cond.end())) {
          d.dead = true;
          break;
        }
      }
    }
    // Adding what is already true, when nothing deletes it.
    bool anyDelete = false;
    for (std::size_t i = g; i < end; ++i)
      if (!s.effects[order[i]].dead && !s.effects[order[i]].add) anyDelete = true;
    if (!anyDelete)
      for (std::size_t i = g; i < end; ++i) {
        EffectScratch& a = s.effects[order[i]];
        if (!a.dead && (inPre(a.fact) || contains(a.cond, a.fact))) a.dead = true;
      }
    g = end;
  }
  for (std::size_t i = 0; i < s.count; ++i)
    if (!s.effects[i].dead) return true;
  return false;
}

class TaskBuilder {
 public:
  TaskBuilder(normal::Normalized& n, const grounding::Exploration& ex) : n_(n), ex_(ex) {}

  GroundingResult build() {
    groundGoal();
    numAtoms_ = static_cast<std::size_t>(n_.atoms.size());
    needsComplement_.resize(numAtoms_, 0);
    markNegatedAtoms();
    closeComplements();
    translateOperators();
    propagate();
    return assemble();
  }

 private:
  bool reached(std::int32_t atom) const { return ex_.reached(atom); }

  // ---- operators over literals, from the fired candidates

  // The operator of a fired candidate over literals (complements not yet introduced), into s_.
  // False when it changes nothing.
  bool literalOperator(const grounding::Candidate& c) {
    const auto& litPool = ex_.litPool();
    const auto& effects = ex_.effects();
    const auto& condPool = ex_.condPool();
    const grounding::Instance& inst = ex_.instances()[static_cast<std::size_t>(c.instance)];
    s_.clear();
    for (std::uint32_t i = c.litBegin; i < c.litBegin + c.litCount; ++i) {
      const Lit l = litPool[i];
      if (litNegated(l) && !reached(litAtom(l))) continue;  // never true: its negation holds
      s_.pre.push_back(l);
    }
    for (std::uint32_t k = inst.effectBegin; k < inst.effectBegin + inst.effectCount; ++k) {
      const grounding::GroundEffect& e = effects[k];
      if (!e.isAdd && !reached(e.atom)) continue;
      bool possible = true;
      for (std::uint32_t i = e.condBegin; i < e.condBegin + e.condCount && possible; ++i) {
        const Lit l = condPool[i];
        possible = litNegated(l) ? ex_.complementReached(litAtom(l)) : reached(litAtom(l));
      }
      if (!possible) continue;
      EffectScratch& out = s_.addEffect(makeLit(e.atom, false), e.isAdd);
      for (std::uint32_t i = e.condBegin; i < e.condBegin + e.condCount; ++i) {
        const Lit l = condPool[i];
        if (litNegated(l) && !reached(litAtom(l))) continue;
        out.cond.push_back(l);
      }
    }
    return simplifyOperator(s_, [](Lit f) { return f ^ 1; });
  }

  // ---- which atoms need a complement fact
  void markNegatedAtoms() {
    auto mark = [&](Lit l) {
      if (litNegated(l)) needsComplement_[static_cast<std::size_t>(litAtom(l))] = 1;
    };
    const auto& candidates = ex_.candidates();
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      if (!candidates[c].fired || !literalOperator(candidates[c])) continue;
      for (Lit l : s_.pre) mark(l);
      bool conflict = false;
      for (std::size_t i = 0; i < s_.count; ++i) {
        const EffectScratch& e = s_.effects[i];
        if (e.dead) continue;
        for (Lit l : e.cond) mark(l);
        if (!e.add)
          for (std::size_t j = 0; j < s_.count && !conflict; ++j)
            conflict = !s_.effects[j].dead && s_.effects[j].add && s_.effects[j].fact == e.fact;
      }
      if (conflict) conflicts_.push_back(static_cast<std::uint32_t>(c));
    }
    for (const Conjunction& conj : goal_)
      for (Lit l : conj) mark(l);
  }

  // Deleting p (condition D) while also adding it (conditions C1..Ck) in one operator makes
  // "(not p)" true under D and not C1 and ... and not Ck: the atoms of the Ci need complements too.
  void closeComplements() {
    bool changed = !conflicts_.empty();
    while (changed) {
      changed = false;
      for (std::uint32_t c : conflicts_) {
        literalOperator(ex_.candidates()[c]);
        for (std::size_t k = 0; k < s_.count; ++k) {
          const EffectScratch& d = s_.effects[k];
          if (d.dead || d.add || !needsComplement_[static_cast<std::size_t>(litAtom(d.fact))]) continue;
          for (std::size_t j = 0; j < s_.count; ++j) {
            const EffectScratch& a = s_.effects[j];
            if (a.dead || !a.add || a.fact != d.fact) continue;
            for (Lit l : a.cond)
              if (!litNegated(l) && !needsComplement_[static_cast<std::size_t>(litAtom(l))]) {
                needsComplement_[static_cast<std::size_t>(litAtom(l))] = 1;
                changed = true;
              }
          }
        }
      }
    }
  }

  // ---- the goal as a DNF over literals
  void groundGoal() {
    std::vector<std::int32_t> env(n_.goalVarDomain.size(), 0);
    grounding::ConditionGrounder grounder(n_);
    Dnf dnf;
    try {
      grounder.ground(n_.goal, env, n_.goalVarDomain, dnf);
    } catch (const grounding::DnfTooLarge&) {
      throw InputError(n_.problemWhere, "the goal is too large to expand into disjunctive normal form",
                       /*unsupported=*/true);
    }
    for (Conjunction& conj : dnf) {
      bool possible = true;
      std::size_t w = 0;
      for (Lit l : conj) {
        if (litNegated(l)) {
          if (!reached(litAtom(l))) continue;
        } else if (!reached(litAtom(l))) {
          possible = false;
        }
        conj[w++] = l;
      }
      conj.resize(w);
      if (possible) goal_.push_back(std::move(conj));
    }
    goalWasFalse_ = dnf.empty();
    // A single conjunction stays the goal even when unreachable, so that the task says so.
    if (goal_.empty() && dnf.size() == 1) {
      goal_.push_back(std::move(dnf.front()));
    }
    // Absorb: a disjunct implied by another is useless.
    if (goal_.size() > 1) {
      std::sort(goal_.begin(), goal_.end(), [](const Conjunction& a, const Conjunction& b) {
        return a.size() != b.size() ? a.size() < b.size() : a < b;
      });
      goal_.erase(std::unique(goal_.begin(), goal_.end()), goal_.end());
      Dnf kept;
      for (Conjunction& t : goal_) {
        bool absorbed = false;
        for (const Conjunction& k : kept)
          if (std::includes(t.begin(), t.end(), k.begin(), k.end())) absorbed = true;
        if (!absorbed) kept.push_back(std::move(t));
      }
      goal_.swap(kept);
    }
  }

  bool factExists(Lit f) const {
    const auto a = static_cast<std::size_t>(litAtom(f));
    return litNegated(f) ? needsComplement_[a] != 0 : ex_.reached(litAtom(f));
  }

  // ---- operators over facts, complements kept in step with their atoms
  void translateOperators() {
    auto factComplement = [&](Lit f) { return factExists(f ^ 1) ? (f ^ 1) : -1; };
    OpScratch t;
    std::vector<Conjunction> product, next;
    Conjunction merged;
    const auto& candidates = ex_.candidates();
    // Upper bounds (memory that is reserved but never touched costs nothing).
    factOps_.ops.reserve(candidates.size());
    factOps_.effs.reserve(2 * ex_.effects().size());
    factOps_.pool.reserve(ex_.litPool().size() + 2 * ex_.condPool().size());
    for (const grounding::Candidate& candidate : candidates) {
      if (!candidate.fired || !literalOperator(candidate)) continue;
      const grounding::Instance& inst = ex_.instances()[static_cast<std::size_t>(candidate.instance)];
      t.clear();
      t.pre = s_.pre;
      for (std::size_t i = 0; i < s_.count; ++i) {
        const EffectScratch& e = s_.effects[i];
        if (e.dead) continue;
        const std::int32_t atom = litAtom(e.fact);
        const bool complemented = needsComplement_[static_cast<std::size_t>(atom)] != 0;
        t.addEffect(e.fact, e.add).cond = e.cond;
        if (!complemented) continue;
        if (e.add) {
          t.addEffect(e.fact ^ 1, false).cond = e.cond;
          continue;
        }
        // "(not p)" becomes true under this delete's condition and no add of p firing.
        product.assign(1, e.cond);
        for (std::size_t j = 0; j < s_.count && !product.empty(); ++j) {
          const EffectScratch& a = s_.effects[j];
          if (a.dead || !a.add || a.fact != e.fact) continue;
          next.clear();
          for (const Conjunction& conj : product)
            for (Lit c : a.cond) {
              merged = conj;
              merged.push_back(c ^ 1);
              sortUnique(merged);
              bool contradiction = false;
              for (std::size_t m = 1; m < merged.size(); ++m)
                if (litAtom(merged[m]) == litAtom(merged[m - 1])) contradiction = true;
              if (!contradiction) next.push_back(merged);
            }
          if (next.size() > 4096)
            throw InputError(n_.actions[static_cast<std::size_t>(inst.action)].where,
                             "conditional add and delete effects on the same atom are too many to "
                             "compile into complement facts",
                             /*unsupported=*/true);
          product.swap(next);
        }
        for (const Conjunction& conj : product) t.addEffect(e.fact ^ 1, true).cond = conj;
      }
      if (!simplifyOperator(t, factComplement)) continue;
      factOps_.push(t, candidate.instance, inst.cost);
    }
    // Internal operators reaching a disjunctive goal.
    if (goal_.size() > 1) {
      goalFact_ = static_cast<Lit>(2 * numAtoms_);  // a literal code past every atom
      for (std::size_t i = 0; i < goal_.size(); ++i) {
        t.clear();
        t.pre = goal_[i];
        t.addEffect(goalFact_, true);
        factOps_.push(t, -1 - static_cast<std::int32_t>(i), 0);
      }
    }
  }

  // ---- relaxed reachability over facts (complements included)
  void propagate() {
    const std::size_t numFacts = 2 * numAtoms_ + 2;  // + the internal goal fact and its unused pair
    factReached_.assign(numFacts, 0);
    opReached_.assign(factOps_.ops.size(), 0);
    effectWaiting_.assign(factOps_.effs.size(), 0);
    std::vector<std::int32_t> opWaiting(factOps_.ops.size(), 0);
    // Watch lists in compressed rows: operators by precondition, effects by condition.
    std::vector<std::uint32_t> preStart(numFacts + 1, 0), condStart(numFacts + 1, 0);
    for (const OpStore::Op& op : factOps_.ops) {
      for (std::uint32_t i = op.preBegin; i < op.preBegin + op.preCount; ++i)
        ++preStart[static_cast<std::size_t>(factOps_.pool[i]) + 1];
      for (std::uint32_t k = op.effBegin; k < op.effBegin + op.effCount; ++k) {
        const OpStore::Eff& e = factOps_.effs[k];
        for (std::uint32_t i = e.condBegin; i < e.condBegin + e.condCount; ++i)
          ++condStart[static_cast<std::size_t>(factOps_.pool[i]) + 1];
      }
    }
    std::partial_sum(preStart.begin(), preStart.end(), preStart.begin());
    std::partial_sum(condStart.begin(), condStart.end(), condStart.begin());
    std::vector<std::uint32_t> preRows(preStart.back()), condRows(condStart.back());
    {
      std::vector<std::uint32_t> preFill(preStart.begin(), preStart.end() - 1);
      std::vector<std::uint32_t> condFill(condStart.begin(), condStart.end() - 1);
      for (std::size_t o = 0; o < factOps_.ops.size(); ++o) {
        const OpStore::Op& op = factOps_.ops[o];
        opWaiting[o] = static_cast<std::int32_t>(op.preCount);
        for (std::uint32_t i = op.preBegin; i < op.preBegin + op.preCount; ++i)
          preRows[preFill[static_cast<std::size_t>(factOps_.pool[i])]++] = static_cast<std::uint32_t>(o);
        for (std::uint32_t k = op.effBegin; k < op.effBegin + op.effCount; ++k) {
          const OpStore::Eff& e = factOps_.effs[k];
          effectWaiting_[k] = static_cast<std::int32_t>(e.condCount);
          for (std::uint32_t i = e.condBegin; i < e.condBegin + e.condCount; ++i)
            condRows[condFill[static_cast<std::size_t>(factOps_.pool[i])]++] = k;
        }
      }
    }
    std::vector<std::int32_t> queue;
    auto reach = [&](Lit f) {
      if (!factReached_[static_cast<std::size_t>(f)]) {
        factReached_[static_cast<std::size_t>(f)] = 1;
        queue.push_back(f);
      }
    };
    std::vector<std::uint32_t> effectOwner(factOps_.effs.size());
    for (std::size_t o = 0; o < factOps_.ops.size(); ++o)
      for (std::uint32_t k = factOps_.ops[o].effBegin; k < factOps_.ops[o].effBegin + factOps_.ops[o].effCount; ++k)
        effectOwner[k] = static_cast<std::uint32_t>(o);
    auto fireOp = [&](std::size_t o) {
      opReached_[o] = 1;
      const OpStore::Op& op = factOps_.ops[o];
      for (std::uint32_t k = op.effBegin; k < op.effBegin + op.effCount; ++k)
        if (factOps_.effs[k].add && effectWaiting_[k] == 0) reach(factOps_.effs[k].fact);
    };
    // The initial state.
    initTrue_.assign(numFacts, 0);
    for (std::int32_t atom : n_.init) initTrue_[static_cast<std::size_t>(makeLit(atom, false))] = 1;
    for (std::size_t a = 0; a < numAtoms_; ++a)
      if (needsComplement_[a] && !initTrue_[2 * a]) initTrue_[2 * a + 1] = 1;
    for (std::size_t f = 0; f < numFacts; ++f)
      if (initTrue_[f]) reach(static_cast<Lit>(f));
    for (std::size_t o = 0; o < factOps_.ops.size(); ++o)
      if (opWaiting[o] == 0) fireOp(o);
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const auto f = static_cast<std::size_t>(queue[q]);
      for (std::uint32_t r = preStart[f]; r < preStart[f + 1]; ++r)
        if (--opWaiting[preRows[r]] == 0) fireOp(preRows[r]);
      for (std::uint32_t r = condStart[f]; r < condStart[f + 1]; ++r) {
        const std::uint32_t k = condRows[r];
        if (--effectWaiting_[k] == 0 && factOps_.effs[k].add && opReached_[effectOwner[k]])
          reach(factOps_.effs[k].fact);
      }
    }
    // Facts that are true initially and that no reachable effect deletes never change.
    deleted_.assign(numFacts, 0);
    for (std::size_t o = 0; o < factOps_.ops.size(); ++o) {
      if (!opReached_[o]) continue;
      const OpStore::Op& op = factOps_.ops[o];
      for (std::uint32_t k = op.effBegin; k < op.effBegin + op.effCount; ++k)
        if (!factOps_.effs[k].add && effectWaiting_[k] == 0)
          deleted_[static_cast<std::size_t>(factOps_.effs[k].fact)] = 1;
    }
  }

  bool constantTrue(Lit f) const {
    return initTrue_[static_cast<std::size_t>(f)] && !deleted_[static_cast<std::size_t>(f)];
  }
  bool keptFact(Lit f) const { return factReached_[static_cast<std::size_t>(f)] && !constantTrue(f); }

  std::string atomName(std::int32_t atom) const {
    std::string name = "(" + n_.predicates[static_cast<std::size_t>(n_.atoms.key(atom))];
    for (std::int32_t o : n_.atoms.values(atom)) {
      name += ' ';
      name += n_.objects[static_cast<std::size_t>(o)];
    }
    name += ')';
    return name;
  }

  std::string factName(Lit f) const {
    return litNegated(f) ? "(not " + atomName(litAtom(f)) + ")" : atomName(litAtom(f));
  }

  // ---- the Task
  GroundingResult assemble() {
    GroundingResult result;
    Task& task = result.task;
    std::vector<std::string> schemaNames;
    for (const normal::Action& a : n_.actions) schemaNames.push_back(a.name);
    task.setNames(n_.objects, n_.predicates, std::move(schemaNames));
    task.setUsesActionCosts(n_.minimizeCost);

    const std::size_t numFacts = 2 * numAtoms_ + 2;  // + the internal goal fact and its unused pair
    factId_.assign(numFacts, FactId());
    for (std::size_t f = 0; f < numFacts; ++f)
      if (keptFact(static_cast<Lit>(f))) addFact(task, static_cast<Lit>(f));
    addOperators(task);

    // Initial state.
    std::vector<FactId> init;
    for (std::size_t f = 0; f < numFacts; ++f)
      if (initTrue_[f] && keptFact(static_cast<Lit>(f))) init.push_back(factId_[f]);
    task.setInitial(std::move(init));

    const bool reachable = setGoal(task);
    result.goalReachable = reachable;
    if (!reachable) result.unreachableGoals = unreachableGoalNames();

    std::int64_t reachableFluents = 0;
    for (std::size_t a = 0; a < numAtoms_; ++a) reachableFluents += factReached_[2 * a];
    result.reachableAtoms = reachableFluents + n_.staticInitAtoms;
    result.staticAtoms = n_.staticInitAtoms;
    result.groundedOperators = task.numOperators();
    return result;
  }

  void addFact(Task& task, Lit f) {
    Task::FactInfo info;
    if (f == goalFact_) {
      info.name = "(asymov-internal-goal)";
    } else {
      info.name = factName(f);
      info.predicate = n_.atoms.key(litAtom(f));
      const auto args = n_.atoms.values(litAtom(f));
      info.arguments.assign(args.begin(), args.end());
      info.negated = litNegated(f);
    }
    factId_[static_cast<std::size_t>(f)] = task.addFact(std::move(info));
  }

  // Operators: drop what is unreachable or constant, simplify again, remove duplicates.
  void addOperators(Task& task) {
    OpScratch t;
    grounding::TupleTable seen;  // signatures of the operators already in the task
    std::vector<std::int32_t> signature;
    std::vector<std::size_t> live;
    for (std::size_t o = 0; o < factOps_.ops.size(); ++o) {
      if (!opReached_[o] || !reducedOperator(o, t)) continue;
      liveEffects(t, live);
      operatorSignature(factOps_.ops[o], t, live, signature);
      bool isNew = false;
      seen.intern(0, signature, &isNew);
      if (isNew) addOperator(task, factOps_.ops[o], t, live);
    }
  }

  // Fact operator o into `t` without its constant preconditions and conditions and without its
  // dead effects (never enabled, unreachable or constant), simplified again; false when nothing
  // is left of it.
  bool reducedOperator(std::size_t o, OpScratch& t) {
    auto factComplement = [&](Lit f) { return keptFact(f ^ 1) ? (f ^ 1) : -1; };
    factOps_.load(o, t);
    std::erase_if(t.pre, [&](Lit f) { return constantTrue(f); });
    const OpStore::Op& op = factOps_.ops[o];
    for (std::size_t i = 0; i < t.count; ++i) {
      EffectScratch& e = t.effects[i];
      if (effectWaiting_[op.effBegin + i] > 0 || !factReached_[static_cast<std::size_t>(e.fact)] ||
          constantTrue(e.fact)) {
        e.dead = true;
        continue;
      }
      std::erase_if(e.cond, [&](Lit f) { return constantTrue(f); });
    }
    return simplifyOperator(t, factComplement);
  }

  // The live effects of `t`, sorted by fact, adds first, then conditions.
  static void liveEffects(const OpScratch& t, std::vector<std::size_t>& live) {
    live.clear();
    for (std::size_t i = 0; i < t.count; ++i)
      if (!t.effects[i].dead) live.push_back(i);
    std::sort(live.begin(), live.end(), [&](std::size_t a, std::size_t b) {
      const EffectScratch& x = t.effects[a];
      const EffectScratch& y = t.effects[b];
      if (x.fact != y.fact) return x.fact < y.fact;
      if (x.add != y.add) return x.add > y.add;
      return x.cond < y.cond;
    });
  }

  // Signature for duplicate detection: instance, preconditions, effects.
  static void operatorSignature(const OpStore::Op& op, const OpScratch& t, const std::vector<std::size_t>& live,
                                std::vector<std::int32_t>& signature) {
    signature.clear();
    signature.push_back(op.instance);
    signature.insert(signature.end(), t.pre.begin(), t.pre.end());
    for (std::size_t i : live) {
      const EffectScratch& e = t.effects[i];
      signature.push_back(-1);
      signature.push_back(e.fact * 2 + (e.add ? 1 : 0));
      signature.insert(signature.end(), e.cond.begin(), e.cond.end());
    }
  }

  // The task operator of `op` (reduced into `t`, its live effects `live`), named after its instance.
  void addOperator(Task& task, const OpStore::Op& op, const OpScratch& t, const std::vector<std::size_t>& live) {
    std::vector<FactId> pre;
    for (Lit f : t.pre) pre.push_back(factId_[static_cast<std::size_t>(f)]);
    std::vector<Task::EffectSpec> effects;
    for (std::size_t i : live) {
      const EffectScratch& e = t.effects[i];
      Task::EffectSpec spec;
      spec.fact = factId_[static_cast<std::size_t>(e.fact)];
      spec.isAdd = e.add;
      for (Lit c : e.cond) spec.conditions.push_back(factId_[static_cast<std::size_t>(c)]);
      effects.push_back(std::move(spec));
    }
    if (op.instance < 0) {
      task.addOperator("(asymov-internal-goal-" + std::to_string(-1 - op.instance) + ")", 0, pre, effects, -1, {});
      return;
    }
    const grounding::Instance& inst = ex_.instances()[static_cast<std::size_t>(op.instance)];
    const auto args = ex_.instanceArguments(op.instance);
    std::string name = "(" + n_.actions[static_cast<std::size_t>(inst.action)].name;
    for (std::int32_t obj : args) {
      name += ' ';
      name += n_.objects[static_cast<std::size_t>(obj)];
    }
    name += ')';
    task.addOperator(std::move(name), n_.minimizeCost ? op.cost : 1, pre, effects, inst.action,
                     std::vector<std::int32_t>(args.begin(), args.end()));
  }

  // The task's goal; false when it is unreachable (its unreachable facts are added to the task
  // then, for honesty).
  bool setGoal(Task& task) {
    std::vector<FactId> goal;
    bool reachable = true;
    auto goalFactId = [&](Lit f) {
      if (!factId_[static_cast<std::size_t>(f)].valid()) addFact(task, f);  // unreachable: kept for honesty
      return factId_[static_cast<std::size_t>(f)];
    };
    if (goal_.size() > 1) {
      reachable = factReached_[static_cast<std::size_t>(goalFact_)] != 0;
      goal.push_back(goalFactId(goalFact_));
    } else if (goal_.size() == 1) {
      for (Lit f : goal_.front()) {
        if (!factReached_[static_cast<std::size_t>(f)]) {
          reachable = false;
          goal.push_back(goalFactId(f));
        } else if (!constantTrue(f)) {
          goal.push_back(factId_[static_cast<std::size_t>(f)]);
        }
      }
    } else {
      reachable = false;
      goalFact_ = static_cast<Lit>(2 * numAtoms_);
      goal.push_back(goalFactId(goalFact_));
    }
    task.setGoal(std::move(goal));
    return reachable;
  }

  // The goal's literals that cannot be reached, by name: static literals that are false, fluent
  // atoms never reached, complements never reached.
  std::vector<std::string> unreachableGoalNames() {
    std::vector<std::string> names;
    std::vector<std::int32_t> env(n_.goalVarDomain.size(), 0);
    std::vector<std::int32_t> args;
    auto literalName = [&](const normal::Cond& c) {
      std::string s = "(" + n_.predicates[static_cast<std::size_t>(c.atom.predicate)];
      for (std::int32_t o : args) s += " " + n_.objects[static_cast<std::size_t>(o)];
      s += ")";
      return c.negated ? "(not " + s + ")" : s;
    };
    auto visit = [&](auto& self, const normal::Cond& c) -> void {
      switch (c.kind) {
        case normal::Cond::Kind::kAtom: {
          args.clear();
          for (normal::Term t : c.atom.args)
            args.push_back(normal::isVariable(t) ? env[static_cast<std::size_t>(normal::variableOf(t))] : t);
          bool unreachable = false;
          if (n_.isStatic[static_cast<std::size_t>(c.atom.predicate)]) {
            unreachable = n_.staticTrue(c.atom.predicate, args) == c.negated;
          } else {
            const std::int32_t atom = n_.atoms.find(c.atom.predicate, args);
            const bool atomReached =
                atom >= 0 && ex_.reached(atom) && factReached_[static_cast<std::size_t>(makeLit(atom, false))];
            if (!c.negated)
              unreachable = !atomReached;
            else
              unreachable = atomReached && needsComplement_[static_cast<std::size_t>(atom)] &&
                            !factReached_[static_cast<std::size_t>(makeLit(atom, true))];
          }
          if (unreachable) {
            std::string name = literalName(c);
            if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
          }
          return;
        }
        case normal::Cond::Kind::kForall:
        case normal::Cond::Kind::kExists: {
          auto loop = [&](auto& inner, std::size_t i) -> void {
            if (i == c.vars.size()) {
              self(self, c.children.front());
              return;
            }
            const int v = c.vars[i];
            for (std::int32_t o :
                 n_.domains[static_cast<std::size_t>(n_.goalVarDomain[static_cast<std::size_t>(v)])].objects) {
              env[static_cast<std::size_t>(v)] = o;
              inner(inner, i + 1);
            }
          };
          loop(loop, 0);
          return;
        }
        default:
          for (const normal::Cond& child : c.children) self(self, child);
          return;
      }
    };
    visit(visit, n_.goalUnfolded);
    if (names.empty())
      names.push_back(goalWasFalse_ ? "(the goal is false in every state)"
                                    : "(no combination of the goal's conditions)");
    return names;
  }

  normal::Normalized& n_;
  const grounding::Exploration& ex_;
  OpScratch s_;
  OpStore factOps_;
  std::vector<std::uint32_t> conflicts_;  // candidates deleting and adding the same atom
  Dnf goal_;
  bool goalWasFalse_ = false;
  Lit goalFact_ = -1;
  std::size_t numAtoms_ = 0;
  std::vector<std::uint8_t> needsComplement_;
  std::vector<std::uint8_t> factReached_, opReached_, initTrue_, deleted_;
  std::vector<std::int32_t> effectWaiting_;
  std::vector<FactId> factId_;
};

}  // namespace

GroundingResult ground(const pddl::Domain& domain, const pddl::Problem& problem) {
  normal::Normalized n = normal::normalize(domain, problem);
  grounding::Exploration exploration(n);
  exploration.run();
  return TaskBuilder(n, exploration).build();
}

}  // namespace asymov::task
