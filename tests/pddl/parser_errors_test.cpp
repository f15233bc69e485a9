// One test per kind of input error: each checks the exact message, with file, line and column.
#include <gtest/gtest.h>

#include <string>

#include "pddl/lexer.hpp"
#include "pddl/parser.hpp"

namespace asymov::pddl {
namespace {

// The message of the InputError that parsing `domain` throws, prefixed "U " when it is an
// "unsupported" one; "no error" when it parses.
std::string domainError(const std::string& domain) {
  try {
    parseDomain(domain, "d.pddl");
  } catch (const InputError& e) {
    return std::string(e.unsupported() ? "U " : "") + e.what();
  }
  return "no error";
}

const char* kDomain = R"((define (domain d)
  (:requirements :typing :equality :action-costs)
  (:types room ball - object gripper)
  (:constants left - gripper)
  (:predicates (at ?b - ball ?r - room) (at-robby ?r - room) (free ?g - gripper))
  (:functions (total-cost) - number (dist ?a ?b - room) - number)
  (:action move :parameters (?from ?to - room)
    :precondition (at-robby ?from)
    :effect (and (at-robby ?to) (not (at-robby ?from)) (increase (total-cost) (dist ?from ?to)))))
)";

std::string problemError(const std::string& problem) {
  try {
    Domain d = parseDomain(kDomain, "d.pddl");
    parseProblem(problem, "p.pddl", d);
  } catch (const InputError& e) {
    return std::string(e.unsupported() ? "U " : "") + e.what();
  }
  return "no error";
}

// A one-action domain around a precondition and an effect, for the checks inside actions.
std::string actionError(const std::string& precondition, const std::string& effect) {
  return domainError(R"((define (domain d) (:requirements :typing :action-costs)
(:types room ball)
(:constants left - ball)
(:predicates (at ?b - ball ?r - room) (clear ?r - room))
(:functions (total-cost) (dist ?a ?b - room))
(:action a :parameters (?b - ball ?r - room)
:precondition )" + precondition +
                     R"(
:effect )" + effect + "))");
}

TEST(PddlParserErrors, TheFixturesThemselvesParse) {
  EXPECT_EQ(domainError(kDomain), "no error");
  EXPECT_EQ(actionError("(at ?b ?r)", "(clear ?r)"), "no error");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:objects r1 - room) (:init) "
                         "(:goal (at-robby r1)))"),
            "no error");
}

TEST(PddlParserErrors, UnclosedParenthesisSaysWhereItOpened) {
  EXPECT_EQ(domainError("(define (domain d)\n  (:predicates (p)\n  (:action a))"),
            "d.pddl:1:1: error: unbalanced parentheses: this '(' is never closed");
  EXPECT_EQ(domainError("(define (domain d)\n  (:predicates (p ?x)\n"),
            "d.pddl:2:3: error: unbalanced parentheses: this '(' is never closed");
}

TEST(PddlParserErrors, ExtraClosingParenthesis) {
  EXPECT_EQ(domainError("(define (domain d)\n  (:predicates (p)))\n)"),
            "d.pddl:3:1: error: unbalanced parentheses: this ')' has no matching '('");
}

TEST(PddlParserErrors, UnexpectedEndOfFile) {
  EXPECT_EQ(domainError(""), "d.pddl:1:1: error: unexpected end of file: expected '(define (domain ...) ...)'");
  EXPECT_EQ(domainError("; only a comment\n  "),
            "d.pddl:2:3: error: unexpected end of file: expected '(define (domain ...) ...)'");
  EXPECT_EQ(problemError("\n"), "p.pddl:2:1: error: unexpected end of file: expected '(define (problem ...) ...)'");
}

TEST(PddlParserErrors, NestingTooDeep) {
  std::string text = "(define (domain d) (:predicates (p)) (:action a :precondition ";
  for (int i = 0; i < 2 * kMaxNesting; ++i) text += "(not ";
  EXPECT_EQ(domainError(text), "d.pddl:1:" + std::to_string(63 + 5 * (kMaxNesting - 2)) +
                                   ": error: expressions nested too deeply (more than 1000 levels)");
}

