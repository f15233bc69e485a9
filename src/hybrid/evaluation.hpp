#pragma once
// One action evaluated in one hybrid state: applicable (with its cost), pending on a roadmap
// merge, blocked (by other robots or objects: named), or invalid.
#include <string>
#include <vector>

namespace asymov::hybrid {

struct ActionEvaluation {
  enum class Status { kApplicable, kPending, kBlocked, kInvalid };
  Status status = Status::kInvalid;
  double cost = 0.0;
  std::string why;  // pending / blocked: what stands in the way
  // blocked: the robots (World::robotIds() indices) and objects (World::objectIds() indices)
  // found in the way
  std::vector<int> blockingRobots, blockingObjects;
};

}  // namespace asymov::hybrid
