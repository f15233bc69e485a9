#pragma once
// The hybrid search's own data, shared by its parts (internal to src/hybrid): the steps of a
// state's history with their geometry, and what a sequence of actions reached.
#include <cstdint>
#include <memory>
#include <vector>

#include "hybrid/action_kind.hpp"
#include "hybrid/geometric_model.hpp"
#include "task/task.hpp"

namespace asymov::hybrid {

// One action of a state's history, with its geometry.
struct Step {
  task::OperatorId op;
  ActionKind kind = ActionKind::kSymbolic;
  int robotIndex = -1;
  int position = -1;   // motion: the target position; decomposition: the object's position
  MotionPath path;     // motion
  int placement = -1;  // composition: taken from; decomposition: left at
  int grasp = -1;
  GeoState before;
  std::vector<std::uint64_t> factsAfter;
};

// A state's history: its steps are shared, never changed once made (a replay makes new ones).
using History = std::vector<std::shared_ptr<const Step>>;

// What a sequence of actions reached: the history, the facts and geometric state after it, and
// the cost of its last action.
struct Reached {
  History history;
  GeoState geo;
  std::vector<std::uint64_t> facts;
  double cost = 0.0;
};

}  // namespace asymov::hybrid