TEST(PddlParserErrors, UnknownPredicate) {
  EXPECT_EQ(actionError("(and (at ?b ?r)\n (at-robby ?r))", "(clear ?r)"),
            "d.pddl:8:3: error: unknown predicate 'at-robby'");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:objects r1 - room)\n"
                         "  (:init (at-robby r1) (lift-at r1)) (:goal (and)))"),
            "p.pddl:2:25: error: unknown predicate 'lift-at'");
}

TEST(PddlParserErrors, WrongArity) {
  EXPECT_EQ(actionError("(at ?b)", "(clear ?r)"), "d.pddl:7:16: error: predicate 'at' expects 2 arguments, got 1");
  EXPECT_EQ(actionError("(at ?b ?r)", "(clear ?r ?r)"),
            "d.pddl:8:10: error: predicate 'clear' expects 1 argument, got 2");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:objects r1 - room b1 - ball)\n"
                         "  (:init (at b1 r1 r1)) (:goal (and)))"),
            "p.pddl:2:11: error: predicate 'at' expects 2 arguments, got 3");
  EXPECT_EQ(actionError("(at ?b ?r)", "(increase (total-cost) (dist ?r))"),
            "d.pddl:8:33: error: function 'dist' expects 2 arguments, got 1");
  EXPECT_EQ(actionError("(= ?b)", "(clear ?r)"), "d.pddl:7:16: error: '=' expects 2 arguments, got 1");
}

TEST(PddlParserErrors, UndeclaredType) {
  EXPECT_EQ(domainError("(define (domain d) (:requirements :typing) (:types a)\n"
                        "  (:predicates (p ?x - b)))"),
            "d.pddl:2:24: error: unknown type 'b'");
  EXPECT_EQ(domainError("(define (domain d) (:types a) (:constants c - (either a z)))"),
            "d.pddl:1:57: error: unknown type 'z'");
  EXPECT_EQ(problemError("(define (problem p) (:domain d)\n  (:objects r1 - rooms) (:init) (:goal (and)))"),
            "p.pddl:2:18: error: unknown type 'rooms'");
  EXPECT_EQ(actionError("(forall (?x - hall) (at ?b ?x))", "(clear ?r)"), "d.pddl:7:29: error: unknown type 'hall'");
}

TEST(PddlParserErrors, UndeclaredConstantOrObject) {
  EXPECT_EQ(actionError("(at ?b kitchen)", "(clear ?r)"), "d.pddl:7:22: error: unknown constant 'kitchen'");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:objects r1 - room)\n"
                         "  (:init (at-robby r2)) (:goal (and)))"),
            "p.pddl:2:20: error: unknown object 'r2'");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:objects r1 - room) (:init)\n"
                         "  (:goal (at-robby kitchen)))"),
            "p.pddl:2:20: error: unknown object 'kitchen'");
}

TEST(PddlParserErrors, UnboundVariable) {
  EXPECT_EQ(actionError("(at ?b ?room)", "(clear ?r)"), "d.pddl:7:22: error: unbound variable '?room'");
  EXPECT_EQ(actionError("(at ?b ?r)", "(forall (?x - room) (clear ?y))"), "d.pddl:8:36: error: unbound variable '?y'");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:objects r1 - room) (:init)\n"
                         "  (:goal (at-robby ?r)))"),
            "p.pddl:2:20: error: unbound variable '?r'");
}

TEST(PddlParserErrors, ArgumentOfTheWrongType) {
  EXPECT_EQ(actionError("(at ?b left)", "(clear ?r)"),
            "d.pddl:7:22: error: argument 2 of predicate 'at' must be of type 'room', "
            "but 'left' is of type 'ball'");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:objects r1 - room b1 - ball)\n"
                         "  (:init (at r1 b1)) (:goal (and)))"),
            "p.pddl:2:14: error: argument 1 of predicate 'at' must be of type 'ball', "
            "but 'r1' is of type 'room'");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:objects r1 - room b1 - ball) (:init)\n"
                         "  (:goal (free b1)))"),
            "p.pddl:2:16: error: argument 1 of predicate 'free' must be of type 'gripper', "
            "but 'b1' is of type 'ball'");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:objects r1 - room b1 - ball)\n"
                         "  (:init (= (dist r1 b1) 2)) (:goal (and)))"),
            "p.pddl:2:22: error: argument 2 of function 'dist' must be of type 'room', "
            "but 'b1' is of type 'ball'");
  // An untyped object is only an "object".
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:objects x)\n"
                         "  (:init (at-robby x)) (:goal (and)))"),
            "p.pddl:2:20: error: argument 1 of predicate 'at-robby' must be of type 'room', "
            "but 'x' is of type 'object'");
}

