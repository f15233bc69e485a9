// One test per supported PDDL construct: small inline texts, checking the AST that comes out.
#include "pddl/parser.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace asymov::pddl {
namespace {

using CK = Condition::Kind;
using EK = Effect::Kind;

std::vector<std::string> argNames(const Atom& a) {
  std::vector<std::string> out;
  for (const auto& t : a.arguments) out.push_back(t.name);
  return out;
}

std::vector<std::string> names(const std::vector<TypedName>& list) {
  std::vector<std::string> out;
  for (const auto& t : list) out.push_back(t.name);
  return out;
}

const char* kGripper = R"(
(define (domain gripper-strips)
  (:predicates (room ?r) (ball ?b) (gripper ?g) (at-robby ?r) (at ?b ?r) (free ?g) (carry ?o ?g))
  (:action move
    :parameters (?from ?to)
    :precondition (and (room ?from) (room ?to) (at-robby ?from))
    :effect (and (at-robby ?to) (not (at-robby ?from)))))
)";

TEST(PddlParser, UntypedStripsDomain) {
  Domain d = parseDomain(kGripper, "g.pddl");
  EXPECT_EQ(d.name, "gripper-strips");
  EXPECT_EQ(d.file, "g.pddl");
  EXPECT_EQ(d.requirements, std::vector<std::string>{"strips"});  // none declared means :strips
  EXPECT_TRUE(d.types.empty());
  ASSERT_EQ(d.predicates.size(), 7u);
  EXPECT_EQ(d.predicates[4].name, "at");
  EXPECT_EQ(names(d.predicates[4].parameters), (std::vector<std::string>{"?b", "?r"}));
  EXPECT_TRUE(d.predicates[4].parameters[0].types.empty());
  ASSERT_EQ(d.actions.size(), 1u);
  const ActionDecl& move = d.actions[0];
  EXPECT_EQ(move.name, "move");
  EXPECT_EQ(names(move.parameters), (std::vector<std::string>{"?from", "?to"}));
  ASSERT_EQ(move.precondition.kind, CK::kAnd);
  ASSERT_EQ(move.precondition.children.size(), 3u);
  const Condition& third = move.precondition.children[2];
  EXPECT_EQ(third.kind, CK::kAtom);
  EXPECT_EQ(third.atom.predicate, "at-robby");
  ASSERT_EQ(third.atom.arguments.size(), 1u);
  EXPECT_TRUE(third.atom.arguments[0].isVariable);
  EXPECT_EQ(third.atom.arguments[0].name, "?from");
  ASSERT_EQ(move.effect.kind, EK::kAnd);
  ASSERT_EQ(move.effect.children.size(), 2u);
  EXPECT_EQ(move.effect.children[0].kind, EK::kAdd);
  EXPECT_EQ(move.effect.children[0].atom.predicate, "at-robby");
  EXPECT_EQ(move.effect.children[1].kind, EK::kDelete);
  EXPECT_EQ(argNames(move.effect.children[1].atom), std::vector<std::string>{"?from"});
}

TEST(PddlParser, NodesKeepTheirSourceLocation) {
  Domain d = parseDomain(kGripper, "g.pddl");
  EXPECT_EQ(d.where.str(), "g.pddl:2:1");
  EXPECT_EQ(d.predicates[0].where.str(), "g.pddl:3:17");             // "room"
  EXPECT_EQ(d.actions[0].where.str(), "g.pddl:4:12");                // "move"
  EXPECT_EQ(d.actions[0].parameters[1].where.str(), "g.pddl:5:24");  // "?to"
  const Condition& c = d.actions[0].precondition.children[1];
  EXPECT_EQ(c.where.str(), "g.pddl:6:37");                                // '(' of (room ?to)
  EXPECT_EQ(c.atom.where.str(), "g.pddl:6:38");                           // "room"
  EXPECT_EQ(c.atom.arguments[0].where.str(), "g.pddl:6:43");              // "?to"
  EXPECT_EQ(d.actions[0].effect.children[1].where.str(), "g.pddl:7:33");  // '(' of (not ...)
}

