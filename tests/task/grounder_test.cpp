// Tests of grounding (task/grounder.hpp) on small hand-built domains: every normalisation, the
// relaxed reachability, complement facts, costs, and the semantics of the resulting Task checked
// by simulating it.
#include "task/grounder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <deque>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "ast_builder.hpp"
#include "grounded_task.hpp"
#include "pddl/parser.hpp"
#include "task/search.hpp"
#include "task/validator.hpp"

namespace asymov::task {
namespace {

using namespace asymov::test;
using namespace asymov::task::test;

// ---- a small rooms domain used by several tests

DomainBuilder rooms() {
  return DomainBuilder("rooms")
      .type("room")
      .type("ball")
      .predicate("connected", {"?a - room", "?b - room"})
      .predicate("at-robby", {"?r - room"})
      .predicate("at", {"?b - ball", "?r - room"})
      .predicate("carry", {"?b - ball"})
      .predicate("free")
      .action("move", {"?from - room", "?to - room"},
              and_({atom("at-robby", {"?from"}), atom("connected", {"?from", "?to"})}),
              all({add("at-robby", {"?to"}), del("at-robby", {"?from"})}))
      .action("pick", {"?b - ball", "?r - room"},
              and_({atom("at", {"?b", "?r"}), atom("at-robby", {"?r"}), atom("free")}),
              all({add("carry", {"?b"}), del("at", {"?b", "?r"}), del("free")}))
      .action("drop", {"?b - ball", "?r - room"}, and_({atom("carry", {"?b"}), atom("at-robby", {"?r"})}),
              all({add("at", {"?b", "?r"}), add("free"), del("carry", {"?b"})}));
}

ProblemBuilder roomsProblem() {
  return ProblemBuilder("rooms1")
      .objects({"ra - room", "rb - room", "rc - room", "b1 - ball", "b2 - ball"})
      .init("connected", {"ra", "rb"})
      .init("connected", {"rb", "ra"})
      .init("at-robby", {"ra"})
      .init("free")
      .init("at", {"b1", "ra"})
      .init("at", {"b2", "ra"});
}

TEST(Grounder, StripsTaskWithStaticFactsCompiledAway) {
  auto d = rooms().build();
  auto p = roomsProblem().goal(and_({atom("at", {"b1", "rb"}), atom("at", {"b2", "rb"})})).build();
  GroundingResult r = ground(d, p);
  const Task& t = r.task;
  EXPECT_TRUE(r.goalReachable);
  // No fact of the static predicate; rc is unreachable, so nothing mentions it.
  for (int f = 0; f < t.numFacts(); ++f) {
    EXPECT_EQ(t.factName(FactId(f)).find("connected"), std::string::npos);
    EXPECT_EQ(t.factName(FactId(f)).find("rc"), std::string::npos);
  }
  // at-robby x2, at x4, carry x2, free.
  EXPECT_EQ(t.numFacts(), 9);
  // move x2, pick x4, drop x4.
  EXPECT_EQ(t.numOperators(), 10);
  EXPECT_EQ(r.groundedOperators, 10);
  EXPECT_EQ(r.staticAtoms, 2);
  EXPECT_EQ(r.reachableAtoms, 11);
  ASSERT_EQ(operatorsNamed(t, "(move ra rb)").size(), 1u);
  const OperatorId move = operatorsNamed(t, "(move ra rb)").front();
  EXPECT_EQ(preconditions(t, move), (std::set<std::string>{"(at-robby ra)"}));
  EXPECT_EQ(effects(t, move), (std::set<std::string>{"+(at-robby rb)", "-(at-robby ra)"}));
  EXPECT_EQ(t.operatorCost(move), 1);
  EXPECT_FALSE(t.usesActionCosts());
  EXPECT_EQ(t.schemaNames()[static_cast<std::size_t>(t.operatorSchema(move))], "move");
  std::vector<std::string> args;
  for (std::int32_t o : t.operatorArguments(move)) args.push_back(t.objectNames()[static_cast<std::size_t>(o)]);
  EXPECT_EQ(args, (std::vector<std::string>{"ra", "rb"}));
  // Fact information.
  const Task::FactInfo& info = t.fact(FactId(factIndex(t, "(at b2 rb)")));
  EXPECT_EQ(t.predicateNames()[static_cast<std::size_t>(info.predicate)], "at");
  ASSERT_EQ(info.arguments.size(), 2u);
  EXPECT_EQ(t.objectNames()[static_cast<std::size_t>(info.arguments[0])], "b2");
  EXPECT_FALSE(info.negated);
  EXPECT_EQ(initNames(t), (std::set<std::string>{"(at-robby ra)", "(free)", "(at b1 ra)", "(at b2 ra)"}));
  EXPECT_EQ(goalNames(t), (std::set<std::string>{"(at b1 rb)", "(at b2 rb)"}));
  State s = run(t, {"(pick b1 ra)", "(move ra rb)", "(drop b1 rb)", "(move rb ra)", "(pick b2 ra)", "(move ra rb)",
                    "(drop b2 rb)"});
  EXPECT_TRUE(holds(s, t.goal()));
}

TEST(Grounder, UnreachableGoalIsReported) {
  auto d = rooms().build();
  auto p = roomsProblem().goal(and_({atom("at", {"b1", "rb"}), atom("at-robby", {"rc"})})).build();
  GroundingResult r = ground(d, p);
  EXPECT_FALSE(r.goalReachable);
  EXPECT_EQ(r.unreachableGoals, (std::vector<std::string>{"(at-robby rc)"}));
  // The goal still names both atoms, so that a search on the task fails as well.
  EXPECT_EQ(goalNames(r.task), (std::set<std::string>{"(at b1 rb)", "(at-robby rc)"}));
}

TEST(Grounder, StaticFalseGoalIsUnreachable) {
  auto d = rooms().build();
  auto p = roomsProblem().goal(atom("connected", {"ra", "rc"})).build();
  GroundingResult r = ground(d, p);
  EXPECT_FALSE(r.goalReachable);
  EXPECT_EQ(r.unreachableGoals, (std::vector<std::string>{"(connected ra rc)"}));
}

TEST(Grounder, UnreachableOperatorsArePruned) {
  auto d = rooms().predicate("key").predicate("opened").action("open", {}, atom("key"), add("opened")).build();
  auto p = roomsProblem().goal(atom("carry", {"b1"})).build();
  GroundingResult r = ground(d, p);
  EXPECT_TRUE(r.goalReachable);
  EXPECT_TRUE(operatorsNamed(r.task, "(open)").empty());
  EXPECT_FALSE(hasFact(r.task, "(opened)"));
  EXPECT_FALSE(hasFact(r.task, "(key)"));
  // Nothing joins rc (no connection), nor picks there.
  EXPECT_TRUE(operatorsNamed(r.task, "(pick b1 rc)").empty());
}

TEST(Grounder, OperatorsWithoutEffectDropped) {
  auto d = DomainBuilder("d")
               .predicate("p", {"?x"})
               .predicate("q", {"?x"})
               .action("noop", {"?x"}, atom("p", {"?x"}), add("p", {"?x"}))
               .action("keep", {"?x"}, atom("p", {"?x"}), all({del("p", {"?x"}), add("p", {"?x"})}))
               .action("go", {"?x"}, atom("p", {"?x"}), add("q", {"?x"}))
               .build();
  auto p = ProblemBuilder("p").objects({"a"}).init("p", {"a"}).goal(atom("q", {"a"})).build();
  GroundingResult r = ground(d, p);
  EXPECT_TRUE(operatorsNamed(r.task, "(noop a)").empty());
  EXPECT_TRUE(operatorsNamed(r.task, "(keep a)").empty());  // add wins over delete: no change
  EXPECT_EQ(operatorsNamed(r.task, "(go a)").size(), 1u);
  // (p a) is never deleted by a remaining operator: it is constant and disappears.
  EXPECT_FALSE(hasFact(r.task, "(p a)"));
  EXPECT_TRUE(preconditions(r.task, operatorsNamed(r.task, "(go a)").front()).empty());
}

TEST(Grounder, UniversalPreconditionExpandedOverTypedObjects) {
  auto d = DomainBuilder("d")
               .type("ball")
               .type("heavy - ball")
               .type("room")
               .predicate("at", {"?b - ball", "?r - room"})
               .predicate("done", {"?r - room"})
               .predicate("reset")
               .action("finish", {"?r - room"}, forall({"?b - ball"}, atom("at", {"?b", "?r"})), add("done", {"?r"}))
               .action("spread", {"?b - ball", "?r - room"}, atom("reset"), add("at", {"?b", "?r"}))
               .build();
  auto p = ProblemBuilder("p")
               .objects({"b1 - ball", "b2 - heavy", "r1 - room", "x"})
               .init("reset")
               .goal(atom("done", {"r1"}))
               .build();
  GroundingResult r = ground(d, p);
  const auto ops = operatorsNamed(r.task, "(finish r1)");
  ASSERT_EQ(ops.size(), 1u);
  EXPECT_EQ(preconditions(r.task, ops.front()), (std::set<std::string>{"(at b1 r1)", "(at b2 r1)"}));
}

TEST(Grounder, UniversalImplicationDecidedByStaticFacts) {
  // As in the assembly domain: every resource the whole requires must be committed.
  auto d = DomainBuilder("d")
               .type("res")
               .type("part")
               .predicate("requires", {"?w - part", "?r - res"})
               .predicate("committed", {"?r - res", "?w - part"})
               .predicate("built", {"?w - part"})
               .action("commit", {"?r - res", "?w - part"}, and_({}), add("committed", {"?r", "?w"}))
               .action("build", {"?w - part"},
                       forall({"?r - res"}, imply(atom("requires", {"?w", "?r"}), atom("committed", {"?r", "?w"}))),
                       add("built", {"?w"}))
               .build();
  auto p = ProblemBuilder("p")
               .objects({"r1 - res", "r2 - res", "r3 - res", "w - part", "v - part"})
               .init("requires", {"w", "r1"})
               .init("requires", {"w", "r3"})
               .goal(and_({atom("built", {"w"}), atom("built", {"v"})}))
               .build();
  GroundingResult r = ground(d, p);
  EXPECT_EQ(preconditions(r.task, operatorsNamed(r.task, "(build w)").front()),
            (std::set<std::string>{"(committed r1 w)", "(committed r3 w)"}));
  EXPECT_TRUE(preconditions(r.task, operatorsNamed(r.task, "(build v)").front()).empty());
}

TEST(Grounder, ExistentialPreconditionBecomesHiddenParameter) {
  auto d =
      DomainBuilder("d")
          .type("key")
          .type("door")
          .predicate("has", {"?k - key"})
          .predicate("fits", {"?k - key", "?d - door"})
          .predicate("open", {"?d - door"})
          .action("unlock", {"?d - door"},
                  exists({"?k - key"}, and_({atom("has", {"?k"}), atom("fits", {"?k", "?d"})})), add("open", {"?d"}))
          .build();
  auto p = ProblemBuilder("p")
               .objects({"k1 - key", "k2 - key", "k3 - key", "d1 - door", "d2 - door"})
               .init("has", {"k1"})
               .init("has", {"k2"})
               .init("fits", {"k1", "d1"})
               .init("fits", {"k2", "d1"})
               .init("fits", {"k3", "d2"})
               .goal(atom("open", {"d1"}))
               .build();
  GroundingResult r = ground(d, p);
  EXPECT_TRUE(r.goalReachable);
  // (has k) is constant here (never deleted), so both witnesses give the same operator.
  const auto ops = operatorsNamed(r.task, "(unlock d1)");
  ASSERT_EQ(ops.size(), 1u);
  EXPECT_EQ(r.task.operatorArguments(ops.front()).size(), 1u);
  EXPECT_TRUE(operatorsNamed(r.task, "(unlock d2)").empty());  // k3 is not held
}

TEST(Grounder, ExistentialWitnessesGiveOperatorsOfTheSameName) {
  auto d = DomainBuilder("d")
               .type("key")
               .type("door")
               .predicate("has", {"?k - key"})
               .predicate("fits", {"?k - key", "?d - door"})
               .predicate("open", {"?d - door"})
               .action("unlock", {"?d - door"},
                       exists({"?k - key"}, and_({atom("has", {"?k"}), atom("fits", {"?k", "?d"})})),
                       all({add("open", {"?d"})}))
               .action("lose", {"?k - key"}, atom("has", {"?k"}), del("has", {"?k"}))
               .build();
  auto p = ProblemBuilder("p")
               .objects({"k1 - key", "k2 - key", "d1 - door"})
               .init("has", {"k1"})
               .init("has", {"k2"})
               .init("fits", {"k1", "d1"})
               .init("fits", {"k2", "d1"})
               .goal(atom("open", {"d1"}))
               .build();
  GroundingResult r = ground(d, p);
  const auto ops = operatorsNamed(r.task, "(unlock d1)");
  ASSERT_EQ(ops.size(), 2u);
  std::set<std::set<std::string>> pres;
  for (OperatorId o : ops) {
    pres.insert(preconditions(r.task, o));
    EXPECT_EQ(r.task.operatorArguments(o).size(), 1u);
  }
  EXPECT_EQ(pres, (std::set<std::set<std::string>>{{"(has k1)"}, {"(has k2)"}}));
}

TEST(Grounder, DisjunctivePreconditionSplitsAndIdenticalSplitsMerge) {
  auto d = DomainBuilder("d")
               .predicate("p", {"?x"})
               .predicate("q", {"?x"})
               .predicate("r", {"?x"})
               .predicate("s", {"?x"})
               .predicate("u", {"?x"})
               .action("either", {"?x"}, or_({atom("p", {"?x"}), atom("q", {"?x"})}), add("r", {"?x"}))
               .action("twice", {"?x"}, or_({atom("p", {"?x"}), atom("p", {"?x"})}), add("s", {"?x"}))
               .action("use", {"?x"}, atom("r", {"?x"}), all({del("p", {"?x"}), del("q", {"?x"}), add("u", {"?x"})}))
               .build();
  auto p = ProblemBuilder("p")
               .objects({"a", "b"})
               .init("p", {"a"})
               .init("q", {"a"})
               .init("q", {"b"})
               .goal(atom("r", {"b"}))
               .build();
  GroundingResult r = ground(d, p);
  const auto ea = operatorsNamed(r.task, "(either a)");
  ASSERT_EQ(ea.size(), 2u);
  std::set<std::set<std::string>> pres;
  for (OperatorId o : ea) pres.insert(preconditions(r.task, o));
  EXPECT_EQ(pres, (std::set<std::set<std::string>>{{"(p a)"}, {"(q a)"}}));
  EXPECT_EQ(operatorsNamed(r.task, "(either b)").size(), 1u);  // (p b) is unreachable
  EXPECT_EQ(operatorsNamed(r.task, "(twice a)").size(), 1u);
}

TEST(Grounder, DisjunctionUnderUniversalQuantifierExpandedPerInstance) {
  auto d = DomainBuilder("d")
               .type("t")
               .predicate("p", {"?x"})
               .predicate("q", {"?x"})
               .predicate("g")
               .predicate("mark", {"?x"})
               .action("check", {}, forall({"?x - t"}, or_({atom("p", {"?x"}), atom("q", {"?x"})})), add("g"))
               .action("setp", {"?x - t"}, and_({}), add("p", {"?x"}))
               .action("setq", {"?x - t"}, and_({}), add("q", {"?x"}))
               .build();
  auto p = ProblemBuilder("p").objects({"a - t", "b - t"}).goal(atom("g")).build();
  GroundingResult r = ground(d, p);
  // (p a | q a) & (p b | q b): four conjunctions.
  EXPECT_EQ(operatorsNamed(r.task, "(check)").size(), 4u);
}

TEST(Grounder, ConditionalEffectsWithQuantifierAndDisjunctiveCondition) {
  auto d = DomainBuilder("d")
               .type("t")
               .predicate("p", {"?x"})
               .predicate("q", {"?x"})
               .predicate("r", {"?x"})
               .predicate("s")
               .predicate("go")
               .action("act", {}, atom("go"),
                       all({forallEffect({"?y - t"}, when(atom("p", {"?y"}), add("q", {"?y"}))),
                            when(or_({atom("p", {"a"}), atom("r", {"a"})}), add("s"))}))
               .action("mk", {"?x - t"}, atom("go"), all({add("p", {"?x"}), add("r", {"?x"})}))
               .action("stop", {}, atom("s"), del("go"))
               .build();
  auto p = ProblemBuilder("p").objects({"a - t", "b - t"}).init("go").goal(atom("q", {"b"})).build();
  GroundingResult r = ground(d, p);
  const auto ops = operatorsNamed(r.task, "(act)");
  ASSERT_EQ(ops.size(), 1u);
  EXPECT_EQ(effects(r.task, ops.front()),
            (std::set<std::string>{"+(q a) if (p a)", "+(q b) if (p b)", "+(s) if (p a)", "+(s) if (r a)"}));
}

TEST(Grounder, ConditionalEffectWithUnreachableConditionDropped) {
  auto d = DomainBuilder("d")
               .predicate("p")
               .predicate("q")
               .predicate("never")
               .predicate("x")
               .action("act", {}, atom("p"), all({add("q"), when(atom("never"), add("x"))}))
               .build();
  auto p = ProblemBuilder("p").init("p").goal(atom("q")).build();
  GroundingResult r = ground(d, p);
  const auto ops = operatorsNamed(r.task, "(act)");
  ASSERT_EQ(ops.size(), 1u);
  EXPECT_EQ(effects(r.task, ops.front()), (std::set<std::string>{"+(q)"}));
  EXPECT_FALSE(hasFact(r.task, "(x)"));
}

TEST(Grounder, NegativePreconditionsBecomeComplementFacts) {
  auto d = DomainBuilder("d")
               .predicate("on", {"?x"})
               .action("set", {"?x"}, not_(atom("on", {"?x"})), add("on", {"?x"}))
               .action("unset", {"?x"}, atom("on", {"?x"}), del("on", {"?x"}))
               .build();
  auto p = ProblemBuilder("p")
               .objects({"a", "b"})
               .init("on", {"a"})
               .goal(and_({atom("on", {"b"}), not_(atom("on", {"a"}))}))
               .build();
  GroundingResult r = ground(d, p);
  const Task& t = r.task;
  EXPECT_EQ(t.numFacts(), 4);
  EXPECT_TRUE(hasFact(t, "(not (on a))"));
  EXPECT_TRUE(hasFact(t, "(not (on b))"));
  const Task::FactInfo& info = t.fact(FactId(factIndex(t, "(not (on a))")));
  EXPECT_TRUE(info.negated);
  EXPECT_EQ(t.predicateNames()[static_cast<std::size_t>(info.predicate)], "on");
  EXPECT_EQ(initNames(t), (std::set<std::string>{"(on a)", "(not (on b))"}));
  EXPECT_EQ(goalNames(t), (std::set<std::string>{"(on b)", "(not (on a))"}));
  const OperatorId set = operatorsNamed(t, "(set b)").front();
  EXPECT_EQ(preconditions(t, set), (std::set<std::string>{"(not (on b))"}));
  EXPECT_EQ(effects(t, set), (std::set<std::string>{"+(on b)", "-(not (on b))"}));
  const OperatorId unset = operatorsNamed(t, "(unset a)").front();
  EXPECT_EQ(effects(t, unset), (std::set<std::string>{"-(on a)", "+(not (on a))"}));
  EXPECT_TRUE(holds(run(t, {"(set b)", "(unset a)"}), t.goal()));
  EXPECT_GT(checkComplementsInvariant(t, 100), 3);
}

TEST(Grounder, NegationOfNeverTrueAtomIsDropped) {
  auto d = DomainBuilder("d")
               .predicate("broken")
               .predicate("p")
               .predicate("q")
               .action("fix", {}, atom("q"), add("broken"))
               .action("go", {}, not_(atom("broken")), add("p"))
               .build();
  auto p = ProblemBuilder("p").goal(atom("p")).build();
  GroundingResult r = ground(d, p);
  // (broken) is never reached: (not (broken)) always holds, no complement fact is needed.
  EXPECT_EQ(r.task.numFacts(), 1);
  EXPECT_TRUE(preconditions(r.task, operatorsNamed(r.task, "(go)").front()).empty());
}

TEST(Grounder, NegativePreconditionsPruneInTheRelaxedExploration) {
  // A robot on a line c0-c1-c2-c3 cannot enter the occupied cell c2, so nothing beyond it is
  // reachable, although every (at c) is reachable when negative preconditions are ignored.
  auto d =
      DomainBuilder("line")
          .predicate("at", {"?c"})
          .predicate("occupied", {"?c"})
          .predicate("adj", {"?a", "?b"})
          .action("move", {"?from", "?to"},
                  and_({atom("at", {"?from"}), atom("adj", {"?from", "?to"}), not_(atom("occupied", {"?to"}))}),
                  all({add("at", {"?to"}), add("occupied", {"?to"}), del("at", {"?from"}), del("occupied", {"?from"})}))
          .build();
  auto p = ProblemBuilder("p")
               .objects({"c0", "c1", "c2", "c3"})
               .init("adj", {"c0", "c1"})
               .init("adj", {"c1", "c0"})
               .init("adj", {"c1", "c2"})
               .init("adj", {"c2", "c1"})
               .init("adj", {"c2", "c3"})
               .init("adj", {"c3", "c2"})
               .init("at", {"c0"})
               .init("occupied", {"c0"})
               .init("occupied", {"c2"})
               .goal(atom("at", {"c1"}))
               .build();
  GroundingResult r = ground(d, p);
  std::set<std::string> ops;
  for (int o = 0; o < r.task.numOperators(); ++o) ops.insert(r.task.operatorName(OperatorId(o)));
  EXPECT_EQ(ops, (std::set<std::string>{"(move c0 c1)", "(move c1 c0)"}));
  EXPECT_FALSE(hasFact(r.task, "(at c3)"));
  EXPECT_FALSE(hasFact(r.task, "(occupied c2)"));  // never changes: compiled away
  const auto unreachable = ground(d, ProblemBuilder("q")
                                         .objects({"c0", "c1", "c2", "c3"})
                                         .init("adj", {"c0", "c1"})
                                         .init("adj", {"c1", "c2"})
                                         .init("adj", {"c2", "c3"})
                                         .init("at", {"c0"})
                                         .init("occupied", {"c0"})
                                         .init("occupied", {"c2"})
                                         .goal(atom("at", {"c3"}))
                                         .build());
  EXPECT_FALSE(unreachable.goalReachable);
}

TEST(Grounder, ComplementStaysInStepWithConditionalAddAndDelete) {
  // (not p) must follow p even when one operator deletes p and adds it under a condition.
  auto d = DomainBuilder("d")
               .predicate("p")
               .predicate("c")
               .predicate("g")
               .action("toggle", {}, and_({}), all({del("p"), when(atom("c"), add("p"))}))
               .action("flip", {}, and_({}), all({when(atom("c"), del("c")), when(not_(atom("c")), add("c"))}))
               .action("win", {}, not_(atom("p")), add("g"))
               .build();
  auto p = ProblemBuilder("p").init("p").init("c").goal(atom("g")).build();
  GroundingResult r = ground(d, p);
  const Task& t = r.task;
  EXPECT_TRUE(r.goalReachable);
  const OperatorId toggle = operatorsNamed(t, "(toggle)").front();
  EXPECT_EQ(effects(t, toggle),
            (std::set<std::string>{"-(p)", "+(p) if (c)", "-(not (p)) if (c)", "+(not (p)) if (not (c))"}));
  EXPECT_GT(checkComplementsInvariant(t, 100), 2);
  EXPECT_TRUE(holds(run(t, {"(flip)", "(toggle)", "(win)"}), t.goal()));
}

TEST(Grounder, EqualityDecidedAtGrounding) {
  auto d = DomainBuilder("d")
               .predicate("at", {"?x"})
               .action("move", {"?x", "?y"}, and_({atom("at", {"?x"}), not_(eq("?x", "?y"))}),
                       all({add("at", {"?y"}), del("at", {"?x"})}))
               .action("stay", {"?x", "?y"}, and_({atom("at", {"?x"}), eq("?x", "?y")}), del("at", {"?y"}))
               .build();
  auto p = ProblemBuilder("p").objects({"a", "b", "c"}).init("at", {"a"}).goal(atom("at", {"c"})).build();
  GroundingResult r = ground(d, p);
  EXPECT_EQ(operatorsNamed(r.task, "(move a a)").size(), 0u);
  EXPECT_EQ(operatorsNamed(r.task, "(move a b)").size(), 1u);
  EXPECT_EQ(operatorsNamed(r.task, "(move b c)").size(), 1u);
  EXPECT_EQ(r.task.numOperators(), 6 + 3);  // move: 3 x 2; stay: (stay x x) for 3 places
  EXPECT_EQ(operatorsNamed(r.task, "(stay a b)").size(), 0u);
  EXPECT_EQ(operatorsNamed(r.task, "(stay b b)").size(), 1u);
}

TEST(Grounder, NegativeStaticLiteralDecidedAtGrounding) {
  auto d = DomainBuilder("d")
               .predicate("blocked", {"?x"})
               .predicate("visited", {"?x"})
               .action("visit", {"?x"}, not_(atom("blocked", {"?x"})), add("visited", {"?x"}))
               .build();
  auto p = ProblemBuilder("p").objects({"a", "b", "c"}).init("blocked", {"b"}).goal(atom("visited", {"a"})).build();
  GroundingResult r = ground(d, p);
  EXPECT_EQ(r.task.numOperators(), 2);
  EXPECT_TRUE(operatorsNamed(r.task, "(visit b)").empty());
  for (int f = 0; f < r.task.numFacts(); ++f) EXPECT_FALSE(r.task.fact(FactId(f)).negated);
}

TEST(Grounder, DisjunctiveGoalUsesInternalOperators) {
  auto d = DomainBuilder("d")
               .predicate("p", {"?x"})
               .predicate("q", {"?x"})
               .action("mkp", {"?x"}, and_({}), add("p", {"?x"}))
               .action("mkq", {"?x"}, and_({}), add("q", {"?x"}))
               .build();
  auto p = ProblemBuilder("p")
               .objects({"a", "b"})
               .goal(or_({atom("p", {"a"}), and_({atom("q", {"a"}), atom("q", {"b"})})}))
               .build();
  GroundingResult r = ground(d, p);
  const Task& t = r.task;
  EXPECT_TRUE(r.goalReachable);
  ASSERT_EQ(t.goal().size(), 1u);
  const FactId g = t.goal().front();
  EXPECT_EQ(t.fact(g).predicate, -1);
  int internal = 0;
  std::set<std::set<std::string>> pres;
  for (int o = 0; o < t.numOperators(); ++o) {
    if (!t.isInternal(OperatorId(o))) continue;
    ++internal;
    EXPECT_EQ(t.operatorSchema(OperatorId(o)), -1);
    EXPECT_EQ(t.operatorCost(OperatorId(o)), 0);
    pres.insert(preconditions(t, OperatorId(o)));
    EXPECT_EQ(effects(t, OperatorId(o)), (std::set<std::string>{"+" + t.factName(g)}));
  }
  EXPECT_EQ(internal, 2);
  EXPECT_EQ(pres, (std::set<std::set<std::string>>{{"(p a)"}, {"(q a)", "(q b)"}}));
  std::string reachBoth;
  for (int o = 0; o < t.numOperators(); ++o)
    if (t.isInternal(OperatorId(o)) && preconditions(t, OperatorId(o)).size() == 2)
      reachBoth = t.operatorName(OperatorId(o));
  EXPECT_TRUE(holds(run(t, {"(mkq a)", "(mkq b)", reachBoth}), t.goal()));
}

TEST(Grounder, DisjunctiveGoalWithOnlyOnePossibleDisjunctIsPlain) {
  auto d = DomainBuilder("d")
               .predicate("p", {"?x"})
               .predicate("q", {"?x"})
               .action("mkp", {"?x"}, and_({}), add("p", {"?x"}))
               .build();
  auto p = ProblemBuilder("p").objects({"a"}).goal(or_({atom("p", {"a"}), atom("q", {"a"})})).build();
  GroundingResult r = ground(d, p);
  EXPECT_TRUE(r.goalReachable);
  EXPECT_EQ(goalNames(r.task), (std::set<std::string>{"(p a)"}));
  for (int o = 0; o < r.task.numOperators(); ++o) EXPECT_FALSE(r.task.isInternal(OperatorId(o)));
}

TEST(Grounder, UniversalGoalExpandsToConjunction) {
  auto d = DomainBuilder("d")
               .type("t")
               .predicate("served", {"?x - t"})
               .action("serve", {"?x - t"}, and_({}), add("served", {"?x"}))
               .build();
  auto p =
      ProblemBuilder("p").objects({"a - t", "b - t", "c"}).goal(forall({"?x - t"}, atom("served", {"?x"}))).build();
  GroundingResult r = ground(d, p);
  EXPECT_TRUE(r.goalReachable);
  EXPECT_EQ(goalNames(r.task), (std::set<std::string>{"(served a)", "(served b)"}));
}

TEST(Grounder, UnreachableDisjunctiveGoalListsEveryDisjunct) {
  auto d = DomainBuilder("d")
               .predicate("p", {"?x"})
               .predicate("q", {"?x"})
               .action("mkp", {"?x"}, atom("q", {"?x"}), add("p", {"?x"}))
               .build();
  auto p = ProblemBuilder("p").objects({"a", "b"}).goal(or_({atom("p", {"a"}), atom("q", {"b"})})).build();
  GroundingResult r = ground(d, p);
  EXPECT_FALSE(r.goalReachable);
  EXPECT_EQ(std::set<std::string>(r.unreachableGoals.begin(), r.unreachableGoals.end()),
            (std::set<std::string>{"(p a)", "(q b)"}));
}

DomainBuilder costDomain() {
  return DomainBuilder("d")
      .predicate("at", {"?x"})
      .function("total-cost")
      .function("dist", {"?x", "?y"})
      .action("go", {"?x", "?y"}, atom("at", {"?x"}),
              all({add("at", {"?y"}), del("at", {"?x"}), increaseBy("dist", {"?x", "?y"}), increase(1)}));
}

TEST(Grounder, CostsFromNumbersAndFunctionValues) {
  auto d = costDomain().build();
  auto p = ProblemBuilder("p")
               .objects({"a", "b"})
               .init("at", {"a"})
               .value("total-cost", {}, 0)
               .value("dist", {"a", "b"}, 5)
               .value("dist", {"b", "a"}, 0)
               .value("dist", {"a", "a"}, 2)
               .value("dist", {"b", "b"}, 2)
               .goal(atom("at", {"b"}))
               .minimizeCost()
               .build();
  GroundingResult r = ground(d, p);
  EXPECT_TRUE(r.task.usesActionCosts());
  EXPECT_EQ(r.task.operatorCost(operatorsNamed(r.task, "(go a b)").front()), 6);
  EXPECT_EQ(r.task.operatorCost(operatorsNamed(r.task, "(go b a)").front()), 1);
}

TEST(Grounder, WithoutMetricEveryOperatorCostsOne) {
  auto d = costDomain().build();
  auto p = ProblemBuilder("p").objects({"a", "b"}).init("at", {"a"}).goal(atom("at", {"b"})).build();
  GroundingResult r = ground(d, p);  // no function values needed either
  EXPECT_FALSE(r.task.usesActionCosts());
  for (int o = 0; o < r.task.numOperators(); ++o) EXPECT_EQ(r.task.operatorCost(OperatorId(o)), 1);
}

TEST(Grounder, MissingOrBadFunctionValueIsAnInputError) {
  auto d = costDomain().build();
  auto missing = ProblemBuilder("p")
                     .objects({"a", "b"})
                     .init("at", {"a"})
                     .value("dist", {"a", "b"}, 5)
                     .goal(atom("at", {"b"}))
                     .minimizeCost()
                     .build();
  try {
    ground(d, missing);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_FALSE(e.unsupported());
    EXPECT_EQ(e.where().file, "p.pddl");
    EXPECT_NE(e.message().find("(dist "), std::string::npos) << e.message();
  }
  auto negative = ProblemBuilder("p")
                      .objects({"a"})
                      .init("at", {"a"})
                      .value("dist", {"a", "a"}, -3)
                      .goal(atom("at", {"a"}))
                      .minimizeCost()
                      .build();
  auto d2 = DomainBuilder("d")
                .predicate("at", {"?x"})
                .predicate("moved")
                .function("total-cost")
                .function("dist", {"?x", "?y"})
                .action("go", {"?x"}, atom("at", {"?x"}), all({add("moved"), increaseBy("dist", {"?x", "?x"})}))
                .build();
  EXPECT_THROW(ground(d2, negative), InputError);
  auto fractional = ProblemBuilder("p")
                        .objects({"a"})
                        .init("at", {"a"})
                        .value("dist", {"a", "a"}, 0.5)
                        .goal(atom("at", {"a"}))
                        .minimizeCost()
                        .build();
  EXPECT_THROW(ground(d2, fractional), InputError);
}

TEST(Grounder, TooLargeDisjunctiveNormalFormIsUnsupported) {
  auto d = DomainBuilder("d")
               .predicate("p", {"?x"})
               .predicate("q", {"?x"})
               .predicate("g")
               .action("check", {}, forall({"?x"}, or_({atom("p", {"?x"}), atom("q", {"?x"})})), add("g"))
               .action("mk", {"?x"}, and_({}), all({add("p", {"?x"}), add("q", {"?x"})}))
               .build();
  auto pb = ProblemBuilder("p");
  for (int i = 0; i < 20; ++i) pb.object("o" + std::to_string(i));
  auto p = pb.goal(atom("g")).build();
  try {
    ground(d, p);
    FAIL() << "expected an unsupported-feature error";
  } catch (const InputError& e) {
    EXPECT_TRUE(e.unsupported());
  }
}

TEST(Grounder, MiconicLikeDomainKeepsComplementsConsistent) {
  // Conditional effects, negative conditions, universal and existential preconditions together.
  auto d =
      DomainBuilder("lift")
          .type("passenger")
          .type("floor")
          .predicate("origin", {"?p - passenger", "?f - floor"})
          .predicate("destin", {"?p - passenger", "?f - floor"})
          .predicate("vip", {"?p - passenger"})
          .predicate("boarded", {"?p - passenger"})
          .predicate("served", {"?p - passenger"})
          .predicate("lift-at", {"?f - floor"})
          .predicate("above", {"?a - floor", "?b - floor"})
          .action(
              "stop", {"?f - floor"},
              and_({atom("lift-at", {"?f"}),
                    or_({forall({"?p - passenger"}, imply(atom("vip", {"?p"}), atom("served", {"?p"}))),
                         exists({"?p - passenger"},
                                and_({atom("vip", {"?p"}),
                                      or_({atom("origin", {"?p", "?f"}), atom("destin", {"?p", "?f"})})}))})}),
              all({forallEffect({"?p - passenger"}, when(and_({atom("boarded", {"?p"}), atom("destin", {"?p", "?f"})}),
                                                         all({del("boarded", {"?p"}), add("served", {"?p"})}))),
                   forallEffect({"?p - passenger"},
                                when(and_({atom("origin", {"?p", "?f"}), not_(atom("served", {"?p"}))}),
                                     add("boarded", {"?p"})))}))
          .action("up", {"?a - floor", "?b - floor"}, and_({atom("lift-at", {"?a"}), atom("above", {"?a", "?b"})}),
                  all({add("lift-at", {"?b"}), del("lift-at", {"?a"})}))
          .action("down", {"?a - floor", "?b - floor"}, and_({atom("lift-at", {"?a"}), atom("above", {"?b", "?a"})}),
                  all({add("lift-at", {"?b"}), del("lift-at", {"?a"})}))
          .build();
  auto p = ProblemBuilder("p")
               .objects({"p0 - passenger", "p1 - passenger", "f0 - floor", "f1 - floor", "f2 - floor"})
               .init("above", {"f0", "f1"})
               .init("above", {"f0", "f2"})
               .init("above", {"f1", "f2"})
               .init("origin", {"p0", "f1"})
               .init("destin", {"p0", "f2"})
               .init("origin", {"p1", "f2"})
               .init("destin", {"p1", "f0"})
               .init("vip", {"p1"})
               .init("lift-at", {"f0"})
               .goal(forall({"?p - passenger"}, atom("served", {"?p"})))
               .build();
  GroundingResult r = ground(d, p);
  const Task& t = r.task;
  EXPECT_TRUE(r.goalReachable);
  EXPECT_TRUE(hasFact(t, "(not (served p0))"));
  EXPECT_GT(checkComplementsInvariant(t, 5000), 10);
  // p1 is a vip: stopping at f1 is only allowed once p1 is served.
  State s = run(t, {"(up f0 f2)", "(stop f2)", "(down f2 f0)", "(stop f0)", "(up f0 f1)", "(stop f1)", "(up f1 f2)",
                    "(stop f2)"});
  EXPECT_TRUE(holds(s, t.goal()));
  for (OperatorId o : operatorsNamed(t, "(stop f1)"))
    EXPECT_TRUE(preconditions(t, o).count("(served p1)")) << "stop f1 without p1 served";
}

// ---- the semi-naive join against a naive fixpoint

// Random graphs: "extend" joins two fluent edges (a self-join) with a static relation, "loop"
// needs a repeated variable, "anchor" a constant. Nothing is ever deleted, so the facts of the
// task are exactly the reachable atoms that are not initially true, and an operator is kept
// exactly when its add effect is one of them and not its own precondition.
TEST(Grounder, JoinsMatchANaiveFixpointOnRandomGraphs) {
  auto d = DomainBuilder("graphs")
               .constant("n0")
               .predicate("edge", {"?x", "?y"})
               .predicate("ok", {"?x", "?y"})
               .predicate("mark", {"?x"})
               .action("extend", {"?x", "?y", "?z"},
                       and_({atom("edge", {"?x", "?y"}), atom("edge", {"?y", "?z"}), atom("ok", {"?x", "?z"})}),
                       add("edge", {"?x", "?z"}))
               .action("loop", {"?x"}, atom("edge", {"?x", "?x"}), add("mark", {"?x"}))
               .action("anchor", {"?x"}, and_({atom("edge", {"?x", "n0"}), not_(eq("?x", "n0"))}), add("mark", {"?x"}))
               .build();
  std::uint64_t seed = 12345;
  auto next = [&] {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<int>((seed >> 33) % 1000);
  };
  std::size_t derivedTotal = 0;
  for (int round = 0; round < 20; ++round) {
    const int n = 3 + round % 5;
    std::vector<std::string> nodes;
    for (int i = 0; i < n; ++i) nodes.push_back("n" + std::to_string(i));
    ProblemBuilder pb("g" + std::to_string(round));
    for (int i = 1; i < n; ++i) pb.object(nodes[static_cast<std::size_t>(i)]);
    std::set<std::pair<int, int>> edges, ok;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (next() < 250) edges.insert({i, j});
        if (next() < 600) ok.insert({i, j});
      }
    for (auto [i, j] : edges) pb.init("edge", {nodes[static_cast<std::size_t>(i)], nodes[static_cast<std::size_t>(j)]});
    for (auto [i, j] : ok) pb.init("ok", {nodes[static_cast<std::size_t>(i)], nodes[static_cast<std::size_t>(j)]});
    GroundingResult r = ground(d, pb.goal(and_({})).build());

    // Naive fixpoint.
    std::set<std::pair<int, int>> reachedEdges = edges;
    std::set<int> marks;
    for (bool changed = true; changed;) {
      changed = false;
      for (int x = 0; x < n; ++x)
        for (int y = 0; y < n; ++y)
          for (int z = 0; z < n; ++z)
            if (reachedEdges.count({x, y}) && reachedEdges.count({y, z}) && ok.count({x, z}))
              changed |= reachedEdges.insert({x, z}).second;
      for (int x = 0; x < n; ++x)
        if (reachedEdges.count({x, x}) || (x != 0 && reachedEdges.count({x, 0}))) changed |= marks.insert(x).second;
    }
    auto name = [&](int i) { return nodes[static_cast<std::size_t>(i)]; };
    std::set<std::string> expectedFacts, expectedOps;
    for (auto [x, z] : reachedEdges)
      if (!edges.count({x, z})) expectedFacts.insert("(edge " + name(x) + " " + name(z) + ")");
    for (int x : marks) expectedFacts.insert("(mark " + name(x) + ")");
    for (int x = 0; x < n; ++x)
      for (int y = 0; y < n; ++y)
        for (int z = 0; z < n; ++z)
          if (reachedEdges.count({x, y}) && reachedEdges.count({y, z}) && ok.count({x, z}) && !edges.count({x, z}) &&
              y != x && y != z)
            expectedOps.insert("(extend " + name(x) + " " + name(y) + " " + name(z) + ")");
    for (int x = 0; x < n; ++x) {
      if (reachedEdges.count({x, x})) expectedOps.insert("(loop " + name(x) + ")");
      if (x != 0 && reachedEdges.count({x, 0})) expectedOps.insert("(anchor " + name(x) + ")");
    }
    std::set<std::string> facts, ops;
    for (int f = 0; f < r.task.numFacts(); ++f) facts.insert(r.task.factName(FactId(f)));
    for (int o = 0; o < r.task.numOperators(); ++o) ops.insert(r.task.operatorName(OperatorId(o)));
    EXPECT_EQ(facts, expectedFacts) << "round " << round;
    EXPECT_EQ(ops, expectedOps) << "round " << round;
    EXPECT_EQ(r.task.numOperators(), static_cast<int>(expectedOps.size())) << "duplicates";
    derivedTotal += expectedFacts.size();
  }
  EXPECT_GT(derivedTotal, 40u);  // the rounds do derive something
}

}  // namespace
}  // namespace asymov::task
