#include "hybrid/action_kinds.hpp"

#include <gtest/gtest.h>

#include "pddl/parser.hpp"
#include "task/grounder.hpp"

namespace asymov::hybrid {
namespace {

// The paper's fixed predicates, with generic goto / pick / place and a purely symbolic action.
const std::string kDomainHead = R"(
(define (domain movers)
  (:requirements :strips :typing)
  (:types robot position road - object  obj - robot)
  (:constants transit transfer - road)
  (:predicates (compose ?r ?o ?c - robot) (belongs-to ?p - position ?r - robot ?t - road)
               (path ?a ?b - position) (connection ?a ?b - position) (on ?r - robot ?p - position)
               (have-key ?r - robot) (key-at ?p - position))
  (:action goto
    :parameters (?r - robot ?a ?b - position ?t - road)
    :precondition (and (on ?r ?a) (belongs-to ?a ?r ?t) (belongs-to ?b ?r ?t) (path ?a ?b))
    :effect (and (not (on ?r ?a)) (on ?r ?b)))
  (:action pick
    :parameters (?r ?o ?c - robot ?pr ?po ?pc - position)
    :precondition (and (compose ?r ?o ?c) (on ?r ?pr) (on ?o ?po) (connection ?pr ?pc))
    :effect (and (not (on ?r ?pr)) (not (on ?o ?po)) (on ?c ?pc)))
  (:action place
    :parameters (?r ?o ?c - robot ?pr ?po ?pc - position)
    :precondition (and (compose ?r ?o ?c) (on ?c ?pc) (connection ?pc ?pr))
    :effect (and (not (on ?c ?pc)) (on ?r ?pr) (on ?o ?po)))
  (:action get-key
    :parameters (?r - robot ?p - position)
    :precondition (and (on ?r ?p) (key-at ?p))
    :effect (have-key ?r)))
)";

const std::string kProblem = R"(
(define (problem p) (:domain movers)
  (:objects r1 r1-with-box - robot box - obj a b grasp carry box-start box-goal - position)
  (:init (compose r1 box r1-with-box)
         (belongs-to a r1 transit) (belongs-to b r1 transit) (belongs-to grasp r1 transit)
         (belongs-to carry r1-with-box transfer)
         (path a grasp) (path grasp b) (path b grasp) (path carry carry)
         (connection grasp carry) (connection carry grasp)
         (on r1 a) (on box box-start) (key-at b))
  (:goal (and (on box box-goal) (have-key r1))))
)";

struct Fixture {
  pddl::Domain domain;
  pddl::Problem problem;
  task::GroundingResult grounded;
  Fixture(const std::string& domainText, const std::string& problemText)
      : domain(pddl::parseDomain(domainText, "movers.pddl")),
        problem(pddl::parseProblem(problemText, "p.pddl", domain)),
        grounded(task::ground(domain, problem)) {}
  std::vector<ActionGeometry> classify() {
    return classifyActions(grounded.task, domain, compositionsOf(problem, grounded.task));
  }
  int object(const std::string& name) const {
    const auto& names = grounded.task.objectNames();
    return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
  }
  const ActionGeometry& find(const std::vector<ActionGeometry>& kinds, const std::string& op) const {
    for (int o = 0; o < grounded.task.numOperators(); ++o)
      if (grounded.task.operatorName(task::OperatorId(o)) == op) return kinds[static_cast<std::size_t>(o)];
    throw std::runtime_error("no operator " + op);
  }
};

TEST(ActionKinds, DerivesMotionCompositionDecompositionAndSymbolicFromOnEffects) {
  Fixture f(kDomainHead, kProblem);
  const auto kinds = f.classify();
  ASSERT_EQ(kinds.size(), static_cast<std::size_t>(f.grounded.task.numOperators()));

  const auto& go = f.find(kinds, "(goto r1 a grasp transit)");
  EXPECT_EQ(go.kind, ActionKind::kMotion);
  EXPECT_EQ(go.entity, f.object("r1"));
  EXPECT_EQ(go.from, f.object("a"));
  EXPECT_EQ(go.to, f.object("grasp"));

  const auto& pick = f.find(kinds, "(pick r1 box r1-with-box grasp box-start carry)");
  EXPECT_EQ(pick.kind, ActionKind::kComposition);
  EXPECT_EQ(pick.robot, f.object("r1"));
  EXPECT_EQ(pick.object, f.object("box"));
  EXPECT_EQ(pick.composed, f.object("r1-with-box"));
  EXPECT_EQ(pick.robotPosition, f.object("grasp"));
  EXPECT_EQ(pick.objectPosition, f.object("box-start"));
  EXPECT_EQ(pick.composedPosition, f.object("carry"));

  const auto& place = f.find(kinds, "(place r1 box r1-with-box grasp box-goal carry)");
  EXPECT_EQ(place.kind, ActionKind::kDecomposition);
  EXPECT_EQ(place.objectPosition, f.object("box-goal"));
  EXPECT_EQ(place.robotPosition, f.object("grasp"));
  EXPECT_EQ(place.composedPosition, f.object("carry"));

  EXPECT_EQ(f.find(kinds, "(get-key r1 b)").kind, ActionKind::kSymbolic);
}

std::string errorOf(const std::string& extraAction) {
  std::string domain = kDomainHead;
  domain.insert(domain.rfind(')'), extraAction);
  try {
    Fixture(domain, kProblem).classify();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ActionKinds, TwoEntitiesMovingAtOnceIsAnInputErrorNamingTheAction) {
  const std::string message = errorOf(R"(
  (:action swap
    :parameters (?r ?o - robot ?a ?b - position)
    :precondition (and (on ?r ?a) (on ?o ?b))
    :effect (and (not (on ?r ?a)) (not (on ?o ?b)) (on ?r ?b) (on ?o ?a))))");
  EXPECT_NE(message.find("movers.pddl:25:12: error: action (swap "), std::string::npos) << message;
  EXPECT_NE(message.find("deletes 2 and adds 2 `on` facts"), std::string::npos) << message;
}

TEST(ActionKinds, UndeclaredCompositionIsAnInputError) {
  const std::string message = errorOf(R"(
  (:action swallow
    :parameters (?r ?o - robot ?a ?b ?p - position)
    :precondition (and (on ?r ?a) (on ?o ?b) (belongs-to ?p ?r transit))
    :effect (and (not (on ?r ?a)) (not (on ?o ?b)) (on ?o ?p))))");
  EXPECT_NE(message.find("joins or splits box but the problem has no matching (compose robot object box) fact"),
            std::string::npos)
      << message;
}

TEST(ActionKinds, MotionChangingTheEntityIsAnInputError) {
  const std::string message = errorOf(R"(
  (:action jump
    :parameters (?r ?o - robot ?a ?b - position)
    :precondition (and (on ?r ?a) (belongs-to ?b ?o transit))
    :effect (and (not (on ?r ?a)) (on ?o ?b))))");
  EXPECT_NE(message.find("deletes an `on` fact of one entity and adds one of another"), std::string::npos) << message;
}

}  // namespace
}  // namespace asymov::hybrid
