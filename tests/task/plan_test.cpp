#include "task/plan.hpp"

#include <gtest/gtest.h>

namespace asymov::task {
namespace {

Task::FactInfo info(std::string name) {
  Task::FactInfo i;
  i.name = std::move(name);
  return i;
}

struct Fixture {
  Task t;
  FactId atA, atB, holding;
  OperatorId move, pick, reach;
  Fixture(bool actionCosts) {
    atA = t.addFact(info("(at a)"));
    atB = t.addFact(info("(at b)"));
    holding = t.addFact(info("(holding ball1)"));
    move = t.addOperator("(move a b)", actionCosts ? 5 : 1, {atA}, {{{}, atA, false}, {{}, atB, true}}, 0, {0, 1});
    pick = t.addOperator("pick ball1 b", actionCosts ? 2 : 1, {atB}, {{{}, holding, true}}, 1, {2, 1});
    reach = t.addOperator("(reach-goal)", 0, {holding}, {}, -1);
    t.setInitial({atA});
    t.setGoal({holding});
    t.setUsesActionCosts(actionCosts);
  }
};

TEST(Plan, FormatUnitCostSkipsInternalOperators) {
  Fixture f(false);
  EXPECT_EQ(formatPlan(f.t, {f.move, f.pick, f.reach}), "(move a b)\n(pick ball1 b)\n; cost = 2 (unit cost)\n");
}

TEST(Plan, FormatGeneralCost) {
  Fixture f(true);
  EXPECT_EQ(formatPlan(f.t, {f.move, f.pick}), "(move a b)\n(pick ball1 b)\n; cost = 7 (general cost)\n");
}

TEST(Plan, FormatEmptyPlan) {
  Fixture f(false);
  EXPECT_EQ(formatPlan(f.t, {}), "; cost = 0 (unit cost)\n");
}

TEST(Plan, CheckReplaysThePlan) {
  Fixture f(true);
  EXPECT_EQ(planCost(f.t, std::vector<OperatorId>{f.move, f.pick}), 7);
  PlanCheck ok = checkPlan(f.t, std::vector<OperatorId>{f.move, f.pick});
  EXPECT_TRUE(ok.valid);
  EXPECT_EQ(ok.message, "");
  PlanCheck wrongOrder = checkPlan(f.t, std::vector<OperatorId>{f.pick, f.move});
  EXPECT_FALSE(wrongOrder.valid);
  EXPECT_EQ(wrongOrder.failedStep, 0);
  EXPECT_EQ(wrongOrder.message, "step 1 (pick ball1 b): precondition (at b) is false");
  PlanCheck short_ = checkPlan(f.t, std::vector<OperatorId>{f.move});
  EXPECT_FALSE(short_.valid);
  EXPECT_EQ(short_.failedStep, -1);
  EXPECT_EQ(short_.message, "goal (holding ball1) is false at the end of the plan");
  EXPECT_FALSE(checkPlan(f.t, std::vector<OperatorId>{OperatorId(17)}).valid);
}

}  // namespace
}  // namespace asymov::task