TEST(PddlParser, NamesAreLowerCased) {
  Domain d = parseDomain(R"((DEFINE (Domain MyDomain)
    (:Requirements :STRIPS :Typing)
    (:TYPES Block)
    (:PREDICATES (On ?X - BLOCK ?Y - Block))
    (:ACTION Stack :Parameters (?A - Block ?B - block)
      :PRECONDITION (NOT (ON ?a ?B)) :EFFECT (On ?A ?b))))",
                         "c.pddl");
  EXPECT_EQ(d.name, "mydomain");
  EXPECT_EQ(d.requirements, (std::vector<std::string>{"strips", "typing"}));
  ASSERT_EQ(d.types.size(), 1u);
  EXPECT_EQ(d.types[0].name, "block");
  EXPECT_EQ(d.predicates[0].name, "on");
  EXPECT_EQ(d.predicates[0].parameters[0].name, "?x");
  EXPECT_EQ(d.predicates[0].parameters[0].types, std::vector<std::string>{"block"});
  const ActionDecl* stack = d.findAction("stack");
  ASSERT_NE(stack, nullptr);
  EXPECT_EQ(argNames(stack->precondition.children[0].atom), (std::vector<std::string>{"?a", "?b"}));
  Problem p = parseProblem(
      "(define (PROBLEM P1) (:DOMAIN MYDOMAIN) (:OBJECTS A B - BLOCK) "
      "(:INIT (ON A B)) (:GOAL (On B A)))",
      "c-p.pddl", d);
  EXPECT_EQ(p.name, "p1");
  EXPECT_EQ(p.domainName, "mydomain");
  EXPECT_EQ(argNames(p.init[0]), (std::vector<std::string>{"a", "b"}));
}

TEST(PddlParser, CommentsAreSkipped) {
  Domain d = parseDomain(R"(; a comment before everything
(define (domain c) ; after a token (with a paren in it
  ;; (:action fake :parameters ())
  (:predicates (p);(q)
  ))
;; trailing comment without newline)",
                         "c.pddl");
  ASSERT_EQ(d.predicates.size(), 1u);
  EXPECT_EQ(d.predicates[0].name, "p");
  EXPECT_EQ(d.predicates[0].where.line, 4);
  EXPECT_TRUE(d.actions.empty());
}

const char* kTyped = R"(
(define (domain typed)
  (:requirements :strips :typing)
  (:types vehicle place - object
          truck airplane - vehicle
          city)
  (:predicates (at ?v - vehicle ?p - place) (in-city ?p - place ?c - city))
  (:action drive :parameters (?t - truck ?from ?to - place)
    :precondition (at ?t ?from)
    :effect (and (at ?t ?to) (not (at ?t ?from)))))
)";

TEST(PddlParser, TypeHierarchy) {
  Domain d = parseDomain(kTyped, "t.pddl");
  ASSERT_EQ(d.types.size(), 5u);
  EXPECT_EQ(d.types[0].name, "vehicle");
  EXPECT_EQ(d.types[0].parents, std::vector<std::string>{"object"});  // explicit "- object"
  EXPECT_EQ(d.types[2].name, "truck");
  EXPECT_EQ(d.types[2].parents, std::vector<std::string>{"vehicle"});
  EXPECT_EQ(d.types[4].name, "city");
  EXPECT_EQ(d.types[4].parents, std::vector<std::string>{"object"});  // no parent given
  EXPECT_TRUE(d.isSubtype("truck", "vehicle"));
  EXPECT_FALSE(d.isSubtype("vehicle", "truck"));
  const ActionDecl& drive = d.actions[0];
  EXPECT_EQ(drive.parameters[0].types, std::vector<std::string>{"truck"});
  EXPECT_EQ(drive.parameters[2].types, std::vector<std::string>{"place"});
  EXPECT_EQ(drive.precondition.kind, CK::kAtom);  // a single atom, not wrapped in (and)

  Problem p = parseProblem(R"((define (problem tp) (:domain typed)
      (:objects t1 - truck a1 - airplane paris lyon - place france - city thing)
      (:init (at t1 paris) (at a1 lyon) (in-city paris france))
      (:goal (at t1 lyon))))",
                           "tp.pddl", d);
  ASSERT_EQ(p.objects.size(), 6u);
  EXPECT_EQ(p.objects[1].name, "a1");
  EXPECT_EQ(p.objects[1].types, std::vector<std::string>{"airplane"});
  EXPECT_EQ(p.objects[4].types, std::vector<std::string>{"city"});
  EXPECT_TRUE(p.objects[5].types.empty());  // untyped object is an "object"
  EXPECT_EQ(p.init.size(), 3u);
  EXPECT_EQ(p.goal.kind, CK::kAtom);
  EXPECT_EQ(argNames(p.goal.atom), (std::vector<std::string>{"t1", "lyon"}));
}

