#pragma once
// Parser for PDDL 2.1 domains and problems (the STRIPS/ADL subset plus action costs).
//
// Supported requirements: :strips :typing :negative-preconditions :disjunctive-preconditions
// :equality :existential-preconditions :universal-preconditions :quantified-preconditions
// :conditional-effects :adl :action-costs. Anything else (durative actions, numeric fluents,
// derived predicates, preferences, constraints, ...) is rejected with
// "file:line:col: unsupported: <what>".
//
// Every syntax or semantic error throws asymov::InputError naming file, line and column:
// unbalanced parentheses, unknown predicate/type/object/constant, wrong arity, unbound
// variable, argument of the wrong type, a problem for another domain, a missing file.
// Nothing else is thrown, whatever the input; expressions may nest at most kMaxNesting
// (lexer.hpp) deep.
//
// What the tree holds, beyond ast.hpp:
// - Domain::requirements: the declared ones, then those they imply (:adl gives the ADL ones,
//   :quantified-preconditions the existential and universal ones); none declared means
//   {"strips"}. Like Fast Downward and VAL, the parser does not insist that a construct's
//   requirement be declared; it only rejects requirements and constructs it does not support.
// - Types: a type may be declared more than once (its parents are merged) and a type used only
//   as a parent is declared implicitly under "object". A TypedName whose type is "object"
//   (alone or inside "either") has an empty type list.
// - Problem::objects leaves out objects that repeat a domain constant with the same type.
// - Problem::init leaves out negative literals, which only restate the closed world;
//   Problem::initValues includes (= (total-cost) 0) when the file gives it.
// - Locations: declarations (types, predicates, functions, actions, typed names, terms) point at
//   their name; Condition::where and Effect::where at their '('; Atom::where at the predicate
//   (or function) name; FunctionValue::where at the '='.
#include <string>
#include <string_view>

#include "pddl/ast.hpp"

namespace asymov::pddl {

// `file` is used in error messages only.
Domain parseDomain(std::string_view text, const std::string& file);
Problem parseProblem(std::string_view text, const std::string& file, const Domain& domain);

// Read the file, then parse; a file that cannot be read is an InputError naming it.
Domain parseDomainFile(const std::string& path);
Problem parseProblemFile(const std::string& path, const Domain& domain);

}  // namespace asymov::pddl