TEST(PddlParserErrors, DuplicateDeclarations) {
  EXPECT_EQ(domainError("(define (domain d) (:predicates (p))\n"
                        "  (:action a :effect (p))\n  (:action a :effect (p)))"),
            "d.pddl:3:12: error: action 'a' is declared twice (first at line 2)");
  EXPECT_EQ(domainError("(define (domain d) (:predicates (p)\n  (q) (p ?x)))"),
            "d.pddl:2:8: error: predicate 'p' is declared twice (first at line 1)");
  EXPECT_EQ(domainError("(define (domain d) (:functions (f) (f)))"),
            "d.pddl:1:37: error: function 'f' is declared twice (first at line 1)");
  EXPECT_EQ(domainError("(define (domain d) (:constants a b\n a))"),
            "d.pddl:2:2: error: 'a' is declared twice in the same list (first at line 1)");
  EXPECT_EQ(domainError("(define (domain d) (:predicates (p ?x ?y))\n"
                        "  (:action a :parameters (?x ?y ?x) :effect (p ?x ?y)))"),
            "d.pddl:2:33: error: '?x' is declared twice in the same list (first at line 2)");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:objects r1 r2 - room r1 - ball)"
                         " (:init) (:goal (and)))"),
            "p.pddl:1:56: error: 'r1' is declared twice in the same list (first at line 1)");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:objects left - room)"
                         " (:init) (:goal (and)))"),
            "p.pddl:1:43: error: object 'left' is already a constant of the domain with type "
            "'gripper'");
}

TEST(PddlParserErrors, DuplicateSections) {
  EXPECT_EQ(domainError("(define (domain d) (:predicates (p))\n (:predicates (q)))"),
            "d.pddl:2:3: error: the domain has a second ':predicates' section (the first is at "
            "line 1)");
  EXPECT_EQ(actionError("(at ?b ?r)", "(clear ?r) :effect (clear ?r)"),
            "d.pddl:8:20: error: action 'a' has a second ':effect'");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:init) (:init) (:goal (and)))"),
            "p.pddl:1:42: error: the problem has a second ':init' section (the first is at "
            "line 1)");
}

TEST(PddlParserErrors, CyclicTypeHierarchy) {
  EXPECT_EQ(domainError("(define (domain d) (:types a - b\n b - c c - a))"),
            "d.pddl:1:28: error: type 'a' is its own ancestor (the type hierarchy has a cycle)");
  EXPECT_EQ(domainError("(define (domain d) (:types a - a))"),
            "d.pddl:1:28: error: type 'a' is its own ancestor (the type hierarchy has a cycle)");
  EXPECT_EQ(domainError("(define (domain d) (:types object - thing))"),
            "d.pddl:1:28: error: the root type 'object' cannot have a parent type");
}

TEST(PddlParserErrors, ProblemForAnotherDomain) {
  EXPECT_EQ(problemError("(define (problem p)\n  (:domain gripper) (:init) (:goal (and)))"),
            "p.pddl:2:12: error: the problem is for domain 'gripper', but the domain is 'd'");
}

TEST(PddlParserErrors, UnknownRequirement) {
  EXPECT_EQ(domainError("(define (domain d)\n  (:requirements :strips :typeing))"),
            "d.pddl:2:26: error: unknown requirement ':typeing'");
  EXPECT_EQ(domainError("(define (domain d) (:requirements strips))"),
            "d.pddl:1:35: error: expected a requirement such as ':strips', found 'strips'");
}

TEST(PddlParserErrors, MissingFile) {
  EXPECT_THROW(parseDomainFile("/nonexistent/domain.pddl"), InputError);
  try {
    parseDomainFile("/nonexistent/domain.pddl");
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/domain.pddl: error: cannot open file: no such file");
    EXPECT_EQ(e.where().line, 0);
    EXPECT_FALSE(e.unsupported());
  }
  Domain d = parseDomain(kDomain, "d.pddl");
  try {
    parseProblemFile("/nonexistent/p.pddl", d);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/p.pddl: error: cannot open file: no such file");
  }
  try {
    parseDomainFile(ASYMOV_SOURCE_DIR);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.what(), std::string(ASYMOV_SOURCE_DIR) + ": error: cannot open file: it is a directory");
  }
}

