#include "task/search.hpp"

#include <gtest/gtest.h>

#include "random_task.hpp"

#include <map>
#include <queue>
#include <random>

#include "task/heuristics.hpp"
#include "task/plan.hpp"

namespace asymov::task {
namespace {

Task::FactInfo info(std::string name) {
  Task::FactInfo i;
  i.name = std::move(name);
  return i;
}

// Moving between one-hot locations: op deletes `from`, adds `to`.
OperatorId move(Task& t, const std::string& name, Cost cost, FactId from, FactId to) {
  return t.addOperator(name, cost, {from}, {{{}, from, false}, {{}, to, true}});
}

// s -> g directly for 10, or s -> a -> b -> g for 3. Greedy takes the direct edge.
struct Trap {
  Task t;
  FactId s, a, b, g;
  Trap() {
    s = t.addFact(info("s"));
    a = t.addFact(info("a"));
    b = t.addFact(info("b"));
    g = t.addFact(info("g"));
    move(t, "direct", 10, s, g);
    move(t, "sa", 1, s, a);
    move(t, "ab", 1, a, b);
    move(t, "bg", 1, b, g);
    t.setInitial({s});
    t.setGoal({g});
    t.setUsesActionCosts(true);
  }
};

// A line of n cells, the agent at cell 0, the goal at cell n-1.
Task line(int n) {
  Task t;
  std::vector<FactId> at;
  for (int i = 0; i < n; ++i) at.push_back(t.addFact(info("at" + std::to_string(i))));
  for (int i = 0; i + 1 < n; ++i) {
    move(t, "right" + std::to_string(i), 1, at[i], at[i + 1]);
    move(t, "left" + std::to_string(i), 1, at[i + 1], at[i]);
  }
  t.setInitial({at[0]});
  t.setGoal({at[n - 1]});
  return t;
}

// Relaxed-reachable but unsolvable: `go` deletes a, which `finish` needs together with b.
Task unsolvable() {
  Task t;
  const FactId a = t.addFact(info("a")), b = t.addFact(info("b")), g = t.addFact(info("g"));
  move(t, "go", 1, a, b);
  t.addOperator("finish", 1, {a, b}, {{{}, g, true}});
  t.setInitial({a});
  t.setGoal({g});
  return t;
}

SearchConfig config(std::string search, std::string heuristic, CostType type = CostType::kUnit) {
  SearchConfig c;
  c.search = std::move(search);
  c.heuristic = std::move(heuristic);
  c.costType = type;
  return c;
}

const std::vector<SearchConfig>& allConfigs() {
  static const std::vector<SearchConfig> configs = [] {
    std::vector<SearchConfig> out;
    for (const char* s : {"lazy-gbfs", "eager-gbfs", "ehc", "wastar", "astar"})
      for (const char* h : {"ff", "add", "max", "goalcount"})
        for (CostType type : {CostType::kUnit, CostType::kNormal}) out.push_back(config(s, h, type));
    // The non-default preferred-operator settings.
    for (const char* s : {"lazy-gbfs", "eager-gbfs", "ehc", "wastar"})
      for (const char* h : {"ff", "add"}) {
        SearchConfig c = config(s, h);
        c.preferred = std::string(s) == "wastar";
        out.push_back(c);
      }
    SearchConfig noFallback = config("ehc", "ff", CostType::kNormal);
    noFallback.ehcFallback = false;
    out.push_back(noFallback);
    return out;
  }();
  return configs;
}

// ---- brute force: Dijkstra over explicit states (at most 16 facts), own apply.

std::uint32_t bruteApply(const Task& t, OperatorId op, std::uint32_t s) {
  std::uint32_t del = 0, add = 0;
  for (int i = 0; i < t.numEffects(op); ++i) {
    const EffectView e = t.effect(op, i);
    bool holds = true;
    for (FactId c : e.conditions) holds = holds && ((s >> c.value()) & 1u);
    if (!holds) continue;
    (e.isAdd ? add : del) |= 1u << e.fact.value();
  }
  return (s & ~del) | add;
}

bool bruteHolds(std::span<const FactId> facts, std::uint32_t s) {
  for (FactId f : facts)
    if (!((s >> f.value()) & 1u)) return false;
  return true;
}

// Optimal cost under `type`, or kInfiniteCost.
Cost bruteOptimal(const Task& t, CostType type) {
  std::uint32_t init = 0;
  for (FactId f : t.initialFacts()) init |= 1u << f.value();
  std::map<std::uint32_t, Cost> dist{{init, 0}};
  using Item = std::pair<Cost, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  q.push({0, init});
  while (!q.empty()) {
    auto [d, s] = q.top();
    q.pop();
    if (d > dist[s]) continue;
    if (bruteHolds(t.goal(), s)) return d;
    for (int o = 0; o < t.numOperators(); ++o) {
      const OperatorId op(o);
      if (!bruteHolds(t.preconditions(op), s)) continue;
      const std::uint32_t n = bruteApply(t, op, s);
      const Cost nd = d + adjustedCost(t, op, type);
      auto it = dist.find(n);
      if (it == dist.end() || nd < it->second) {
        dist[n] = nd;
        q.push({nd, n});
      }
    }
  }
  return kInfiniteCost;
}

Cost costOf(const Task& t, const std::vector<OperatorId>& plan, CostType type) {
  Cost c = 0;
  for (OperatorId op : plan) c += adjustedCost(t, op, type);
  return c;
}

Task randomTask(std::mt19937& rng) {
  const int nf = 3 + static_cast<int>(rng() % 8);
  const int no = 2 + static_cast<int>(rng() % 14);
  return testing::randomTask(rng, nf, no,
                             {.conditionalEffect = 4, .deleteEffect = 3, .internalOperator = 8, .initiallyTrue = 3});
}

// ---- tests

TEST(Search, EverySearchFindsAValidPlanOnTheTrap) {
  Trap x;
  for (const SearchConfig& c : allConfigs()) {
    SearchResult r = runSearch(x.t, c, StopCondition::never());
    ASSERT_EQ(r.status, SearchStatus::kSolved) << describe(c);
    EXPECT_TRUE(checkPlan(x.t, r.plan).valid) << describe(c);
    EXPECT_EQ(r.cost, planCost(x.t, r.plan));
    EXPECT_GT(r.statistics.evaluated, 0u);
  }
}

TEST(Search, AStarWithHmaxIsOptimalWhereGreedyIsNot) {
  Trap x;
  SearchResult greedy = runSearch(x.t, config("eager-gbfs", "ff", CostType::kNormal), StopCondition::never());
  ASSERT_EQ(greedy.status, SearchStatus::kSolved);
  EXPECT_EQ(greedy.cost, 10);
  // Lazy without preferred operators takes the first operator (direct); with them, the relaxed
  // plan's first step sa is tried first.
  SearchConfig lazy = config("lazy-gbfs", "ff", CostType::kNormal);
  lazy.preferred = false;
  EXPECT_EQ(runSearch(x.t, lazy, StopCondition::never()).cost, 10);
  lazy.preferred = true;
  EXPECT_EQ(runSearch(x.t, lazy, StopCondition::never()).cost, 3);
  // The goal is generated first with f = 10; A* must expand the cheaper states before it.
  SearchResult astar = runSearch(x.t, config("astar", "max", CostType::kNormal), StopCondition::never());
  ASSERT_EQ(astar.status, SearchStatus::kSolved);
  EXPECT_EQ(astar.cost, 3);
  EXPECT_EQ(astar.plan.size(), 3u);
  // Unit costs: the direct edge is optimal.
  SearchResult unit = runSearch(x.t, config("astar", "max", CostType::kUnit), StopCondition::never());
  EXPECT_EQ(unit.plan.size(), 1u);
  EXPECT_EQ(unit.cost, 10);
}

TEST(Search, ZeroCostOperators) {
  // p <-> q for free, q -> g for 5, p -> g for 7.
  Task t;
  const FactId p = t.addFact(info("p")), q = t.addFact(info("q")), g = t.addFact(info("g"));
  move(t, "pq", 0, p, q);
  move(t, "qp", 0, q, p);
  move(t, "pg", 7, p, g);
  move(t, "qg", 5, q, g);
  t.setInitial({p});
  t.setGoal({g});
  t.setUsesActionCosts(true);
  for (const char* h : {"max", "goalcount", "add", "ff"}) {
    SearchResult r = runSearch(t, config("astar", h, CostType::kNormal), StopCondition::never());
    ASSERT_EQ(r.status, SearchStatus::kSolved) << h;
    if (std::string(h) == "max" || std::string(h) == "goalcount") {
      EXPECT_EQ(r.cost, 5) << h;
    }
    EXPECT_TRUE(checkPlan(t, r.plan).valid);
  }
}

TEST(Search, UnsolvableTasksAreReportedAsExhausted) {
  Task t = unsolvable();
  for (const SearchConfig& c : allConfigs()) {
    SearchResult r = runSearch(t, c, StopCondition::never());
    EXPECT_EQ(r.status, SearchStatus::kUnsolvable) << describe(c);
    EXPECT_EQ(r.reason, "search space exhausted") << describe(c);
    EXPECT_TRUE(r.plan.empty());
  }
}

TEST(Search, RelaxedUnreachableGoalIsADeadEndAtTheStart) {
  Task t;
  const FactId a = t.addFact(info("a")), g = t.addFact(info("g"));
  t.addOperator("noop", 1, {a}, {{{}, a, true}});
  t.setInitial({a});
  t.setGoal({g});
  for (const SearchConfig& c : allConfigs()) {
    SearchResult r = runSearch(t, c, StopCondition::never());
    EXPECT_EQ(r.status, SearchStatus::kUnsolvable) << describe(c);
    if (c.heuristic == "goalcount") {
      EXPECT_EQ(r.reason, "search space exhausted");
    } else {
      EXPECT_NE(r.reason.find("initial state is a dead end"), std::string::npos) << r.reason;
    }
  }
}

TEST(Search, InitialStateAlreadyAGoal) {
  Task t = line(3);
  t.setGoal(t.initialFacts());
  for (const SearchConfig& c : allConfigs()) {
    SearchResult r = runSearch(t, c, StopCondition::never());
    EXPECT_EQ(r.status, SearchStatus::kSolved) << describe(c);
    EXPECT_TRUE(r.plan.empty());
    EXPECT_EQ(formatPlan(t, r.plan), "; cost = 0 (unit cost)\n");
  }
}

TEST(Search, StepLimitYieldsLimitReachedAndTheSearchCanContinue) {
  Task t = line(40);
  for (const char* s : {"lazy-gbfs", "eager-gbfs", "ehc", "astar"}) {
    auto search = createSearch(t, config(s, "goalcount"));
    SearchResult r = search.engine->run(StopCondition::stepLimit(5));
    EXPECT_EQ(r.status, SearchStatus::kLimitReached) << s;
    EXPECT_EQ(r.reason, "step limit") << s;
    EXPECT_EQ(r.statistics.expanded, 5u) << s;
    EXPECT_EQ(search.engine->status(), SearchStatus::kInProgress);
    SearchResult done = search.engine->run(StopCondition::never());
    EXPECT_EQ(done.status, SearchStatus::kSolved) << s;
    EXPECT_EQ(done.plan.size(), 39u) << s;
  }
  SearchResult timed =
      runSearch(line(40), config("astar", "goalcount"), StopCondition::stepLimit(1000) | StopCondition::timeLimit(0));
  EXPECT_EQ(timed.status, SearchStatus::kLimitReached);
  EXPECT_EQ(timed.reason, "time limit");
}

TEST(Search, StepInterleavingGivesTheSameResultsAsRun) {
  Task t1 = line(25);
  Trap trap;
  auto a = createSearch(t1, config("lazy-gbfs", "ff"));
  auto b = createSearch(trap.t, config("astar", "max", CostType::kNormal));
  int steps = 0;
  while (a.engine->status() == SearchStatus::kInProgress || b.engine->status() == SearchStatus::kInProgress) {
    a.engine->step();
    b.engine->step();
    ASSERT_LT(++steps, 10000);
  }
  EXPECT_EQ(a.engine->step(), SearchStatus::kSolved);  // no effect once ended
  EXPECT_EQ(a.engine->plan(), runSearch(t1, config("lazy-gbfs", "ff"), StopCondition::never()).plan);
  EXPECT_EQ(b.engine->plan(),
            runSearch(trap.t, config("astar", "max", CostType::kNormal), StopCondition::never()).plan);
  EXPECT_EQ(b.engine->planCost(), 3);
}

TEST(Search, DeterministicOnRebuiltTasks) {
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 r1(seed), r2(seed);
    Task t1 = randomTask(r1), t2 = randomTask(r2);
    for (const char* s : {"lazy-gbfs", "eager-gbfs", "ehc", "wastar"}) {
      SearchResult a = runSearch(t1, config(s, "ff"), StopCondition::never());
      SearchResult b = runSearch(t2, config(s, "ff"), StopCondition::never());
      EXPECT_EQ(a.status, b.status);
      EXPECT_EQ(a.plan, b.plan);
      EXPECT_EQ(a.statistics.expanded, b.statistics.expanded);
    }
  }
}

TEST(Search, RandomTasksAgreeWithBruteForce) {
  std::mt19937 rng(2024);
  int solvable = 0, unsolvableCount = 0, ehcFailures = 0;
  for (int round = 0; round < 400; ++round) {
    Task t = randomTask(rng);
    const Cost optUnit = bruteOptimal(t, CostType::kUnit);
    const Cost optNormal = bruteOptimal(t, CostType::kNormal);
    ASSERT_EQ(optUnit == kInfiniteCost, optNormal == kInfiniteCost);
    (optUnit == kInfiniteCost ? unsolvableCount : solvable)++;
    for (const SearchConfig& c : allConfigs()) {
      SearchResult r = runSearch(t, c, StopCondition::never());
      const Cost opt = c.costType == CostType::kUnit ? optUnit : optNormal;
      if (opt == kInfiniteCost) {
        // EHC without fallback proves nothing once it has left the initial state.
        if (c.search == "ehc" && !c.ehcFallback && r.status == SearchStatus::kFailed) continue;
        ASSERT_EQ(r.status, SearchStatus::kUnsolvable) << "round " << round << " " << describe(c);
        continue;
      }
      if (c.search == "ehc" && !c.ehcFallback && r.status == SearchStatus::kFailed) {
        ++ehcFailures;
        continue;
      }
      ASSERT_EQ(r.status, SearchStatus::kSolved) << "round " << round << " " << describe(c) << " " << r.reason;
      ASSERT_TRUE(checkPlan(t, r.plan).valid) << "round " << round << " " << describe(c);
      const Cost cost = costOf(t, r.plan, c.costType);
      if (c.heuristic == "max" && c.search == "astar") {
        EXPECT_EQ(cost, opt) << "round " << round;
      }
      if (c.heuristic == "max" && c.search == "wastar") {
        EXPECT_LE(cost, static_cast<Cost>(c.weight * static_cast<double>(opt))) << "round " << round;
      }
    }
    // h_max never overestimates.
    MaxHeuristic hmax(t, CostType::kNormal);
    EXPECT_LE(hmax.evaluate(t.initialFacts()), optNormal);
  }
  EXPECT_GT(solvable, 100);
  EXPECT_GT(unsolvableCount, 30);
  EXPECT_LT(ehcFailures, solvable / 4);
}

// A heuristic given by a table over the one-hot location facts.
class TableHeuristic : public Heuristic {
 public:
  TableHeuristic(const Task& t, std::vector<Cost> values)
      : Heuristic(t, CostType::kNormal), values_(std::move(values)) {}
  std::string name() const override { return "table"; }