TEST(PddlParser, ParentTypesNeedNotBeDeclaredAndTypesMayBeRepeated) {
  // As in IPC storage: "area" first under object, then under surface; "thing" only as a parent.
  Domain d = parseDomain(R"((define (domain s) (:requirements :typing)
      (:types hoist surface area - object
              storearea - area
              area crate - surface
              box - thing)
      (:predicates (p ?x - storearea))))",
                         "s.pddl");
  const TypeDecl* area = nullptr;
  const TypeDecl* thing = nullptr;
  for (const auto& t : d.types) {
    if (t.name == "area") area = &t;
    if (t.name == "thing") thing = &t;
  }
  ASSERT_NE(area, nullptr);
  EXPECT_EQ(area->parents, std::vector<std::string>{"surface"});
  ASSERT_NE(thing, nullptr);
  EXPECT_EQ(thing->parents, std::vector<std::string>{"object"});
  EXPECT_EQ(d.types.size(), 7u);
  EXPECT_TRUE(d.isSubtype("storearea", "surface"));
  EXPECT_TRUE(d.isSubtype("box", "thing"));
}

TEST(PddlParser, EitherTypes) {
  Domain d = parseDomain(R"((define (domain e) (:requirements :typing)
      (:types crate storearea place)
      (:constants depot - place)
      (:predicates (in ?x - (either storearea crate) ?p - place)
                   (any ?x - (either crate object)))
      (:action a :parameters (?c - (either crate storearea))
        :precondition (in ?c depot) :effect (not (in ?c depot)))))",
                         "e.pddl");
  EXPECT_EQ(d.predicates[0].parameters[0].types, (std::vector<std::string>{"storearea", "crate"}));
  EXPECT_TRUE(d.predicates[1].parameters[0].types.empty());  // either with object: anything
  EXPECT_EQ(d.actions[0].parameters[0].types, (std::vector<std::string>{"crate", "storearea"}));
  Problem p = parseProblem(R"((define (problem ep) (:domain e)
      (:objects c1 - crate s1 - storearea)
      (:init (in c1 depot) (in s1 depot)) (:goal (and))))",
                           "ep.pddl", d);
  EXPECT_EQ(p.init.size(), 2u);
}

TEST(PddlParser, ConstantsAreUsableInActionsAndProblems) {
  Domain d = parseDomain(R"((define (domain k) (:requirements :typing)
      (:types machine part)
      (:constants polisher lathe - machine)
      (:predicates (busy ?m - machine) (done ?p - part))
      (:action polish :parameters (?x - part)
        :precondition (not (busy polisher))
        :effect (and (busy polisher) (done ?x)))))",
                         "k.pddl");
  ASSERT_EQ(d.constants.size(), 2u);
  EXPECT_EQ(d.constants[1].name, "lathe");
  EXPECT_EQ(d.constants[1].types, std::vector<std::string>{"machine"});
  const Term& t = d.actions[0].effect.children[0].atom.arguments[0];
  EXPECT_FALSE(t.isVariable);
  EXPECT_EQ(t.name, "polisher");
  // A problem may list a domain constant again with the same type; it is not duplicated.
  Problem p = parseProblem(R"((define (problem kp) (:domain k)
      (:objects p1 - part lathe - machine)
      (:init (busy lathe)) (:goal (done p1))))",
                           "kp.pddl", d);
  EXPECT_EQ(names(p.objects), std::vector<std::string>{"p1"});
  EXPECT_EQ(argNames(p.init[0]), std::vector<std::string>{"lathe"});
}

