#pragma once
// The hybrid search's fixed tuning constants, in one place. The tunable parameters are
// PlannerOptions (hybrid/options.hpp); these are the shapes of its formulas, measured once on
// the forklift examples and kept: changing one changes the plans of every seed.
#include <cstddef>
#include <limits>

namespace asymov::hybrid::tuning {

// Heuristic value of a dead end (no relaxed plan): far above any real value, still summable.
inline constexpr int kDeadEnd = std::numeric_limits<int>::max() / 4;
// Score distance given to a dead-end state or a learning action from a dead end, in the
// softmin choices (exp(-50) is as good as never, without being zero).
inline constexpr double kDeadEndScore = 50.0;
// State selection (softmin over the front by heuristic): every state not left keeps this weight
// on top of exp(-(h - best)), so that no state of the front is ever out of reach.
inline constexpr double kStateSelectionFloor = 0.02;
// Picking a woken state (one whose pending action a merge put back) before the softmin: each
// try succeeds with this probability.
inline constexpr double kWokenStateProbability = 0.5;
// A blocked action is evaluated again once the roadmaps' connectivity version has moved on by
// this much.
inline constexpr unsigned kBlockedRetryVersions = 64;

// The cost of a learning action: 1 + kFailureCost * (1 - success rate)
//   + min(kWorkCostCap, checks per call / PlannerOptions::learningChecksScale)
//   + min(kRepeatCostCap, kRepeatCostPerCall * calls).
inline constexpr double kFailureCost = 2.0;
inline constexpr double kWorkCostCap = 2.0;
inline constexpr double kRepeatCostPerCall = 0.02;
inline constexpr double kRepeatCostCap = 3.0;
// The weight of a learning unit when a learning action draws one:
//   (kUnitWeightBase + success rate) / (1 + kUnitWeightDecay * calls).
inline constexpr double kUnitWeightBase = 0.5;
inline constexpr double kUnitWeightDecay = 0.05;
// Penalty of an action leading to another geometric variant of facts reached c times:
// min(revisitPenalty, kVariantPenalty * log2(1 + c)).
inline constexpr double kVariantPenalty = 0.5;

// The hybrid heuristic adds what blocked actions need (requirements) in at most this many rounds
// of relaxed plans.
inline constexpr int kRequirementRounds = 3;
// A goal state whose plan cannot be certified is left and the search goes on, at most this many
// times; then the first plan found is returned, not certified.
inline constexpr std::size_t kMaxRejectedGoals = 5;
// Replays of a plan whose motion crosses an edge that cannot be certified, before giving up.
inline constexpr int kCertificationReplays = 3;

// IK tries (each with its random restarts) for a grasp of an object where it rests, when the
// robot's solver is not in closed form: an arm's IK from random starts may miss, or land in a
// configuration that collides with the static world, and the object's initial placement gets
// its grasp nodes once.
inline constexpr int kGraspIkAttempts = 8;
// Of those, how many start from the grasp configurations found at the nearest placements
// (GeometricModel::graspSeeds) before random starts.
inline constexpr int kGraspIkSeeds = 2;

}  // namespace asymov::hybrid::tuning
