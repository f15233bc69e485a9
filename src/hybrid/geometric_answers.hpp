#pragma once
// The search's questions about one action in one geometric state, one per kind of action, asked
// of the geometric model: can robot r go to position p from where it is (moveTo), take object k
// where it rests (take), leave it satisfying a position (leave), can a purely symbolic action's
// effects bring an object back (appear)? Each answer says whether the action can be done, and
// then what it does (the path, where the robot and the object are after it), or else what
// stands in the way. They are built from the model's finer queries (accessible, findPath,
// configurationFree, placementFree), which adaptation and the heuristic ask directly.
#include <optional>

#include "core/rng.hpp"
#include "hybrid/geometric_model.hpp"

namespace asymov::hybrid {

struct ActionAnswer {
  enum class Verdict {
    kFree,          // it can be done: `next` (and `path` for a motion) say how
    kNotConnected,  // motion: no node of the target position where the robot is, some elsewhere
    kNoNode,        // motion: no node of the target position anywhere yet
    kMisplaced,     // pick: the node grasps nothing of the object where it rests; place: the node
                    // leaves nothing where the position wants it
    kMismatch,      // pick: the grasp's transfer roadmap belongs to another composition
    kSupporting,    // pick: another object rests on it (`object`); it cannot be taken first
    kBlocked,       // in the way: `blockers` (motion), the robot where it takes the object (pick),
                    // the placement (place), an object that would come back on something (symbolic)
  };
  Verdict verdict = Verdict::kFree;
  bool free() const { return verdict == Verdict::kFree; }
  GeoState next;                   // the state after the action (kFree)
  std::optional<MotionPath> path;  // motion: the validated path
  int placement = -1;              // pick: where the object rested; place: where it rests now
  int grasp = -1;                  // pick and place: the grasp (index into the world's grasps)
  int object = -1;                 // symbolic: the object (index into World::objectIds()) in the way;
                                   // pick (kSupporting): the object resting on it
  Blockers blockers;               // motion: what blocked every path
};

// Robot `robotIndex` goes from where it is in s to a node of position `to` in the component of
// its node (the accessibility list, its own node left out): the cheapest valid path, or, with
// `randomTarget`, first a path to one of those nodes drawn from it.
ActionAnswer moveTo(GeometricModel& model, const GeoState& s, int robotIndex, PositionId to,
                    Rng* randomTarget = nullptr);
// Robot `robotIndex` takes object `objectIndex` where it rests: its node must be a
// grasp∩placement node of that placement, whose transfer roadmap belongs to `composition`, and
// nothing may rest on it.
ActionAnswer take(GeometricModel& model, const GeoState& s, int robotIndex, int objectIndex, EntityId composition);
// The composed robot `robotIndex` leaves the object `objectIndex` it holds, satisfying the
// object position `at`: its node's placement must satisfy it, be free of the others and, on a
// movable object, have that object resting where the placement needs it.
ActionAnswer leave(GeometricModel& model, const GeoState& s, int robotIndex, int objectIndex, PositionId at);
// A purely symbolic action whose effects (links) lead from s to `factsAfter`: no object that
// comes back may come back on something.
ActionAnswer appear(GeometricModel& model, const GeoState& s, task::StateView factsAfter);

}  // namespace asymov::hybrid