TEST(PddlParser, NegativePreconditions) {
  Domain d = parseDomain(R"((define (domain n) (:requirements :negative-preconditions)
      (:predicates (p ?x) (q))
      (:action a :parameters (?x) :precondition (and (not (p ?x)) (q)) :effect (p ?x))))",
                         "n.pddl");
  const Condition& pre = d.actions[0].precondition;
  ASSERT_EQ(pre.children.size(), 2u);
  EXPECT_EQ(pre.children[0].kind, CK::kNot);
  ASSERT_EQ(pre.children[0].children.size(), 1u);
  EXPECT_EQ(pre.children[0].children[0].kind, CK::kAtom);
  EXPECT_EQ(pre.children[0].children[0].atom.predicate, "p");
  EXPECT_EQ(pre.children[1].atom.predicate, "q");
  EXPECT_TRUE(pre.children[1].atom.arguments.empty());
  EXPECT_EQ(d.actions[0].effect.kind, EK::kAdd);  // a single atom as the whole effect
}

TEST(PddlParser, DisjunctionAndImplication) {
  Domain d = parseDomain(R"((define (domain o) (:requirements :disjunctive-preconditions)
      (:predicates (p ?x) (q ?x) (r))
      (:action a :parameters (?x)
        :precondition (or (p ?x) (imply (q ?x) (r)) (or))
        :effect (r))))",
                         "o.pddl");
  const Condition& pre = d.actions[0].precondition;
  EXPECT_EQ(pre.kind, CK::kOr);
  ASSERT_EQ(pre.children.size(), 3u);
  EXPECT_EQ(pre.children[1].kind, CK::kImply);
  ASSERT_EQ(pre.children[1].children.size(), 2u);
  EXPECT_EQ(pre.children[1].children[0].atom.predicate, "q");
  EXPECT_EQ(pre.children[1].children[1].atom.predicate, "r");
  EXPECT_EQ(pre.children[2].kind, CK::kOr);
  EXPECT_TRUE(pre.children[2].children.empty());
}

TEST(PddlParser, Equality) {
  Domain d = parseDomain(R"((define (domain q) (:requirements :equality)
      (:constants home)
      (:predicates (at ?x ?y))
      (:action go :parameters (?x ?from ?to)
        :precondition (and (at ?x ?from) (not (= ?from ?to)) (= ?x home))
        :effect (at ?x ?to))))",
                         "q.pddl");
  const Condition& pre = d.actions[0].precondition;
  const Condition& neq = pre.children[1];
  ASSERT_EQ(neq.kind, CK::kNot);
  EXPECT_EQ(neq.children[0].kind, CK::kEquals);
  EXPECT_EQ(argNames(neq.children[0].atom), (std::vector<std::string>{"?from", "?to"}));
  const Condition& eq = pre.children[2];
  EXPECT_EQ(eq.kind, CK::kEquals);
  EXPECT_TRUE(eq.atom.arguments[0].isVariable);
  EXPECT_FALSE(eq.atom.arguments[1].isVariable);
  EXPECT_EQ(eq.atom.arguments[1].name, "home");
}

TEST(PddlParser, ExistentialAndUniversalPreconditions) {
  Domain d = parseDomain(R"((define (domain x)
      (:requirements :typing :existential-preconditions :universal-preconditions)
      (:types passenger floor)
      (:predicates (boarded ?p - passenger) (destin ?p - passenger ?f - floor) (lift-at ?f - floor))
      (:action stop :parameters (?f - floor)
        :precondition (and (lift-at ?f)
                           (exists (?p - passenger) (destin ?p ?f))
                           (forall (?p ?q - passenger ?g) (imply (boarded ?p) (destin ?q ?f))))
        :effect (and))))",
                         "x.pddl");
  const Condition& pre = d.actions[0].precondition;
  const Condition& ex = pre.children[1];
  EXPECT_EQ(ex.kind, CK::kExists);
  ASSERT_EQ(ex.variables.size(), 1u);
  EXPECT_EQ(ex.variables[0].name, "?p");
  EXPECT_EQ(ex.variables[0].types, std::vector<std::string>{"passenger"});
  EXPECT_EQ(ex.children[0].atom.predicate, "destin");
  const Condition& all = pre.children[2];
  EXPECT_EQ(all.kind, CK::kForall);
  EXPECT_EQ(names(all.variables), (std::vector<std::string>{"?p", "?q", "?g"}));
  EXPECT_EQ(all.variables[1].types, std::vector<std::string>{"passenger"});
  EXPECT_TRUE(all.variables[2].types.empty());
  EXPECT_EQ(all.children[0].kind, CK::kImply);
  EXPECT_EQ(d.actions[0].effect.kind, EK::kAnd);
  EXPECT_TRUE(d.actions[0].effect.children.empty());
}

