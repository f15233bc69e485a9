#include "task/heuristics.hpp"

#include <gtest/gtest.h>

#include "random_task.hpp"

#include <array>
#include <random>
#include <stdexcept>

#include "task/successor_generator.hpp"

namespace asymov::task {
namespace {

Task::FactInfo info(std::string name) {
  Task::FactInfo i;
  i.name = std::move(name);
  return i;
}

// Facts a b c d; init {a}; goal {c, d}.
//   o1: a -> b (cost 2)   o2: b -> c (cost 3)   o3: a -> d (cost 4)   o4: b -> d (cost 1)
// Real costs: cost(b)=2, cost(c)=5, cost(d)=min(4, 2+1)=3.
//   h_max = 5, h_add = 8, relaxed plan {o1, o2, o4}: h_FF = 6; helpful: o1.
// Unit costs: cost(b)=1, cost(c)=2, cost(d)=1 (o3).
//   h_max = 2, h_add = 3, relaxed plan {o1, o2, o3}: h_FF = 3; helpful: o1, o3.
struct Chain {
  Task t;
  FactId a, b, c, d;
  OperatorId o1, o2, o3, o4;
  Chain() {
    a = t.addFact(info("a"));
    b = t.addFact(info("b"));
    c = t.addFact(info("c"));
    d = t.addFact(info("d"));
    o1 = t.addOperator("o1", 2, {a}, {{{}, b, true}});
    o2 = t.addOperator("o2", 3, {b}, {{{}, c, true}});
    o3 = t.addOperator("o3", 4, {a}, {{{}, d, true}});
    o4 = t.addOperator("o4", 1, {b}, {{{}, d, true}});
    t.setInitial({a});
    t.setGoal({c, d});
    t.setUsesActionCosts(true);
  }
  StateView init() {
    state = FactSet(t, t.initialFacts());
    return state.view();
  }
  FactSet state{t};
};

TEST(Heuristics, GoalCount) {
  Chain x;
  GoalCountHeuristic h(x.t, CostType::kNormal);
  EXPECT_EQ(h.evaluate(x.init()), 2);
  EXPECT_EQ(h.evaluate(std::vector<FactId>{x.c}), 1);
  EXPECT_EQ(h.evaluate(std::vector<FactId>{x.c, x.d}), 0);
  EXPECT_FALSE(h.providesPreferredOperators());
  EXPECT_FALSE(h.deadEndsAreReliable());
}

TEST(Heuristics, MaxAddFFWithRealCosts) {
  Chain x;
  MaxHeuristic hmax(x.t, CostType::kNormal);
  AdditiveHeuristic hadd(x.t, CostType::kNormal);
  FFHeuristic hff(x.t, CostType::kNormal);
  EXPECT_EQ(hmax.evaluate(x.init()), 5);
  EXPECT_EQ(hmax.lastFactCost(x.b), 2);
  EXPECT_EQ(hadd.evaluate(x.init()), 8);
  std::vector<OperatorId> preferred;
  EXPECT_EQ(hff.evaluate(x.init(), preferred), 6);
  EXPECT_EQ(preferred, std::vector<OperatorId>{x.o1});
  auto plan = hff.relaxedPlan(x.init());
  ASSERT_TRUE(plan);
  EXPECT_EQ(*plan, (std::vector<OperatorId>{x.o1, x.o2, x.o4}));
  EXPECT_EQ(hadd.evaluate(x.init(), preferred), 8);
  EXPECT_EQ(preferred, std::vector<OperatorId>{x.o1});
}

TEST(Heuristics, MaxAddFFWithUnitCosts) {
  Chain x;
  MaxHeuristic hmax(x.t, CostType::kUnit);
  AdditiveHeuristic hadd(x.t, CostType::kUnit);
  FFHeuristic hff(x.t, CostType::kUnit);
  EXPECT_EQ(hmax.evaluate(x.init()), 2);
  EXPECT_EQ(hadd.evaluate(x.init()), 3);
  std::vector<OperatorId> preferred;
  EXPECT_EQ(hff.evaluate(x.init(), preferred), 3);
  EXPECT_EQ(preferred, (std::vector<OperatorId>{x.o1, x.o3}));
  EXPECT_EQ(*hff.relaxedPlan(x.init()), (std::vector<OperatorId>{x.o1, x.o2, x.o3}));
}

TEST(Heuristics, PlainFactListEqualsPackedState) {
  Chain x;
  FFHeuristic hff(x.t, CostType::kNormal);
  FactSet s(x.t, std::vector<FactId>{x.b});
  std::vector<OperatorId> p1, p2;
  EXPECT_EQ(hff.evaluate(s.view(), p1), 4);  // o2 + o4
  EXPECT_EQ(hff.evaluate(std::vector<FactId>{x.b}, p2), 4);
  EXPECT_EQ(p1, p2);
  EXPECT_EQ(p1, (std::vector<OperatorId>{x.o2, x.o4}));
  EXPECT_EQ(*hff.relaxedPlan(std::vector<FactId>{x.b}), (std::vector<OperatorId>{x.o2, x.o4}));
  // Goal already true: zero and an empty relaxed plan.
  EXPECT_EQ(hff.evaluate(std::vector<FactId>{x.c, x.d}), 0);
  EXPECT_TRUE(hff.relaxedPlan(std::vector<FactId>{x.c, x.d})->empty());
  // A bitset of another size is refused.
  std::vector<std::uint64_t> wrong(3, 0);
  EXPECT_THROW(hff.evaluate(StateView(wrong)), std::invalid_argument);
}

TEST(Heuristics, DeadEndIsInfinite) {
  Task t;
  const FactId a = t.addFact(info("a")), b = t.addFact(info("b")), g = t.addFact(info("g"));
  t.addOperator("o", 1, {a}, {{{}, b, true}});
  t.addOperator("needs-g", 1, {g}, {{{}, a, true}});
  t.setInitial({a});
  t.setGoal({b, g});
  for (const char* name : {"max", "add", "ff"}) {
    auto h = createHeuristic(t, name, CostType::kUnit);
    std::vector<OperatorId> preferred{OperatorId(5)};
    EXPECT_EQ(h->evaluate(FactSet(t, t.initialFacts()).view(), preferred), kInfiniteCost) << name;
    EXPECT_TRUE(preferred.empty()) << name;
    EXPECT_TRUE(h->deadEndsAreReliable());
  }
  FFHeuristic ff(t, CostType::kUnit);
  EXPECT_FALSE(ff.relaxedPlan(t.initialFacts()).has_value());
  GoalCountHeuristic gc(t, CostType::kUnit);
  EXPECT_EQ(gc.evaluate(t.initialFacts()), 2);
}

// Conditional effect: `fire` (pre p) adds g only when q holds; `prepare` (pre p) adds q.
// Unit costs: cost(q) = 1, cost(g) = 1 + 1 = 2 for h_max, h_add and h_FF.
// `fire` is applicable in {p} but its supporting effect does not fire there: not helpful.
TEST(Heuristics, ConditionalEffects) {
  Task t;
  const FactId p = t.addFact(info("p")), q = t.addFact(info("q")), g = t.addFact(info("g"));
  const OperatorId fire = t.addOperator("fire", 1, {p}, {{{q}, g, true}});
  const OperatorId prepare = t.addOperator("prepare", 1, {p}, {{{}, q, true}});
  t.setInitial({p});
  t.setGoal({g});
  MaxHeuristic hmax(t, CostType::kUnit);
  AdditiveHeuristic hadd(t, CostType::kUnit);
  FFHeuristic hff(t, CostType::kUnit);
  EXPECT_EQ(hmax.evaluate(t.initialFacts()), 2);
  EXPECT_EQ(hadd.evaluate(t.initialFacts()), 2);
  std::vector<OperatorId> preferred;
  EXPECT_EQ(hff.evaluate(t.initialFacts(), preferred), 2);
  EXPECT_EQ(preferred, std::vector<OperatorId>{prepare});
  EXPECT_EQ(*hff.relaxedPlan(t.initialFacts()), (std::vector<OperatorId>{prepare, fire}));
  // Once q holds, `fire` is helpful.
  EXPECT_EQ(hff.evaluate(std::vector<FactId>{p, q}, preferred), 1);
  EXPECT_EQ(preferred, std::vector<OperatorId>{fire});
}

// Operators without preconditions, internal zero-cost operators, and an operator supporting
// two goal facts counted once.
TEST(Heuristics, NoPreconditionInternalAndSharedOperators) {
  Task t;
  const FactId r = t.addFact(info("r")), g1 = t.addFact(info("g1")), g2 = t.addFact(info("g2")),
               done = t.addFact(info("done"));
  const OperatorId free = t.addOperator("free", 3, {}, {{{}, r, true}});
  const OperatorId both = t.addOperator("both", 2, {r}, {{{}, g1, true}, {{}, g2, true}});
  const OperatorId internal = t.addOperator("reach", 0, {g1, g2}, {{{}, done, true}}, -1);
  t.setGoal({done});
  t.setUsesActionCosts(true);
  FFHeuristic unit(t, CostType::kUnit), normal(t, CostType::kNormal);
  MaxHeuristic hmax(t, CostType::kNormal);
  AdditiveHeuristic hadd(t, CostType::kNormal);
  std::vector<OperatorId> preferred;
  // Relaxed plan {free, both, reach}: unit 1 + 1 + 0, real 3 + 2 + 0.
  EXPECT_EQ(unit.evaluate(std::vector<FactId>{}, preferred), 2);
  EXPECT_EQ(preferred, std::vector<OperatorId>{free});
  EXPECT_EQ(normal.evaluate(std::vector<FactId>{}), 5);
  EXPECT_EQ(*normal.relaxedPlan(std::vector<FactId>{}), (std::vector<OperatorId>{free, both, internal}));
  EXPECT_EQ(hmax.evaluate(std::vector<FactId>{}), 5);
  // h_add counts `both` once per goal fact: 0 + (5 + 5) = 10.
  EXPECT_EQ(hadd.evaluate(std::vector<FactId>{}), 10);
}

// `x` adds f1, and f2 when c holds; `y` needs f1 and adds c. Goal f2: the relaxed plan must
// apply x twice (x, y, x), and h_FF counts it twice so that the plan stays valid.
TEST(Heuristics, ConditionalEffectNeededAfterItsOperatorRepeatsIt) {
  Task t;
  const FactId f1 = t.addFact(info("f1")), f2 = t.addFact(info("f2")), c = t.addFact(info("c"));
  const OperatorId x = t.addOperator("x", 1, {}, {{{}, f1, true}, {{c}, f2, true}});
  const OperatorId y = t.addOperator("y", 1, {f1}, {{{}, c, true}});
  t.setGoal({f2});
  FFHeuristic hff(t, CostType::kUnit);
  EXPECT_EQ(*hff.relaxedPlan(std::vector<FactId>{}), (std::vector<OperatorId>{x, y, x}));
  EXPECT_EQ(hff.evaluate(std::vector<FactId>{}), 3);
  // With c already true, the single x provides both effects.
  EXPECT_EQ(*hff.relaxedPlan(std::vector<FactId>{c}), std::vector<OperatorId>{x});
  MaxHeuristic hmax(t, CostType::kUnit);
  EXPECT_EQ(hmax.evaluate(std::vector<FactId>{}), 3);
}

// Leaving operators out of the relaxation (the hybrid planner drops actions the geometry found
// impossible in a state): the relaxed plan goes around them, a goal reachable only through them
// is a dead end, and an empty exclusion brings every operator back.
TEST(Heuristics, ExcludedOperatorsAreLeftOutUntilCleared) {
  Chain x;
  FFHeuristic hff(x.t, CostType::kNormal);
  AdditiveHeuristic hadd(x.t, CostType::kNormal);
  EXPECT_EQ(hff.evaluate(x.init()), 6);  // {o1, o2, o4}
  const std::array out{x.o4};
  hff.setExcludedOperators(out);
  hadd.setExcludedOperators(out);
  // d now only through o3 (cost 4): {o1, o2, o3} = 9; h_add = 5 + 4.
  EXPECT_EQ(hff.evaluate(x.init()), 9);
  EXPECT_EQ(*hff.relaxedPlan(x.init()), (std::vector<OperatorId>{x.o1, x.o2, x.o3}));
  EXPECT_EQ(hadd.evaluate(x.init()), 9);
  // Without o2 nothing reaches c.
  const std::array both{x.o4, x.o2};
  hff.setExcludedOperators(both);
  EXPECT_EQ(hff.evaluate(x.init()), kInfiniteCost);
  EXPECT_FALSE(hff.relaxedPlan(x.init()).has_value());
  hff.setExcludedOperators({});
  EXPECT_EQ(hff.evaluate(x.init()), 6);
  EXPECT_EQ(*hff.relaxedPlan(x.init()), (std::vector<OperatorId>{x.o1, x.o2, x.o4}));
  const std::array bad{OperatorId(99)};
  EXPECT_THROW(hff.setExcludedOperators(bad), std::invalid_argument);
}

// Two operators with the same effect and preconditions share one unary operator: excluding one
// keeps the other (at its own cost) in the relaxation; excluding both removes it.
TEST(Heuristics, ExcludingOneOfTwoDuplicateOperatorsKeepsTheOther) {
  Task t;
  const FactId a = t.addFact(info("a")), g = t.addFact(info("g"));
  const OperatorId cheap = t.addOperator("cheap", 1, {a}, {{{}, g, true}});
  const OperatorId dear = t.addOperator("dear", 5, {a}, {{{}, g, true}});
  t.setInitial({a});
  t.setGoal({g});
  t.setUsesActionCosts(true);
  FFHeuristic h(t, CostType::kNormal);
  FactSet init(t, t.initialFacts());
  EXPECT_EQ(h.evaluate(init.view()), 1);
  const std::array one{cheap};
  h.setExcludedOperators(one);
  EXPECT_EQ(h.evaluate(init.view()), 5);
  EXPECT_EQ(*h.relaxedPlan(init.view()), std::vector<OperatorId>{dear});
  const std::array two{cheap, dear};
  h.setExcludedOperators(two);
  EXPECT_EQ(h.evaluate(init.view()), kInfiniteCost);
  h.setExcludedOperators({});
  EXPECT_EQ(h.evaluate(init.view()), 1);
  EXPECT_EQ(*h.relaxedPlan(init.view()), std::vector<OperatorId>{cheap});
}

// Extra goals (the hybrid planner asks for what a blocked action needs first): the relaxed plan
// reaches them as well as the task's goal, an unreachable one makes the state a dead end, and an
// empty set brings back the task's goal alone.
TEST(Heuristics, ExtraGoalsAreReachedWithTheTaskGoalUntilCleared) {
  Task t;
  const FactId a = t.addFact(info("a")), g = t.addFact(info("g")), k = t.addFact(info("k")), z = t.addFact(info("z"));
  const OperatorId toG = t.addOperator("to-g", 1, {a}, {{{}, g, true}});
  const OperatorId toK = t.addOperator("to-k", 1, {a}, {{{}, k, true}});
  t.setInitial({a});
  t.setGoal({g});
  FFHeuristic h(t, CostType::kUnit);
  AdditiveHeuristic hadd(t, CostType::kUnit);
  FactSet init(t, t.initialFacts());
  EXPECT_EQ(h.evaluate(init.view()), 1);
  const std::array extra{k, g};  // g is a task goal already: counted once
  h.setExtraGoals(extra);
  hadd.setExtraGoals(extra);
  EXPECT_EQ(h.evaluate(init.view()), 2);
  EXPECT_EQ(hadd.evaluate(init.view()), 2);
  EXPECT_EQ(*h.relaxedPlan(init.view()), (std::vector<OperatorId>{toG, toK}));
  // An extra goal true in the state costs nothing.
  FactSet withK(t, std::vector<FactId>{a, k});
  EXPECT_EQ(h.evaluate(withK.view()), 1);
  const std::array unreachable{z};
  h.setExtraGoals(unreachable);
  EXPECT_EQ(h.evaluate(init.view()), kInfiniteCost);
  h.setExtraGoals({});
  EXPECT_EQ(h.evaluate(init.view()), 1);
  EXPECT_EQ(*h.relaxedPlan(init.view()), std::vector<OperatorId>{toG});
  const std::array bad{FactId(99)};
  EXPECT_THROW(h.setExtraGoals(bad), std::invalid_argument);
}

TEST(Heuristics, LargeCostsUseTheHeapBeyondTheBuckets) {
  Task t;
  const FactId a = t.addFact(info("a")), b = t.addFact(info("b")), c = t.addFact(info("c"));
  t.addOperator("big", 1'000'000, {a}, {{{}, b, true}});
  t.addOperator("small", 3, {b}, {{{}, c, true}});
  t.addOperator("huge", 5'000'000, {a}, {{{}, c, true}});
  t.setInitial({a});
  t.setGoal({c});
  MaxHeuristic hmax(t, CostType::kNormal);
  EXPECT_EQ(hmax.evaluate(t.initialFacts()), 1'000'003);
  FFHeuristic hff(t, CostType::kNormal);
  EXPECT_EQ(hff.evaluate(t.initialFacts()), 1'000'003);
  EXPECT_EQ(hff.evaluate(t.initialFacts()), 1'000'003);  // queue emptied between evaluations
}

TEST(Heuristics, FactoryNames) {
  Chain x;
  EXPECT_EQ(createHeuristic(x.t, "ff", CostType::kUnit)->name(), "ff");
  EXPECT_EQ(createHeuristic(x.t, "add", CostType::kUnit)->name(), "add");
  EXPECT_EQ(createHeuristic(x.t, "max", CostType::kUnit)->name(), "max");
  EXPECT_EQ(createHeuristic(x.t, "goalcount", CostType::kUnit)->name(), "goalcount");
  try {
    createHeuristic(x.t, "lmcut", CostType::kUnit);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "unknown heuristic \"lmcut\" (expected one of: ff, add, max, goalcount)");
  }
}

// ---- random tasks: the Dijkstra exploration against a naive fixpoint, relaxed plans replayed.

Task randomTask(std::mt19937& rng, int nf, int no) { return testing::randomTask(rng, nf, no, {}); }

// Bellman-Ford style fixpoint over (operator, add effect) pairs.
Cost naiveRelaxed(const Task& t, StateView s, CostType type, bool sum) {
  std::vector<Cost> cost(static_cast<std::size_t>(t.numFacts()), kInfiniteCost);
  for (FactId f : s.facts()) cost[f.index()] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int o = 0; o < t.numOperators(); ++o) {
      const OperatorId op(o);
      for (int i = 0; i < t.numEffects(op); ++i) {
        const EffectView e = t.effect(op, i);
        if (!e.isAdd) continue;
        std::vector<FactId> pre(t.preconditions(op).begin(), t.preconditions(op).end());
        pre.insert(pre.end(), e.conditions.begin(), e.conditions.end());
        std::sort(pre.begin(), pre.end());
        pre.erase(std::unique(pre.begin(), pre.end()), pre.end());
        Cost c = adjustedCost(t, op, type);
        bool reachable = true;
        for (FactId p : pre) {
          if (cost[p.index()] == kInfiniteCost)
            reachable = false;
          else
            c = sum ? c + cost[p.index()] : std::max(c, adjustedCost(t, op, type) + cost[p.index()]);
        }
        if (reachable && c < cost[e.fact.index()]) {
          cost[e.fact.index()] = c;
          changed = true;
        }
      }
    }
  }
  std::vector<FactId> goal = t.goal();
  std::sort(goal.begin(), goal.end());
  goal.erase(std::unique(goal.begin(), goal.end()), goal.end());
  Cost h = 0;
  for (FactId g : goal) {
    if (cost[g.index()] == kInfiniteCost) return kInfiniteCost;
    h = sum ? h + cost[g.index()] : std::max(h, cost[g.index()]);
  }
  return h;
}