TEST(PddlParserErrors, WrongKindOfFileOrStructure) {
  EXPECT_EQ(domainError("(define (problem p) (:domain d))"),
            "d.pddl:1:10: error: expected 'domain' after '(define (', found 'problem': this is a "
            "problem file, not a domain");
  EXPECT_EQ(problemError(kDomain),
            "p.pddl:1:10: error: expected 'problem' after '(define (', found 'domain': this is a "
            "domain file, not a problem");
  EXPECT_EQ(domainError("(domain d)"), "d.pddl:1:2: error: expected 'define' after '(', found 'domain'");
  EXPECT_EQ(domainError("define"),
            "d.pddl:1:1: error: expected '(' to start '(define (domain ...) ...)', found 'define'");
  EXPECT_EQ(domainError("(define (domain d)) (define (domain e))"),
            "d.pddl:1:21: error: unexpected '(' after the end of the domain definition");
  EXPECT_EQ(domainError("(define (domain d) predicates)"),
            "d.pddl:1:20: error: expected '(' to start a domain section such as (:predicates ...), "
            "found 'predicates'");
  EXPECT_EQ(domainError("(define (domain d) (:action))"), "d.pddl:1:28: error: expected an action name, found ')'");
  EXPECT_EQ(domainError("(define (domain d) (:predicates (p ?x) (?y)))"),
            "d.pddl:1:41: error: '?y' is not a valid predicate name (a name starts with a letter "
            "and has only letters, digits, '-' and '_')");
  EXPECT_EQ(domainError("(define (domain d) (:predicate (p)))"),
            "d.pddl:1:21: error: unknown domain section ':predicate'");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:object a) (:init) (:goal (and)))"),
            "p.pddl:1:34: error: unknown problem section ':object'");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:init))"),
            "p.pddl:1:40: error: the problem has no (:goal ...) section");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:goal (and)))"),
            "p.pddl:1:46: error: the problem has no (:init ...) section");
  EXPECT_EQ(problemError("(define (problem p) (:init) (:goal (and)))"),
            "p.pddl:1:42: error: the problem has no (:domain <name>) section");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:init) (:goal (and) (and)))"),
            "p.pddl:1:54: error: expected ')' after the goal condition (':goal' takes exactly one), "
            "found '('");
}

TEST(PddlParserErrors, MalformedConditionsAndEffects) {
  EXPECT_EQ(actionError("(and (at ?b ?r) (not))", "(clear ?r)"),
            "d.pddl:7:35: error: expected '(' to start a condition, found ')'");
  EXPECT_EQ(actionError("(not (at ?b ?r) (clear ?r))", "(clear ?r)"),
            "d.pddl:7:31: error: expected ')' after the condition of 'not' (it takes exactly "
            "one), found '('");
  EXPECT_EQ(actionError("(imply (clear ?r))", "(clear ?r)"),
            "d.pddl:7:32: error: expected '(' to start a condition, found ')'");
  EXPECT_EQ(actionError("((at ?b ?r))", "(clear ?r)"),
            "d.pddl:7:16: error: expected a predicate name or a connective after '(', found '('");
  EXPECT_EQ(actionError("(exists ?x (clear ?x))", "(clear ?r)"),
            "d.pddl:7:23: error: expected '(' to start the variable list of 'exists', found '?x'");
  EXPECT_EQ(actionError("(forall (x) (clear ?r))", "(clear ?r)"),
            "d.pddl:7:24: error: expected a variable such as '?x', found 'x'");
  EXPECT_EQ(actionError("(clear ?r)", "(or (clear ?r))"),
            "d.pddl:8:10: error: 'or' can appear in conditions only, not in an effect");
  EXPECT_EQ(actionError("(clear ?r)", "(not (= ?r ?r))"), "d.pddl:8:15: error: an effect cannot change an equality");
  EXPECT_EQ(actionError("(clear ?r)", "(not (not (clear ?r)))"),
            "d.pddl:8:15: error: expected an atom such as (p ?x) here, found '(not ...)'");
  EXPECT_EQ(actionError("(when (clear ?r) (clear ?r))", "(clear ?r)"),
            "d.pddl:7:16: error: 'when' is an effect and cannot appear in a condition");
  EXPECT_EQ(actionError("(clear ?r)", "(clear ?r) :cost 3"),
            "d.pddl:8:20: error: unexpected ':cost' in action 'a' (expected ':parameters', "
            "':precondition' or ':effect')");
  EXPECT_EQ(actionError("(clear ?r)", "clear"), "d.pddl:8:9: error: expected '(' after ':effect', found 'clear'");
  EXPECT_EQ(domainError("(define (domain d) (:predicates (and ?x)))"),
            "d.pddl:1:34: error: 'and' is a reserved word and cannot name a predicate");
}

