// Adaptation (paper §5.4) and the replays it is made of: re-instantiating the position of a
// robot or an object (another node of the same symbolic position), and replaying what followed.
#include <algorithm>

#include "hybrid/action_applier.hpp"
#include "task/state_registry.hpp"

namespace asymov::hybrid {

using motion::NodeId;

// An action is blocked by `objects` (left where they rest by earlier decompositions) and `robots`
// (where their last motions left them). Re-instantiates each blocker in turn to another node of
// the same position (an object: the motion of its holder before it was put down, so that it
// rests elsewhere; a robot: its last motion), replays what followed, and tries the action again.
std::optional<Reached> ActionApplier::adaptBlockers(const History& history, const GeoState& geo,
                                                    const std::vector<int>& objects, const std::vector<int>& robots,
                                                    const Retry& retry, ActionEvaluation& eval) {
  auto retried = [&](const Reached& adapted) -> std::optional<Reached> {
    ActionEvaluation ev;
    auto done = retry(adapted, ev);
    if (done) {
      ++stats_.adaptations;
      eval = ev;
    }
    return done;
  };
  for (int k : objects) {
    const ObjectAt& o = geo.objects[static_cast<std::size_t>(k)];
    if (o.placement < 0) continue;
    // The decomposition that left it there, and the motion of its robot before it.
    int d = -1;
    for (int i = static_cast<int>(history.size()) - 1; i >= 0; --i) {
      const Step& st = *history[static_cast<std::size_t>(i)];
      if (st.kind == ActionKind::kDecomposition && st.placement == o.placement) {
        d = i;
        break;
      }
    }
    if (d < 0) continue;
    const PositionId po = history[static_cast<std::size_t>(d)]->position;
    const int holder = history[static_cast<std::size_t>(d)]->robotIndex;
    History prefix(history.begin(), history.begin() + d + 1);
    auto accept = [&, po](int u, NodeId n) {
      const int g = model_.graspAt(u, n);
      return g >= 0 && model_.grasps()[static_cast<std::size_t>(g)].placement != o.placement &&
             model_.placementSatisfies(model_.grasps()[static_cast<std::size_t>(g)].placement, po);
    };
    // Re-instantiate within the prefix up to the decomposition, then replay what follows.
    auto re = reinstantiate(prefix, holder, accept);
    if (!re) continue;
    std::optional<Reached> whole = std::move(re);
    for (std::size_t i = static_cast<std::size_t>(d) + 1; i < history.size() && whole; ++i) {
      ActionEvaluation ev;
      whole = apply(whole->history, whole->geo, whole->facts, history[i]->op, ev, false);
    }
    if (!whole) continue;
    if (auto done = retried(*whole)) return done;
  }
  for (int j : robots) {
    auto accept = [](int, NodeId) { return true; };
    auto re = reinstantiate(history, j, accept);
    if (!re) continue;
    if (auto done = retried(*re)) return done;
  }
  return std::nullopt;
}

std::optional<Reached> ActionApplier::reinstantiate(const History& history, int robotIndex, const Accept& accept,
                                                    bool* noCandidate, Blockers* blockers) {
  if (noCandidate) *noCandidate = true;
  // The last motion of the robot (what it did since, a place or a pick, is replayed and
  // validated again after it).
  int k = -1;
  for (int i = static_cast<int>(history.size()) - 1; i >= 0 && k < 0; --i) {
    const Step& st = *history[static_cast<std::size_t>(i)];
    if (st.robotIndex == robotIndex && st.kind == ActionKind::kMotion) k = i;
  }
  if (k < 0) return std::nullopt;
  const Step& st = *history[static_cast<std::size_t>(k)];
  const RobotAt start = st.before.robots[static_cast<std::size_t>(robotIndex)];
  std::vector<NodeId> alternatives = model_.accessible(start.unit, start.node, st.position, st.before);
  const NodeId current = st.path.nodes.back();
  std::vector<NodeId> candidates;
  for (NodeId n : alternatives)
    if (n != current && n != start.node && accept(start.unit, n)) candidates.push_back(n);
  if (candidates.empty()) return std::nullopt;
  if (noCandidate) *noCandidate = false;
  // A seeded random choice among them, nearest to the start first for half of the picks.
  const auto& space = *model_.unit(start.unit).space;
  const motion::Config& from = model_.config(start.unit, start.node);
  std::vector<std::pair<double, NodeId>> byDistance;
  byDistance.reserve(candidates.size());
  for (NodeId n : candidates) byDistance.emplace_back(space.distance(from, model_.config(start.unit, n)), n);
  std::sort(byDistance.begin(), byDistance.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t i = 0; i < candidates.size(); ++i) candidates[i] = byDistance[i].second;
  std::vector<NodeId> tries;
  for (std::size_t i = 0; i < candidates.size() && tries.size() < options_.adaptationAlternatives; ++i) {
    std::size_t j = rng_.bernoulli(0.5) ? i : i + rng_.below(candidates.size() - i);
    std::swap(candidates[i], candidates[j]);
    tries.push_back(candidates[i]);
  }
  for (NodeId n : tries) {
    auto r = replayFrom(history, static_cast<std::size_t>(k), n, blockers);
    if (r) return r;
  }
  // The motion as the last step instead, among where everything else now is: what stood in its
  // way when it was made may have moved since.
  if (static_cast<std::size_t>(k) + 1 < history.size())
    if (auto r = replayMovedLast(history, static_cast<std::size_t>(k), candidates, blockers)) return r;
  return std::nullopt;
}

std::optional<Reached> ActionApplier::replayFrom(const History& history, std::size_t k, NodeId target,
                                                 Blockers* blockers) {
  Reached cur = prefixOf(history, k);
  {
    const Step& st = *history[k];
    const RobotAt at = cur.geo.robots[static_cast<std::size_t>(st.robotIndex)];
    const NodeId targets[1] = {target};
    auto path = pathAvoiding(at, targets, cur.geo, blockers);
    if (!path) return std::nullopt;
    appendMotion(cur, st, std::move(*path));
  }
  for (std::size_t i = k + 1; i < history.size(); ++i) {
    if (!reapply(cur, *history[i])) return std::nullopt;
  }
  return cur;
}

bool ActionApplier::reapply(Reached& cur, const Step& st) {
  if (st.kind == ActionKind::kMotion && st.robotIndex >= 0 && !st.path.nodes.empty()) {
    // Keep the same target node when it is still reachable and free.
    const RobotAt at = cur.geo.robots[static_cast<std::size_t>(st.robotIndex)];
    const NodeId want = st.path.nodes.back();
    const NodeId targets[1] = {want};
    if (at.unit == st.path.unit && want != at.node && model_.unit(at.unit).roadmap->sameComponent(at.node, want) &&
        model_.nodeSatisfies(at.unit, want, st.position, cur.geo)) {
      auto path = model_.findPath(at.unit, at.node, targets, cur.geo).path;
      if (path) {
        appendMotion(cur, st, std::move(*path));
        return true;
      }
    }
  }
  ActionEvaluation ev;
  auto next = apply(cur.history, cur.geo, cur.facts, st.op, ev, false);
  if (!next) return false;
  cur = std::move(*next);
  return true;
}

std::optional<Reached> ActionApplier::replayMovedLast(const History& history, std::size_t k,
                                                      std::span<const NodeId> targets, Blockers* blockers) {
  const task::Task& task = problem_.task;
  const Step& moved = *history[k];
  for (std::size_t i = k + 1; i < history.size(); ++i)
    if (history[i]->robotIndex == moved.robotIndex) return std::nullopt;
  Reached cur = prefixOf(history, k);
  for (std::size_t i = k + 1; i < history.size(); ++i) {
    if (!task::StateView(cur.facts).containsAll(task.preconditions(history[i]->op))) return std::nullopt;
    if (!reapply(cur, *history[i])) return std::nullopt;
  }
  if (!task::StateView(cur.facts).containsAll(task.preconditions(moved.op))) return std::nullopt;
  const RobotAt at = cur.geo.robots[static_cast<std::size_t>(moved.robotIndex)];
  auto path = pathAvoiding(at, targets, cur.geo, blockers);
  if (!path) return std::nullopt;
  appendMotion(cur, moved, std::move(*path));
  return cur;
}

Reached ActionApplier::prefixOf(const History& history, std::size_t k) const {
  Reached cur;
  cur.history.assign(history.begin(), history.begin() + static_cast<std::ptrdiff_t>(k));
  cur.geo = history[k]->before;
  cur.facts = k > 0 ? history[k - 1]->factsAfter : initialFacts_;
  return cur;
}

std::optional<MotionPath> ActionApplier::pathAvoiding(const RobotAt& at, std::span<const NodeId> targets,
                                                      const GeoState& geo, Blockers* blockers) {
  MotionAnswer answer = model_.findPath(at.unit, at.node, targets, geo);
  if (blockers) blockers->add(answer.blockers);
  return std::move(answer.path);
}

void ActionApplier::appendMotion(Reached& cur, const Step& st, MotionPath path) {
  Step s2 = st;
  s2.before = cur.geo;
  cur.geo.robots[static_cast<std::size_t>(st.robotIndex)].node = path.nodes.back();
  s2.path = std::move(path);
  std::vector<std::uint64_t> facts(cur.facts.size(), 0);
  task::applyOperator(problem_.task, st.op, task::StateView(cur.facts), facts);
  s2.factsAfter = facts;
  cur.facts = std::move(facts);
  model_.applyEffects(cur.geo, task::StateView(cur.facts));
  cur.history.push_back(std::make_shared<const Step>(std::move(s2)));
}

}  // namespace asymov::hybrid
