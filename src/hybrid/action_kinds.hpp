#pragma once
// What an action does geometrically, derived from the `on` facts it deletes and adds (paper §3):
// goto, pick and place are not hard-coded. For each grounded operator:
//   - no `on` fact changes                                   -> symbolic
//   - deletes (on e p1), adds (on e p2)                       -> motion of e from p1 to p2
//   - deletes (on r pr) and (on o po), adds (on c pc),
//     with (compose r o c) in the problem                     -> composition (r takes o: c)
//   - deletes (on c pc), adds (on r pr) and (on o po),
//     with (compose r o c)                                    -> decomposition (c puts o down)
// Anything else that touches `on` (a conditional `on` effect, two entities moving at once, a
// composition that the problem does not declare) is an input error naming the action.
#include <string>
#include <vector>

#include "hybrid/action_kind.hpp"
#include "pddl/ast.hpp"
#include "task/task.hpp"

namespace asymov::hybrid {


// Entities and positions are object indices of the Task (Task::objectNames()).
struct ActionGeometry {
  ActionKind kind = ActionKind::kSymbolic;
  // Motion: `entity` moves from `from` to `to`.
  int entity = -1, from = -1, to = -1;
  // Composition and decomposition: robot `robot` at `robotPosition`, object `object` at
  // `objectPosition`, the composed robot `composed` at `composedPosition`.
  int robot = -1, object = -1, composed = -1;
  int robotPosition = -1, objectPosition = -1, composedPosition = -1;
};

// A (compose r o c) fact of the problem, by object index.
struct Composition {
  int robot = -1, object = -1, composed = -1;
};

// The (compose ...) facts of the problem's init, as object indices of `task`.
std::vector<Composition> compositionsOf(const pddl::Problem& problem, const task::Task& task);

// One entry per operator of `task`. `domain` gives the source location of a faulty action.
// Throws InputError when an action's `on` effects fit none of the kinds.
std::vector<ActionGeometry> classifyActions(const task::Task& task, const pddl::Domain& domain,
                                            const std::vector<Composition>& compositions);

}  // namespace asymov::hybrid
