#include "task/state_registry.hpp"

#include <gtest/gtest.h>

namespace asymov::task {
namespace {

Task::FactInfo info(std::string name) {
  Task::FactInfo i;
  i.name = std::move(name);
  return i;
}

TEST(StateRegistry, FactWordsCoverEveryFact) {
  Task t;
  EXPECT_EQ(factWords(t), 1);
  for (int i = 0; i < 64; ++i) t.addFact(info("f" + std::to_string(i)));
  EXPECT_EQ(factWords(t), 1);
  t.addFact(info("f64"));
  EXPECT_EQ(factWords(t), 2);
}

TEST(StateRegistry, FactSetAndViewRoundTrip) {
  Task t;
  for (int i = 0; i < 130; ++i) t.addFact(info("f" + std::to_string(i)));
  std::vector<FactId> facts{FactId(0), FactId(63), FactId(64), FactId(129)};
  FactSet s(t, facts);
  EXPECT_TRUE(s.contains(FactId(63)));
  EXPECT_FALSE(s.contains(FactId(1)));
  EXPECT_EQ(s.view().facts(), facts);
  s.erase(FactId(63));
  EXPECT_FALSE(s.contains(FactId(63)));
  EXPECT_THROW(s.assign(std::vector<FactId>{FactId(200)}), std::invalid_argument);
}

TEST(StateRegistry, DuplicatesGetTheSameDenseId) {
  Task t;
  for (int i = 0; i < 70; ++i) t.addFact(info("f" + std::to_string(i)));
  t.setInitial({FactId(1), FactId(65)});
  StateRegistry r(t);
  const StateId s0 = r.initialState();
  EXPECT_EQ(s0.value(), 0);
  EXPECT_EQ(r.initialState(), s0);
  FactSet a(t, std::vector<FactId>{FactId(1), FactId(65)});
  auto [id, isNew] = r.insert(a.view());
  EXPECT_EQ(id, s0);
  EXPECT_FALSE(isNew);
  FactSet b(t, std::vector<FactId>{FactId(2)});
  auto [id2, isNew2] = r.insert(b.view());
  EXPECT_TRUE(isNew2);
  EXPECT_EQ(id2.value(), 1);
  EXPECT_EQ(r.size(), 2u);
  EXPECT_EQ(r.lookup(id2).facts(), std::vector<FactId>{FactId(2)});
  EXPECT_THROW(r.lookup(StateId(7)), std::out_of_range);
}

TEST(StateRegistry, ManyStatesStayDistinctAndViewsStayValid) {
  Task t;
  for (int i = 0; i < 200; ++i) t.addFact(info("f" + std::to_string(i)));
  StateRegistry r(t);
  FactSet s(t);
  std::vector<StateView> views;
  // 40000 distinct states over several segments; early views must survive later inserts.
  for (int i = 0; i < 40000; ++i) {
    s.clear();
    for (int b = 0; b < 16; ++b)
      if ((i >> b) & 1) s.insert(FactId(b * 12));
    s.insert(FactId(199));
    auto [id, isNew] = r.insert(s.view());
    ASSERT_TRUE(isNew);
    ASSERT_EQ(id.value(), i);
    if (i % 5000 == 0) views.push_back(r.lookup(id));
  }
  for (std::size_t k = 0; k < views.size(); ++k) {
    const int i = static_cast<int>(k) * 5000;
    for (int b = 0; b < 16; ++b) EXPECT_EQ(views[k].contains(FactId(b * 12)), ((i >> b) & 1) != 0);
  }
  for (int i = 0; i < 40000; i += 777) {
    s.clear();
    for (int b = 0; b < 16; ++b)
      if ((i >> b) & 1) s.insert(FactId(b * 12));
    s.insert(FactId(199));
    auto [id, isNew] = r.insert(s.view());
    EXPECT_FALSE(isNew);
    EXPECT_EQ(id.value(), i);
  }
  EXPECT_EQ(r.size(), 40000u);
  EXPECT_GT(r.memoryBytes(), 40000u * 32u);
}

TEST(StateRegistry, ApplyEvaluatesConditionsInTheOldStateThenDeletesThenAdds) {
  Task t;
  const FactId p = t.addFact(info("p")), q = t.addFact(info("q")), r = t.addFact(info("r")), w = t.addFact(info("w"));
  // Deletes p and q, adds q back (add wins), adds r when p held before, adds w when r held before.
  const OperatorId op =
      t.addOperator("op", 1, {p}, {{{}, p, false}, {{}, q, false}, {{}, q, true}, {{p}, r, true}, {{r}, w, true}});
  t.setInitial({p, q});
  StateRegistry reg(t);
  const StateId s1 = reg.successor(reg.initialState(), op).first;
  EXPECT_EQ(reg.lookup(s1).facts(), (std::vector<FactId>{q, r}));
  EXPECT_TRUE(isApplicable(t, op, reg.lookup(reg.initialState())));
  EXPECT_FALSE(isApplicable(t, op, reg.lookup(s1)));
}

TEST(StateRegistry, GoalTest) {
  Task t;
  const FactId a = t.addFact(info("a")), b = t.addFact(info("b"));
  t.setInitial({a});
  t.setGoal({a, b});
  StateRegistry reg(t);
  EXPECT_FALSE(reg.isGoal(reg.initialState()));
  FactSet both(t, std::vector<FactId>{a, b});
  EXPECT_TRUE(reg.isGoal(reg.insert(both.view()).first));
}

TEST(StateRegistry, PerStateInfoGrowsWithDefaults) {
  PerStateInfo<int> info(-1);
  EXPECT_EQ(info.get(StateId(5)), -1);
  info[StateId(5)] = 3;
  EXPECT_EQ(info.get(StateId(5)), 3);
  EXPECT_EQ(info.get(StateId(4)), -1);
  EXPECT_EQ(info[StateId(1000)], -1);
}

}  // namespace
}  // namespace asymov::task
