#include "task/successor_generator.hpp"

#include <gtest/gtest.h>

#include <random>

namespace asymov::task {
namespace {

Task::FactInfo info(std::string name) {
  Task::FactInfo i;
  i.name = std::move(name);
  return i;
}

std::vector<OperatorId> naiveApplicable(const Task& t, StateView s) {
  std::vector<OperatorId> out;
  for (int o = 0; o < t.numOperators(); ++o)
    if (isApplicable(t, OperatorId(o), s)) out.emplace_back(o);
  return out;
}

TEST(SuccessorGenerator, HandMadeTask) {
  Task t;
  const FactId a = t.addFact(info("a")), b = t.addFact(info("b")), c = t.addFact(info("c"));
  const OperatorId none = t.addOperator("none", 1, {}, {{{}, a, true}});
  const OperatorId onlyA = t.addOperator("a", 1, {a}, {{{}, b, true}});
  const OperatorId ab = t.addOperator("ab", 1, {b, a, a}, {{{}, c, true}});
  const OperatorId abc = t.addOperator("abc", 1, {a, b, c}, {{{}, c, false}});
  const OperatorId onlyC = t.addOperator("c", 1, {c}, {{{}, a, false}});
  SuccessorGenerator g(t);
  auto query = [&](std::vector<FactId> facts) { return g.applicableOperators(FactSet(t, facts).view()); };
  EXPECT_EQ(query({}), (std::vector<OperatorId>{none}));
  EXPECT_EQ(query({a}), (std::vector<OperatorId>{none, onlyA}));
  EXPECT_EQ(query({a, b}), (std::vector<OperatorId>{none, onlyA, ab}));
  EXPECT_EQ(query({a, b, c}), (std::vector<OperatorId>{none, onlyA, ab, abc, onlyC}));
  EXPECT_EQ(query({b, c}), (std::vector<OperatorId>{none, onlyC}));
  // Appends to what is already there.
  std::vector<OperatorId> out{OperatorId(99)};
  g.applicableOperators(FactSet(t, std::vector<FactId>{c}).view(), out);
  EXPECT_EQ(out, (std::vector<OperatorId>{OperatorId(99), none, onlyC}));
}

TEST(SuccessorGenerator, EmptyTask) {
  Task t;
  SuccessorGenerator g(t);
  EXPECT_TRUE(g.applicableOperators(FactSet(t).view()).empty());
}

TEST(SuccessorGenerator, AgreesWithNaiveLoopOnRandomTasks) {
  std::mt19937 rng(42);
  for (int round = 0; round < 30; ++round) {
    Task t;
    const int nf = 5 + static_cast<int>(rng() % 80);
    for (int i = 0; i < nf; ++i) t.addFact(info("f" + std::to_string(i)));
    const int no = 1 + static_cast<int>(rng() % 300);
    for (int o = 0; o < no; ++o) {
      std::vector<FactId> pre;
      const int np = static_cast<int>(rng() % 5);
      for (int k = 0; k < np; ++k) pre.emplace_back(static_cast<int>(rng() % static_cast<unsigned>(nf)));
      t.addOperator("o" + std::to_string(o), 1, pre, {{{}, FactId(0), true}});
    }
    SuccessorGenerator g(t);
    for (int q = 0; q < 50; ++q) {
      FactSet s(t);
      for (int f = 0; f < nf; ++f)
        if (rng() % 3 != 0) s.insert(FactId(f));
      ASSERT_EQ(g.applicableOperators(s.view()), naiveApplicable(t, s.view()));
    }
  }
}

}  // namespace
}  // namespace asymov::task