TEST(PddlParserErrors, InvalidObjectNameReadsAsEnglish) {
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:objects r+b - room) (:init) (:goal (and)))"),
            "p.pddl:1:43: error: 'r+b' is not a valid object name (a name starts with a letter and "
            "has only letters, digits, '-' and '_')");
}

TEST(PddlParserErrors, InvalidNamesAndNumbers) {
  EXPECT_EQ(domainError("(define (domain 3d))"),
            "d.pddl:1:17: error: '3d' is not a valid domain name (a name starts with a letter and "
            "has only letters, digits, '-' and '_')");
  EXPECT_EQ(domainError("(define (domain d) (:predicates (p ?)))"),
            "d.pddl:1:36: error: '?' is not a valid variable name");
  EXPECT_EQ(actionError("(clear ?r)", "(increase (total-cost) 3x)"),
            "d.pddl:8:32: error: expected a number, found '3x'");
  EXPECT_EQ(actionError("(clear ?r)", "(increase (total-cost) -2)"),
            "d.pddl:8:32: error: an action cost must not be negative, got -2");
  EXPECT_EQ(actionError("(clear ?r)", "(increase (total-cost) (cost ?r))"),
            "d.pddl:8:33: error: unknown function 'cost'");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:objects r - room)\n"
                         "  (:init (= (dist r r) 1) (= (dist r r) 2)) (:goal (and)))"),
            "p.pddl:2:30: error: the value of (dist r r) is given twice (first at line 2)");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:objects r - room)\n"
                         "  (:init (= (dist r r) -1)) (:goal (and)))"),
            "p.pddl:2:24: error: the value of a cost function must not be negative, got -1");
  EXPECT_EQ(problemError("(define (problem p) (:domain d) (:objects r - room)\n"
                         "  (:init (= (dist r r) nan)) (:goal (and)))"),
            "p.pddl:2:24: error: expected a number, found 'nan'");
}

