#include "motion/k_prm.hpp"

#include <stdexcept>

namespace asymov::motion {

KNearestPrm::KNearestPrm(Roadmap& roadmap, MotionValidator& validator, std::unique_ptr<Sampler> sampler,
                         GrowerOptions options, KNearestOptions knn)
    : RoadmapGrower(roadmap, validator, std::move(sampler), std::move(options)), knn_(knn) {
  if (knn_.k == 0) throw std::invalid_argument("k-nearest PRM: k must be at least 1");
}

void KNearestPrm::doStep(GrowthStats& stats) {
  if (!drawFreeSample(sample_, stats)) return;
  Roadmap& map = roadmap();
  // Neighbours are found before the node is added, so the node is not its own neighbour.
  const auto near = map.nearestNodes(sample_, knn_.k);
  const NodeId n = addNode(sample_, NodeRole::kSample, stats);
  for (const auto& nb : near) {
    if (nb.distance > options().maxConnectionDistance) break;
    if (map.node(nb.node).role == NodeRole::kApproach) continue;  // joined along its way only
    if (!knn_.connectWithinComponent && map.sameComponent(n, nb.node)) continue;
    tryConnect(n, nb.node, stats);
  }
}

}  // namespace asymov::motion