TEST(PddlParser, QuantifiedGoals) {
  Domain d = parseDomain(R"((define (domain g) (:requirements :adl)
      (:types ball) (:predicates (at ?b - ball) (red ?b - ball))))",
                         "g.pddl");
  Problem p = parseProblem(R"((define (problem gp) (:domain g) (:objects b1 b2 - ball)
      (:init (red b1))
      (:goal (and (forall (?b - ball) (imply (red ?b) (at ?b))) (exists (?c - ball) (at ?c))))))",
                           "gp.pddl", d);
  ASSERT_EQ(p.goal.children.size(), 2u);
  EXPECT_EQ(p.goal.children[0].kind, CK::kForall);
  EXPECT_EQ(p.goal.children[1].kind, CK::kExists);
  EXPECT_EQ(p.goal.children[1].children[0].atom.arguments[0].name, "?c");
}

TEST(PddlParser, ConditionalAndUniversalEffects) {
  Domain d = parseDomain(R"((define (domain w) (:requirements :typing :conditional-effects)
      (:types part colour)
      (:predicates (painted ?x - part ?c - colour) (busy) (done))
      (:action paint :parameters (?x - part ?c - colour)
        :precondition (not (busy))
        :effect (and (painted ?x ?c)
                     (when (not (done)) (done))
                     (forall (?old - colour)
                       (when (and (painted ?x ?old) (not (= ?old ?c)))
                             (and (not (painted ?x ?old)) (busy))))))))",
                         "w.pddl");
  const Effect& eff = d.actions[0].effect;
  ASSERT_EQ(eff.children.size(), 3u);
  const Effect& when = eff.children[1];
  EXPECT_EQ(when.kind, EK::kWhen);
  ASSERT_TRUE(when.condition.has_value());
  EXPECT_EQ(when.condition->kind, CK::kNot);
  ASSERT_EQ(when.children.size(), 1u);
  EXPECT_EQ(when.children[0].kind, EK::kAdd);
  EXPECT_EQ(when.children[0].atom.predicate, "done");
  const Effect& all = eff.children[2];
  EXPECT_EQ(all.kind, EK::kForall);
  EXPECT_EQ(all.variables[0].name, "?old");
  EXPECT_EQ(all.variables[0].types, std::vector<std::string>{"colour"});
  const Effect& inner = all.children[0];
  EXPECT_EQ(inner.kind, EK::kWhen);
  EXPECT_EQ(inner.condition->children.size(), 2u);
  EXPECT_EQ(inner.children[0].kind, EK::kAnd);
  EXPECT_EQ(inner.children[0].children[0].kind, EK::kDelete);
  EXPECT_EQ(argNames(inner.children[0].children[0].atom), (std::vector<std::string>{"?x", "?old"}));
}

TEST(PddlParser, AdlAndQuantifiedPreconditionsImplyTheirParts) {
  Domain adl = parseDomain("(define (domain a) (:requirements :adl))", "a.pddl");
  for (const char* r :
       {"adl", "strips", "typing", "negative-preconditions", "disjunctive-preconditions", "equality",
        "quantified-preconditions", "existential-preconditions", "universal-preconditions", "conditional-effects"})
    EXPECT_TRUE(adl.hasRequirement(r)) << r;
  EXPECT_FALSE(adl.hasRequirement("action-costs"));
  EXPECT_EQ(adl.requirements.front(), "adl");  // the declared ones first

  Domain q = parseDomain("(define (domain q) (:requirements :quantified-preconditions :strips))", "q.pddl");
  EXPECT_EQ(q.requirements, (std::vector<std::string>{"quantified-preconditions", "strips", "existential-preconditions",
                                                      "universal-preconditions"}));
  // An empty list also means :strips.
  Domain e = parseDomain("(define (domain e) (:requirements))", "e.pddl");
  EXPECT_EQ(e.requirements, std::vector<std::string>{"strips"});
}