TEST(Heuristics, RandomTasksMatchNaiveFixpointAndRelaxedPlansWork) {
  std::mt19937 rng(7);
  int finite = 0;
  for (int round = 0; round < 300; ++round) {
    Task t = randomTask(rng, 4 + static_cast<int>(rng() % 12), 1 + static_cast<int>(rng() % 20));
    for (CostType type : {CostType::kUnit, CostType::kNormal}) {
      MaxHeuristic hmax(t, type);
      AdditiveHeuristic hadd(t, type);
      FFHeuristic hff(t, type);
      SuccessorGenerator gen(t);
      for (int q = 0; q < 5; ++q) {
        FactSet s(t);
        for (int f = 0; f < t.numFacts(); ++f)
          if (rng() % 3 == 0) s.insert(FactId(f));
        const Cost vmax = hmax.evaluate(s.view());
        ASSERT_EQ(vmax, naiveRelaxed(t, s.view(), type, false)) << "round " << round;
        ASSERT_EQ(hadd.evaluate(s.view()), naiveRelaxed(t, s.view(), type, true)) << "round " << round;
        std::vector<OperatorId> preferred;
        const Cost vff = hff.evaluate(s.view(), preferred);
        ASSERT_EQ(vff == kInfiniteCost, vmax == kInfiniteCost);
        if (vff == kInfiniteCost) continue;
        ++finite;
        EXPECT_GE(vff, vmax);
        // The relaxed plan, applied in order ignoring deletes, reaches the goal; its cost is h_FF.
        auto plan = hff.relaxedPlan(s.view());
        ASSERT_TRUE(plan);
        FactSet relaxed(t);
        relaxed.assign(s.view());
        Cost cost = 0;
        for (OperatorId op : *plan) {
          ASSERT_TRUE(isApplicable(t, op, relaxed.view()));
          cost += adjustedCost(t, op, type);
          FactSet before(t);
          before.assign(relaxed.view());
          for (int i = 0; i < t.numEffects(op); ++i) {
            const EffectView e = t.effect(op, i);
            if (e.isAdd && before.view().containsAll(e.conditions)) relaxed.insert(e.fact);
          }
        }
        EXPECT_TRUE(relaxed.view().containsAll(t.goal()));
        EXPECT_EQ(cost, vff);
        // Helpful actions are applicable operators of the relaxed plan, and there is one
        // whenever the goal is not yet reached.
        const auto applicable = gen.applicableOperators(s.view());
        for (OperatorId op : preferred) {
          EXPECT_TRUE(std::binary_search(applicable.begin(), applicable.end(), op));
          EXPECT_NE(std::find(plan->begin(), plan->end(), op), plan->end());
        }
        if (!plan->empty()) {
          EXPECT_FALSE(preferred.empty());
        }
      }
    }
  }
  EXPECT_GT(finite, 200);
}

}  // namespace
}  // namespace asymov::task
