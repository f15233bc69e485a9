#pragma once
// Visibility PRM (Siméon, Laumond and Nissoux 2000): a free sample that sees no guard becomes a
// guard (a new component); one that sees guards of two or more components becomes a connector
// joined to one visible guard of each (merging them); one that sees a single component is
// dropped. The roadmap stays small, and the rate of dropped samples estimates how much of the
// free space is already covered. Nodes added by addConfiguration count as guards. Optionally
// a share of the samples is drawn around the guards of each component (VisibilityOptions),
// which finds the way out of a narrow passage once a guard has been placed in it. A sample that
// sees one component only is still kept when it closes a useful cycle (GrowerOptions).
#include <span>
#include <string>
#include <vector>

#include "motion/roadmap_grower.hpp"

namespace asymov::motion {

struct VisibilityOptions {
  // Share of the steps that sample around a guard instead of asking the sampler: a random
  // component with guards is picked (uniformly, so small components such as a lone guard in a
  // narrow passage get as much attention as big ones), then one of its guards, and a
  // configuration drawn around it (normal, standard deviation expandSigma in metric units).
  // Never with a constrained sampler (Sampler::constrained()).
  double expandFraction = 0.2;
  double expandSigma = 0.3;
};

class VisibilityPrm final : public RoadmapGrower {
 public:
  VisibilityPrm(Roadmap& roadmap, MotionValidator& validator, std::unique_ptr<Sampler> sampler = nullptr,
                GrowerOptions options = {}, VisibilityOptions visibility = {});

  std::string name() const override { return "visibility-prm"; }

  // Samples dropped because they saw a single component, since construction.
  std::uint64_t rejectedSamples() const { return rejected_; }
  // The guards, in creation order.
  const std::vector<NodeId>& guards() {
    refreshGuards();
    return guards_;
  }

 protected:
  void doStep(GrowthStats& stats) override;

 private:
  // Picks up guards and specific nodes added to the roadmap since the last call (by this or
  // any other grower).
  void refreshGuards();
  bool drawExpansion(Config& out, GrowthStats& stats);
  // A sample that sees a single component: joined to two of its guards when the roadmap's path
  // between them is long (GrowerOptions::usefulCycleFactor). Whether it was.
  bool closeCycle(GrowthStats& stats);
  // The current sample as a connector joined to each of `guards`.
  void addConnector(std::span<const NodeId> guards, GrowthStats& stats);

  std::vector<NodeId> guards_;
  std::size_t scannedNodes_ = 0;
  std::uint64_t rejected_ = 0;
  Config sample_;
  struct Candidate {
    double distance;
    NodeId guard;
  };
  std::vector<Candidate> candidates_;
  std::vector<std::pair<ComponentId, NodeId>> visible_;
  VisibilityOptions visibility_;
  std::vector<ComponentId> guardComponents_;
  std::vector<NodeId> componentGuards_;
};

}  // namespace asymov::motion