const char* kCosts = R"(
(define (domain costs)
  (:requirements :typing :action-costs)
  (:types place)
  (:predicates (at ?p - place))
  (:functions (total-cost) - number
              (distance ?a ?b - place) - number
              (penalty))
  (:action drive :parameters (?a ?b - place)
    :precondition (at ?a)
    :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (distance ?a ?b))))
  (:action wait :parameters ()
    :effect (increase (total-cost) 2.5)))
)";

TEST(PddlParser, ActionCostsInTheDomain) {
  Domain d = parseDomain(kCosts, "c.pddl");
  ASSERT_EQ(d.functions.size(), 3u);
  EXPECT_EQ(d.functions[0].name, "total-cost");
  EXPECT_TRUE(d.functions[0].parameters.empty());
  EXPECT_EQ(names(d.functions[1].parameters), (std::vector<std::string>{"?a", "?b"}));
  EXPECT_EQ(d.functions[1].parameters[1].types, std::vector<std::string>{"place"});
  EXPECT_EQ(d.functions[2].name, "penalty");  // declared without a type
  ASSERT_NE(d.findFunction("distance"), nullptr);

  const Effect& inc = d.actions[0].effect.children[2];
  EXPECT_EQ(inc.kind, EK::kIncrease);
  EXPECT_EQ(inc.atom.predicate, "total-cost");
  EXPECT_EQ(inc.amount.kind, NumericExpression::Kind::kFunction);
  EXPECT_EQ(inc.amount.function.predicate, "distance");
  EXPECT_EQ(argNames(inc.amount.function), (std::vector<std::string>{"?a", "?b"}));
  EXPECT_EQ(inc.amount.where.str(), "c.pddl:11:63");

  const Effect& fixed = d.actions[1].effect;
  EXPECT_EQ(fixed.kind, EK::kIncrease);
  EXPECT_EQ(fixed.amount.kind, NumericExpression::Kind::kNumber);
  EXPECT_DOUBLE_EQ(fixed.amount.number, 2.5);
  EXPECT_TRUE(d.actions[1].parameters.empty());
  EXPECT_EQ(d.actions[1].precondition.kind, CK::kAnd);  // absent precondition
  EXPECT_TRUE(d.actions[1].precondition.children.empty());
}

TEST(PddlParser, ActionCostsInTheProblem) {
  Domain d = parseDomain(kCosts, "c.pddl");
  Problem p = parseProblem(R"((define (problem cp) (:domain costs)
      (:objects x y - place)
      (:init (at x) (= (distance x y) 3) (= (distance y x) 4.25) (= (total-cost) 0))
      (:goal (at y))
      (:metric minimize (total-cost))))",
                           "cp.pddl", d);
  EXPECT_TRUE(p.minimizeTotalCost);
  ASSERT_EQ(p.init.size(), 1u);
  ASSERT_EQ(p.initValues.size(), 3u);
  EXPECT_EQ(p.initValues[0].function.predicate, "distance");
  EXPECT_EQ(argNames(p.initValues[0].function), (std::vector<std::string>{"x", "y"}));
  EXPECT_DOUBLE_EQ(p.initValues[0].value, 3.0);
  EXPECT_DOUBLE_EQ(p.initValues[1].value, 4.25);
  EXPECT_EQ(p.initValues[2].function.predicate, "total-cost");
  EXPECT_DOUBLE_EQ(p.initValues[2].value, 0.0);
  EXPECT_EQ(p.initValues[1].where.str(), "cp.pddl:3:43");  // the '=' of the second value

  Problem noMetric =
      parseProblem("(define (problem n) (:domain costs) (:objects x - place) (:init) (:goal (at x)))", "n.pddl", d);
  EXPECT_FALSE(noMetric.minimizeTotalCost);
}

