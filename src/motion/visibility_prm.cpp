#include "motion/visibility_prm.hpp"

#include <algorithm>
#include <stdexcept>

namespace asymov::motion {

VisibilityPrm::VisibilityPrm(Roadmap& roadmap, MotionValidator& validator, std::unique_ptr<Sampler> sampler,
                             GrowerOptions options, VisibilityOptions visibility)
    : RoadmapGrower(roadmap, validator, std::move(sampler), std::move(options)), visibility_(visibility) {
  if (!(visibility_.expandFraction >= 0.0 && visibility_.expandFraction <= 1.0))
    throw std::invalid_argument("visibility PRM: expandFraction must be in [0, 1]");
  if (!(visibility_.expandSigma > 0.0)) throw std::invalid_argument("visibility PRM: expandSigma must be positive");
}

bool VisibilityPrm::drawExpansion(Config& out, GrowthStats& stats) {
  const Roadmap& map = roadmap();
  guardComponents_.clear();
  for (NodeId g : guards_) {
    const ComponentId c = map.componentOf(g);
    if (std::find(guardComponents_.begin(), guardComponents_.end(), c) == guardComponents_.end())
      guardComponents_.push_back(c);
  }
  if (guardComponents_.empty()) return drawFreeSample(out, stats);
  // Components in order of first guard: deterministic.
  const ComponentId c = guardComponents_[rng().below(guardComponents_.size())];
  componentGuards_.clear();
  for (NodeId g : guards_)
    if (map.componentOf(g) == c) componentGuards_.push_back(g);
  const NodeId around = componentGuards_[rng().below(componentGuards_.size())];
  map.space().sampleGaussian(rng(), map.config(around), visibility_.expandSigma, out);
  if (!validator().isValid(out)) return false;
  ++stats.samplesFree;
  return true;
}

void VisibilityPrm::refreshGuards() {
  const Roadmap& map = roadmap();
  for (; scannedNodes_ < map.nodeCount(); ++scannedNodes_) {
    const NodeId n(static_cast<std::int32_t>(scannedNodes_));
    const NodeRole role = map.node(n).role;
    if (role == NodeRole::kGuard || role == NodeRole::kSpecific) guards_.push_back(n);
  }
}

void VisibilityPrm::doStep(GrowthStats& stats) {
  refreshGuards();
  const bool expand =
      visibility_.expandFraction > 0.0 && !sampler().constrained() && rng().bernoulli(visibility_.expandFraction);
  if (!(expand ? drawExpansion(sample_, stats) : drawFreeSample(sample_, stats))) return;
  Roadmap& map = roadmap();
  const ConfigurationSpace& space = map.space();
  const double maxDist = options().maxConnectionDistance;

  // Nearest guards first: they are the most likely to be visible.
  candidates_.clear();
  for (NodeId g : guards_) {
    const double d = space.distance(sample_, map.config(g));
    if (d <= maxDist) candidates_.push_back({d, g});
  }
  std::sort(candidates_.begin(), candidates_.end(), [](const Candidate& a, const Candidate& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.guard < b.guard;
  });

  // One visible guard per component is enough.
  visible_.clear();
  for (const Candidate& c : candidates_) {
    const ComponentId comp = map.componentOf(c.guard);
    const bool seen = std::any_of(visible_.begin(), visible_.end(), [&](const auto& v) { return v.first == comp; });
    if (seen) continue;
    ++stats.connectionAttempts;
    if (validator().checkMotion(sample_, map.config(c.guard))) visible_.emplace_back(comp, c.guard);
  }

  if (visible_.empty()) {
    addNode(sample_, NodeRole::kGuard, stats);  // picked up as a guard by the next refresh
    return;
  }
  if (visible_.size() == 1) {
    if (!closeCycle(stats)) ++rejected_;
    return;
  }
  // With a certifier, a guard is joined only through a certified local path.
  if (options().certifier) {
    std::erase_if(visible_, [&](const auto& v) { return !certified(sample_, map.config(v.second), stats); });
    if (visible_.size() < 2) {
      ++rejected_;
      return;
    }
  }
  std::vector<NodeId> guards;
  for (const auto& v : visible_) guards.push_back(v.second);
  addConnector(guards, stats);
}

void VisibilityPrm::addConnector(std::span<const NodeId> guards, GrowthStats& stats) {
  Roadmap& map = roadmap();
  const NodeId connector = addNode(sample_, NodeRole::kConnector, stats);
  for (NodeId g : guards) {
    const std::size_t before = map.edgeCount();
    map.addEdge(connector, g, map.space().distance(sample_, map.config(g)));
    stats.edgesAdded += map.edgeCount() - before;
  }
}

bool VisibilityPrm::closeCycle(GrowthStats& stats) {
  if (options().usefulCycleFactor <= 0.0) return false;
  Roadmap& map = roadmap();
  const ConfigurationSpace& space = map.space();
  const auto [comp, g1] = visible_.front();
  const double d1 = space.distance(sample_, map.config(g1));
  std::size_t tried = 0;
  for (const Candidate& c : candidates_) {
    if (c.guard == g1 || map.componentOf(c.guard) != comp) continue;
    if (tried++ >= options().usefulCycleAttempts) break;
    if (!usefulCycle(g1, c.guard, d1 + c.distance)) continue;
    ++stats.connectionAttempts;
    if (!validator().checkMotion(sample_, map.config(c.guard))) continue;
    if (options().certifier &&
        (!certified(sample_, map.config(g1), stats) || !certified(sample_, map.config(c.guard), stats)))
      continue;
    const NodeId pair[2] = {g1, c.guard};
    addConnector(pair, stats);
    return true;
  }
  return false;
}

}  // namespace asymov::motion
