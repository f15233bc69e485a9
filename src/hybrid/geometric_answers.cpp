#include "hybrid/geometric_answers.hpp"

#include <algorithm>

namespace asymov::hybrid {

using motion::NodeId;
using Verdict = ActionAnswer::Verdict;

ActionAnswer moveTo(GeometricModel& model, const GeoState& s, int robotIndex, PositionId to, Rng* randomTarget) {
  ActionAnswer answer;
  const RobotAt at = s.robots[static_cast<std::size_t>(robotIndex)];
  std::vector<NodeId> targets = model.accessible(at.unit, at.node, to, s);
  targets.erase(std::remove(targets.begin(), targets.end(), at.node), targets.end());
  if (targets.empty()) {
    // Not connected when the position has nodes elsewhere in the roadmap (a merge may bring
    // one); otherwise none at all yet, or none can exist now.
    answer.verdict = model.anyNodeSatisfies(at.unit, to, s) ? Verdict::kNotConnected : Verdict::kNoNode;
    return answer;
  }
  if (randomTarget != nullptr && targets.size() > 1) {
    const NodeId pick[1] = {targets[randomTarget->below(targets.size())]};
    answer.path = model.findPath(at.unit, at.node, pick, s).path;
  }
  if (!answer.path) {
    MotionAnswer found = model.findPath(at.unit, at.node, targets, s);
    answer.path = std::move(found.path);
    answer.blockers = std::move(found.blockers);
  }
  if (!answer.path) {
    answer.verdict = Verdict::kBlocked;
    return answer;
  }
  answer.next = s;
  answer.next.robots[static_cast<std::size_t>(robotIndex)].node = answer.path->nodes.back();
  return answer;
}

ActionAnswer take(GeometricModel& model, const GeoState& s, int robotIndex, int objectIndex, EntityId composition) {
  ActionAnswer answer;
  const RobotAt at = s.robots[static_cast<std::size_t>(robotIndex)];
  const ObjectAt ob = s.objects[static_cast<std::size_t>(objectIndex)];
  const int g = model.graspAt(at.unit, at.node);
  if (g < 0 || ob.holder >= 0 || model.grasps()[static_cast<std::size_t>(g)].placement != ob.placement) {
    answer.verdict = Verdict::kMisplaced;
    return answer;
  }
  const GraspRecord& gr = model.grasps()[static_cast<std::size_t>(g)];
  if (gr.transitUnit != at.unit) {  // a node where the robot leaves what it holds
    answer.verdict = Verdict::kMisplaced;
    return answer;
  }
  if (model.unit(gr.transferUnit).entity != composition) {
    answer.verdict = Verdict::kMismatch;
    return answer;
  }
  if (const int above = model.restingOn(ob.placement, s); above >= 0) {
    answer.verdict = Verdict::kSupporting;
    answer.object = above;
    return answer;
  }
  answer.next = s;
  answer.next.robots[static_cast<std::size_t>(robotIndex)] = {gr.transferUnit, gr.transferNode};
  answer.next.objects[static_cast<std::size_t>(objectIndex)] = {-1, robotIndex, gr.grasp};
  answer.placement = ob.placement;
  answer.grasp = gr.grasp;
  if (!model.configurationFree(gr.transferUnit, gr.transferNode, answer.next)) answer.verdict = Verdict::kBlocked;
  return answer;
}

ActionAnswer leave(GeometricModel& model, const GeoState& s, int robotIndex, int objectIndex, PositionId at) {
  ActionAnswer answer;
  const RobotAt where = s.robots[static_cast<std::size_t>(robotIndex)];
  const int g = model.graspAt(where.unit, where.node);
  // A node where the robot leaves the object it took last (not one where it takes another).
  if (g < 0 || model.grasps()[static_cast<std::size_t>(g)].transferUnit != where.unit ||
      model.placements()[static_cast<std::size_t>(model.grasps()[static_cast<std::size_t>(g)].placement)].objectIndex !=
          objectIndex ||
      !model.placementSatisfies(model.grasps()[static_cast<std::size_t>(g)].placement, at) ||
      !model.supported(model.grasps()[static_cast<std::size_t>(g)].placement, s)) {
    answer.verdict = Verdict::kMisplaced;
    return answer;
  }
  const GraspRecord& gr = model.grasps()[static_cast<std::size_t>(g)];
  answer.next = s;
  answer.next.robots[static_cast<std::size_t>(robotIndex)] = {gr.transitUnit, gr.transitNode};
  answer.next.objects[static_cast<std::size_t>(objectIndex)] = {gr.placement, -1, -1};
  answer.placement = gr.placement;
  answer.grasp = gr.grasp;
  if (!model.placementFree(gr.placement, answer.next, robotIndex)) answer.verdict = Verdict::kBlocked;
  // Letting go, the robot takes its transit roadmap's configuration there (an arm's gripper
  // opens): it must be clear of the others too, the object it leaves touched only as its grasp
  // allows. The fine check of the trajectories found an opened finger in a block beside the place.
  else if (!model.configurationFree(gr.transitUnit, gr.transitNode, answer.next))
    answer.verdict = Verdict::kBlocked;
  return answer;
}

ActionAnswer appear(GeometricModel& model, const GeoState& s, task::StateView factsAfter) {
  ActionAnswer answer;
  answer.next = s;
  model.applyEffects(answer.next, factsAfter);
  for (std::size_t k = 0; k < answer.next.absent.size(); ++k) {
    if (s.absent[k] && !answer.next.absent[k] &&
        !model.placementFree(answer.next.objects[k].placement, answer.next, -1)) {
      answer.verdict = Verdict::kBlocked;
      answer.object = static_cast<int>(k);
      return answer;
    }
  }
  return answer;
}

}  // namespace asymov::hybrid
