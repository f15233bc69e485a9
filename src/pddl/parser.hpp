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