TEST(PddlParserErrors, UnsupportedFeatures) {
  const std::string head = "(define (domain d) ";
  EXPECT_EQ(domainError(head + "(:requirements :strips :durative-actions))"),
            "U d.pddl:1:43: unsupported: requirement ':durative-actions'");
  EXPECT_EQ(domainError(head + "(:requirements :fluents))"), "U d.pddl:1:35: unsupported: requirement ':fluents'");
  EXPECT_EQ(domainError(head + "(:requirements :numeric-fluents))"),
            "U d.pddl:1:35: unsupported: requirement ':numeric-fluents'");
  EXPECT_EQ(domainError(head + "(:requirements :derived-predicates))"),
            "U d.pddl:1:35: unsupported: requirement ':derived-predicates'");
  EXPECT_EQ(domainError(head + "(:requirements :preferences))"),
            "U d.pddl:1:35: unsupported: requirement ':preferences'");
  EXPECT_EQ(domainError(head + "(:requirements :constraints))"),
            "U d.pddl:1:35: unsupported: requirement ':constraints'");
  EXPECT_EQ(domainError(head + "(:requirements :timed-initial-literals))"),
            "U d.pddl:1:35: unsupported: requirement ':timed-initial-literals'");
  EXPECT_EQ(domainError(head + "(:requirements :object-fluents))"),
            "U d.pddl:1:35: unsupported: requirement ':object-fluents'");
  EXPECT_EQ(domainError(head + "(:durative-action a :parameters () :duration (= ?duration 1)))"),
            "U d.pddl:1:21: unsupported: durative actions (':durative-action')");
  EXPECT_EQ(domainError(head + "(:predicates (p)) (:derived (p) (and)))"),
            "U d.pddl:1:39: unsupported: derived predicates (':derived')");
  EXPECT_EQ(domainError(head + "(:constraints (and)))"), "U d.pddl:1:21: unsupported: constraints (':constraints')");
  EXPECT_EQ(domainError(head + "(:functions (f) - object))"),
            "U d.pddl:1:38: unsupported: object fluents (functions of type 'object')");

  EXPECT_EQ(actionError("(< (dist ?r ?r) 3)", "(clear ?r)"), "U d.pddl:7:16: unsupported: numeric conditions ('<')");
  EXPECT_EQ(actionError("(>= (dist ?r ?r) 3)", "(clear ?r)"), "U d.pddl:7:16: unsupported: numeric conditions ('>=')");
  EXPECT_EQ(actionError("(= (dist ?r ?r) 3)", "(clear ?r)"),
            "U d.pddl:7:18: unsupported: numeric conditions ('=' on function terms)");
  EXPECT_EQ(actionError("(preference p1 (clear ?r))", "(clear ?r)"),
            "U d.pddl:7:16: unsupported: preferences ('preference')");
  EXPECT_EQ(domainError(head + "(:predicates (p))\n (:action a :precondition (at start (p))))"),
            "U d.pddl:2:28: unsupported: temporal conditions ('at start') of durative actions");
  EXPECT_EQ(actionError("(clear ?r)", "(decrease (total-cost) 1)"),
            "U d.pddl:8:10: unsupported: numeric effects ('decrease'); only (increase "
            "(total-cost) ...) is supported");
  EXPECT_EQ(actionError("(clear ?r)", "(assign (dist ?r ?r) 1)"),
            "U d.pddl:8:10: unsupported: numeric effects ('assign'); only (increase (total-cost) "
            "...) is supported");
  EXPECT_EQ(actionError("(clear ?r)", "(increase (dist ?r ?r) 1)"),
            "U d.pddl:8:20: unsupported: numeric fluents (increase of 'dist'); only (increase "
            "(total-cost) ...) is supported");
  EXPECT_EQ(actionError("(clear ?r)", "(increase (total-cost) (+ (dist ?r ?r) 1))"),
            "U d.pddl:8:33: unsupported: arithmetic expressions ('+') in the amount of 'increase'");
  EXPECT_EQ(actionError("(clear ?r)", "(clear (dist ?r ?r))"),
            "U d.pddl:8:16: unsupported: function terms as arguments (object fluents) in predicate "
            "'clear'");

  const std::string p = "(define (problem p) (:domain d) (:objects r - room) ";
  EXPECT_EQ(problemError(p + "(:init (at 10 (at-robby r))) (:goal (and)))"),
            "U p.pddl:1:61: unsupported: timed initial literals ('(at 10 ...)')");
  EXPECT_EQ(problemError(p + "(:init) (:goal (and)) (:constraints (and)))"),
            "U p.pddl:1:76: unsupported: constraints (':constraints')");
  EXPECT_EQ(problemError(p + "(:init) (:goal (and)) (:metric maximize (total-cost)))"),
            "U p.pddl:1:84: unsupported: metric other than 'minimize (total-cost)'");
  EXPECT_EQ(problemError(p + "(:init) (:goal (and)) (:metric minimize (dist r r)))"),
            "U p.pddl:1:84: unsupported: metric other than 'minimize (total-cost)'");
  EXPECT_EQ(problemError(p + "(:init) (:goal (preference g (at-robby r))))"),
            "U p.pddl:1:69: unsupported: preferences ('preference')");
  EXPECT_EQ(problemError(p + "(:init) (:goal (and)) (:length (:serial 3)))"),
            "U p.pddl:1:76: unsupported: plan length hints (':length')");
}

TEST(PddlParserErrors, MetricNeedsTotalCost) {
  Domain d = parseDomain("(define (domain e) (:predicates (p)))", "e.pddl");
  try {
    parseProblem("(define (problem p) (:domain e) (:init) (:goal (p)) (:metric minimize (total-cost)))", "p.pddl", d);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "p.pddl:1:72: error: unknown function 'total-cost' (the domain does not declare it)");
  }
}

}  // namespace
}  // namespace asymov::pddl