TEST(PddlParser, HarmlessThingsFromRealFilesAreAccepted) {
  Domain d = parseDomain(R"((define (domain h)
      (:requirements :strips :typing)
      (:types thing - object)
      (:predicates (p ?x - object) (q))
      (:action a :parameters () :precondition () :effect ())
      (:action b :precondition (and) :effect (and (q)))))",
                         "h.pddl");
  EXPECT_EQ(d.types[0].parents, std::vector<std::string>{"object"});
  EXPECT_TRUE(d.predicates[0].parameters[0].types.empty());  // "- object" is no restriction
  EXPECT_EQ(d.actions[0].precondition.kind, CK::kAnd);
  EXPECT_TRUE(d.actions[0].precondition.children.empty());
  EXPECT_EQ(d.actions[0].effect.kind, EK::kAnd);
  EXPECT_TRUE(d.actions[0].effect.children.empty());
  EXPECT_TRUE(d.actions[1].parameters.empty());  // :parameters left out
  Problem p = parseProblem(R"((define (problem hp) (:domain h)
      (:requirements :strips)
      (:objects)
      (:init (not (q)))
      (:goal ())))",
                           "hp.pddl", d);
  EXPECT_TRUE(p.objects.empty());
  EXPECT_TRUE(p.init.empty());  // a negative literal in the init only restates the closed world
  EXPECT_EQ(p.goal.kind, CK::kAnd);
  EXPECT_TRUE(p.goal.children.empty());
}

TEST(PddlParser, RepeatedVariablesInPredicateDeclarationsAreAccepted) {
  // logistics00 declares (in ?obj ?obj).
  Domain d = parseDomain("(define (domain l) (:predicates (in ?obj ?obj)))", "l.pddl");
  EXPECT_EQ(names(d.predicates[0].parameters), (std::vector<std::string>{"?obj", "?obj"}));
}

TEST(PddlParser, SectionOrderDoesNotMatter) {
  Domain d = parseDomain(R"((define (domain r)
      (:action a :effect (and) :precondition (p ?x) :parameters (?x - t))
      (:predicates (p ?x - t))
      (:types t)
      (:requirements :typing)))",
                         "r.pddl");
  EXPECT_EQ(d.actions[0].precondition.atom.predicate, "p");
  EXPECT_EQ(d.actions[0].parameters[0].types, std::vector<std::string>{"t"});
  Problem p = parseProblem(R"((define (problem rp) (:goal (p o)) (:init) (:objects o - t)
      (:domain r)))",
                           "rp.pddl", d);
  EXPECT_EQ(p.goal.atom.arguments[0].name, "o");
}

TEST(PddlParser, QuantifiedVariablesAreScoped) {
  // ?y is bound inside the forall only; a later ?y elsewhere must again be bound by something.
  Domain d = parseDomain(R"((define (domain s) (:predicates (p ?x) (q ?x ?y))
      (:action a :parameters (?x)
        :precondition (and (forall (?y) (q ?x ?y)) (exists (?y) (q ?y ?x)))
        :effect (forall (?z) (when (q ?x ?z) (not (q ?x ?z)))))))",
                         "s.pddl");
  EXPECT_EQ(d.actions[0].precondition.children.size(), 2u);
  EXPECT_THROW(parseDomain(R"((define (domain s) (:predicates (q ?x ?y))
      (:action a :parameters (?x)
        :precondition (and (forall (?y) (q ?x ?y)) (q ?x ?y)))))",
                           "s.pddl"),
               InputError);
}

TEST(PddlParser, DomainFilesAndProblemFilesAreRead) {
  const std::string dir = std::string(ASYMOV_SOURCE_DIR) + "/benchmarks/pddl/gripper/";
  Domain d = parseDomainFile(dir + "domain.pddl");
  EXPECT_EQ(d.file, dir + "domain.pddl");
  EXPECT_EQ(d.name, "gripper-strips");
  Problem p = parseProblemFile(dir + "prob01.pddl", d);
  EXPECT_EQ(p.file, dir + "prob01.pddl");
  EXPECT_EQ(p.domainName, "gripper-strips");
}

}  // namespace
}  // namespace asymov::pddl
