#include "task/validator.hpp"

#include <gtest/gtest.h>

#include "pddl/parser.hpp"

namespace asymov::task {
namespace {

const char* kDomain = R"(
(define (domain lights)
  (:requirements :typing :negative-preconditions :conditional-effects :action-costs
                 :universal-preconditions :disjunctive-preconditions)
  (:types room switch)
  (:predicates (at ?r - room) (connected ?a ?b - room) (on ?s - switch) (in ?s - switch ?r - room)
               (lit ?r - room))
  (:functions (total-cost) - number (distance ?a ?b - room) - number)
  (:action move
    :parameters (?from ?to - room)
    :precondition (and (at ?from) (connected ?from ?to))
    :effect (and (not (at ?from)) (at ?to) (increase (total-cost) (distance ?from ?to))))
  (:action press
    :parameters (?s - switch ?r - room)
    :precondition (and (at ?r) (in ?s ?r) (not (on ?s)))
    :effect (and (on ?s) (forall (?x - room) (when (connected ?r ?x) (lit ?x)))
                 (increase (total-cost) 1)))
  (:action leave
    :parameters (?r - room)
    :precondition (forall (?s - switch) (or (not (in ?s ?r)) (on ?s)))
    :effect (not (at ?r))))
)";

const char* kProblem = R"(
(define (problem two-rooms)
  (:domain lights)
  (:objects a b c - room s1 s2 - switch)
  (:init (at a) (connected a b) (connected b a) (connected b c) (in s1 a) (in s2 b)
         (= (distance a b) 5) (= (distance b a) 5) (= (distance b c) 2) (= (total-cost) 0))
  (:goal (and (lit b) (lit c)))
  (:metric minimize (total-cost)))
)";

class ValidatorTest : public ::testing::Test {
 protected:
  pddl::Domain domain = pddl::parseDomain(kDomain, "lights.pddl");
  pddl::Problem problem = pddl::parseProblem(kProblem, "two-rooms.pddl", domain);

  ValidationResult check(const std::string& planText) {
    plan = parsePlan(planText, "plan.txt");
    return validatePlan(domain, problem, plan);
  }
  std::vector<PlanStep> plan;
};

TEST_F(ValidatorTest, ValidPlanWithActionCostsAndConditionalEffects) {
  // press s1 in a lights b (connected a b); move to b costs 5; press s2 in b lights a and c.
  ValidationResult r = check("(press s1 a)\n(move a b)\n(press s2 b)\n");
  EXPECT_TRUE(r.valid) << r.summary(plan);
  EXPECT_EQ(r.cost, 1 + 5 + 1);
  EXPECT_TRUE(r.generalCost);
  EXPECT_EQ(r.summary(plan), "plan valid: 3 steps, cost 7 (general cost)");
}

TEST_F(ValidatorTest, FalsePreconditionNamesStepAndAtom) {
  ValidationResult r = check("(press s1 a)\n(press s2 b)\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failedStep, 2);
  EXPECT_EQ(r.reason, "precondition (at b) is false");
  EXPECT_EQ(r.summary(plan), "plan invalid: step 2 (press s2 b) at plan.txt:2:1: precondition (at b) is false");
}

TEST_F(ValidatorTest, NegativePreconditionThatIsTrue) {
  ValidationResult r = check("(press s1 a)\n(press s1 a)\n");
  EXPECT_EQ(r.failedStep, 2);
  EXPECT_EQ(r.reason, "precondition (on s1) is true but must be false");
}

TEST_F(ValidatorTest, UniversalPreconditionNamesTheFailingValue) {
  ValidationResult r = check("(leave a)\n");
  EXPECT_EQ(r.failedStep, 1);
  EXPECT_EQ(r.reason, "precondition for ?s = s1: none of the alternatives of (or (not (in s1 a)) (on s1)) holds");
}

TEST_F(ValidatorTest, GoalNotReached) {
  ValidationResult r = check("(press s1 a)\n");
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(r.goalFailed);
  EXPECT_EQ(r.failedStep, 0);
  EXPECT_EQ(r.reason, "the goal does not hold at the end: (lit c) is false");
}

TEST_F(ValidatorTest, WrongActionArityObjectAndType) {
  EXPECT_EQ(check("(jump a)\n").reason, "unknown action 'jump'");
  EXPECT_EQ(check("(move a)\n").reason, "action 'move' takes 2 arguments, the plan gives 1");
  EXPECT_EQ(check("(move a zz)\n").reason, "unknown object 'zz'");
  EXPECT_EQ(check("(move a s1)\n").reason, "argument 2 ('s1') is not of type room");
}

TEST_F(ValidatorTest, UnitCostWithoutMetric) {
  problem.minimizeTotalCost = false;
  ValidationResult r = check("(press s1 a)\n(move a b)\n(press s2 b)\n");
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.cost, 3);
  EXPECT_FALSE(r.generalCost);
}

TEST(PlanParser, AcceptsCommentsTimesDurationsAndCase) {
  auto steps =
      parsePlan("; a comment\n\n0.000: (Move A B) [1]\n  (press s1 a) ; trailing\n; cost = 2 (unit cost)\n", "p.txt");
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].action, "move");
  EXPECT_EQ(steps[0].arguments, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(steps[0].where.line, 3);
  EXPECT_EQ(steps[1].where.line, 4);
  EXPECT_EQ(steps[1].where.column, 3);
}

TEST(PlanParser, MalformedLinesNameFileLineAndColumn) {
  auto message = [](const std::string& text) {
    try {
      parsePlan(text, "p.txt");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("(move a b)\n(move a b\n"), "p.txt:2:10: error: missing ')' closing the plan step");
  EXPECT_EQ(message("move a b\n"), "p.txt:1:1: error: expected '(' starting a plan step");
  EXPECT_EQ(message("(move (a) b)\n"), "p.txt:1:7: error: unexpected '(' in a plan step");
  EXPECT_EQ(message("(move a b) extra\n"), "p.txt:1:12: error: unexpected text after the plan step");
}

TEST(PlanParser, MissingFile) {
  try {
    parsePlanFile("/nonexistent/plan.txt");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/plan.txt: error: cannot open plan file");
  }
}

}  // namespace
}  // namespace asymov::task
