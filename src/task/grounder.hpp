#pragma once
// Grounding: from a parsed domain and problem to the propositional Task (task.hpp).
//
// Steps: normalise the ADL conditions and effects (negation normal form, quantifiers expanded
// over the objects of their type, disjunctive preconditions split into several operators,
// existential preconditions turned into extra parameters, negative literals compiled into
// complement facts), find the relaxed-reachable atoms and operators by a fixpoint over the
// normalised schemas, compile static facts away, and number what is left.
//
// What the resulting task looks like (see normalize.hpp, ground_reach.hpp for the how):
//   - a complement fact "(not p)" exists only for atoms p that some precondition, effect
//     condition or goal uses negatively and that can become true; every effect on p keeps it in
//     step, and its initial value is the opposite of p's;
//   - facts that are true initially and that no reachable effect deletes are compiled away like
//     static ones, and so are preconditions on them; operators whose effects change nothing are
//     dropped, and identical operators (same name, preconditions and effects) kept once;
//   - a disjunctive goal becomes one internal fact reached by internal zero-cost operators (schema
//     -1), one per disjunct; a goal that is a single conjunction (also after expanding universal
//     quantifiers) stays a plain set of facts;
//   - when the goal is unreachable, the task's goal still names the unreachable atoms (facts no
//     operator reaches), so that a search on it fails too.
#include <cstdint>
#include <string>
#include <vector>

#include "pddl/ast.hpp"
#include "task/task.hpp"

namespace asymov::task {

struct GroundingResult {
  Task task;
  // False when some goal atom (or every disjunct of a disjunctive goal) cannot be reached even
  // in the delete relaxation: the problem is then proven unsolvable.
  bool goalReachable = true;
  // The goal atoms found unreachable, as "(pred a b)", for the message to the user.
  std::vector<std::string> unreachableGoals;
  // Statistics.
  std::int64_t reachableAtoms = 0;  // including static ones
  std::int64_t staticAtoms = 0;
  std::int64_t groundedOperators = 0;  // reachable operators kept in the task
};

// Throws InputError for problems only visible at grounding (for example an increase of
// total-cost by a function value that the init does not define).
GroundingResult ground(const pddl::Domain& domain, const pddl::Problem& problem);

}  // namespace asymov::task