 protected:
  Cost compute(StateView state, std::vector<OperatorId>*) override {
    for (int f = 0; f < task_.numFacts(); ++f)
      if (state.contains(FactId(f))) return values_[static_cast<std::size_t>(f)];
    return 0;
  }

 private:
  std::vector<Cost> values_;
};

// S->A (1), S->B (3), A->B (1), B->G (10) with admissible but inconsistent h(A) = 5: A* closes
// B with g = 3 first and must reopen it when A gives g = 2 (optimal 12, not 13).
TEST(Search, AStarReopensClosedStates) {
  Task t;
  const FactId s = t.addFact(info("S")), a = t.addFact(info("A")), b = t.addFact(info("B")), g = t.addFact(info("G"));
  move(t, "sa", 1, s, a);
  move(t, "sb", 3, s, b);
  move(t, "ab", 1, a, b);
  move(t, "bg", 10, b, g);
  t.setInitial({s});
  t.setGoal({g});
  t.setUsesActionCosts(true);
  TableHeuristic h(t, {0, 5, 0, 0});
  auto astar = makeEagerSearch(t, h, EagerSearchOptions::aStar(CostType::kNormal));
  SearchResult r = astar->run(StopCondition::never());
  ASSERT_EQ(r.status, SearchStatus::kSolved);
  EXPECT_EQ(r.cost, 12);
  EXPECT_EQ(r.statistics.reopened, 1u);
  EXPECT_EQ(astar->name(), "astar");
  EagerSearchOptions noReopen = EagerSearchOptions::aStar(CostType::kNormal);
  noReopen.reopenClosed = false;
  EXPECT_EQ(makeEagerSearch(t, h, noReopen)->run(StopCondition::never()).cost, 13);
}

// EHC climbs into a relaxed shortcut that is a dead end in reality.
//   trap: s -> t;  tu: t -> u;  tg needs t and u (never both);  chain s -> m1 -> ... -> m4 -> g.
// h_FF(s) = 3 via the trap, h_FF(t) = 2, and from u the goal is relaxed-unreachable.
struct EhcTrap {
  Task t;
  EhcTrap() {
    const FactId s = t.addFact(info("s")), tt = t.addFact(info("t")), u = t.addFact(info("u")),
                 g = t.addFact(info("g"));
    std::vector<FactId> m;
    for (int i = 1; i <= 4; ++i) m.push_back(t.addFact(info("m" + std::to_string(i))));
    move(t, "trap", 1, s, tt);
    move(t, "tu", 1, tt, u);
    t.addOperator("tg", 1, {tt, u}, {{{}, g, true}});
    move(t, "s-m1", 1, s, m[0]);
    for (int i = 0; i < 3; ++i) move(t, "m" + std::to_string(i + 1) + "-m" + std::to_string(i + 2), 1, m[i], m[i + 1]);
    move(t, "m4-g", 1, m[3], g);
    t.setInitial({s});
    t.setGoal({g});
  }
};

TEST(Search, EnforcedHillClimbingFailsClearlyOrFallsBack) {
  EhcTrap x;
  SearchConfig c = config("ehc", "ff");
  c.ehcFallback = false;
  SearchResult failed = runSearch(x.t, c, StopCondition::never());
  EXPECT_EQ(failed.status, SearchStatus::kFailed);
  EXPECT_EQ(failed.reason,
            "enforced hill-climbing found no state with an estimate below 2 reachable from its current state");
  c.ehcFallback = true;
  SearchResult solved = runSearch(x.t, c, StopCondition::never());
  ASSERT_EQ(solved.status, SearchStatus::kSolved);
  EXPECT_EQ(solved.plan.size(), 5u);
  EXPECT_TRUE(checkPlan(x.t, solved.plan).valid);
  EXPECT_NE(solved.reason.find("greedy best-first fallback"), std::string::npos);
  EXPECT_GT(solved.statistics.expanded, failed.statistics.expanded);
}

TEST(Search, EnforcedHillClimbingOnALine) {
  Task t = line(30);
  SearchResult r = runSearch(t, config("ehc", "ff"), StopCondition::never());
  ASSERT_EQ(r.status, SearchStatus::kSolved);
  EXPECT_EQ(r.plan.size(), 29u);
  EXPECT_EQ(r.statistics.expanded, 29u);
}

TEST(Search, ConfigValidation) {
  auto message = [](const SearchConfig& c) {
    try {
      validateSearchConfig(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("valid");
  };
  EXPECT_EQ(message(SearchConfig{}), "valid");
  EXPECT_EQ(message(config("bfs", "ff")),
            "unknown search \"bfs\" (expected one of: lazy-gbfs, eager-gbfs, ehc, wastar, astar)");
  EXPECT_EQ(message(config("astar", "lmcut")),
            "unknown heuristic \"lmcut\" (expected one of: ff, add, max, goalcount)");
  SearchConfig w = config("wastar", "ff");
  w.weight = 0.5;
  EXPECT_EQ(message(w), "wastar: the weight must be a finite number >= 1, got 0.500000");
  SearchConfig p = config("lazy-gbfs", "max");
  p.preferred = true;
  EXPECT_EQ(message(p), "the max heuristic provides no preferred operators (use ff or add)");
  p = config("astar", "ff");
  p.preferred = true;
  EXPECT_EQ(message(p), "astar does not use preferred operators (they would break optimality)");
  Task t = line(3);
  EXPECT_THROW(createSearch(t, config("astar", "hmax")), std::invalid_argument);
  EXPECT_THROW(parseCostType("one"), std::invalid_argument);
  EXPECT_EQ(parseCostType("normal"), CostType::kNormal);
}

TEST(Search, ConfigDefaultsAndDescriptions) {
  SearchConfig d;
  EXPECT_EQ(describe(d), "lazy-gbfs(ff, unit cost, preferred)");
  EXPECT_TRUE(usesPreferredOperators(d));
  EXPECT_FALSE(usesPreferredOperators(config("lazy-gbfs", "goalcount")));
  EXPECT_FALSE(usesPreferredOperators(config("wastar", "ff")));
  SearchConfig w = config("wastar", "add", CostType::kNormal);
  w.weight = 2;
  EXPECT_EQ(describe(w), "wastar(add, normal cost, weight 2)");
  w.preferred = true;
  EXPECT_EQ(describe(w), "wastar(add, normal cost, weight 2, preferred)");
  EXPECT_EQ(describe(config("ehc", "ff")), "ehc(ff, unit cost, preferred, fallback)");
  SearchConfig off = d;
  off.preferred = false;
  EXPECT_EQ(describe(off), "lazy-gbfs(ff, unit cost)");
  EXPECT_EQ(toString(SearchStatus::kLimitReached), "limit reached");
}

TEST(Search, SearchesRefusePreferredOperatorsWithoutProvider) {
  Task t = line(3);
  GoalCountHeuristic h(t, CostType::kUnit);
  EXPECT_THROW(makeLazyGreedySearch(t, h, LazySearchOptions{}), std::invalid_argument);
  EXPECT_THROW(makeEnforcedHillClimbing(t, h, EnforcedHillClimbingOptions{}), std::invalid_argument);
  EXPECT_THROW(makeEagerSearch(t, h, EagerSearchOptions::weightedAStar(0.5, CostType::kUnit)), std::invalid_argument);
}

}  // namespace
}  // namespace asymov::task
