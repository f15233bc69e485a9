#pragma once
// k-nearest PRM (Kavraki et al. 1996): every free sample becomes a node and is joined to those
// of its k nearest nodes (within maxConnectionDistance) that it can reach by a valid local path.
// Denser than the visibility PRM, with shorter paths, at the price of more collision checks.
#include <string>

#include "motion/roadmap_grower.hpp"

namespace asymov::motion {

struct KNearestOptions {
  std::size_t k = 10;
  // Also try neighbours that are already in the sample's component (makes cycles, hence
  // shorter paths); when false only edges that merge components are tried.
  bool connectWithinComponent = true;
};

class KNearestPrm final : public RoadmapGrower {
 public:
  KNearestPrm(Roadmap& roadmap, MotionValidator& validator, std::unique_ptr<Sampler> sampler = nullptr,
              GrowerOptions options = {}, KNearestOptions knn = {});

  std::string name() const override { return "k-nearest-prm"; }
  const KNearestOptions& knnOptions() const { return knn_; }

 protected:
  void doStep(GrowthStats& stats) override;

 private:
  KNearestOptions knn_;
  Config sample_;
};

}  // namespace asymov::motion
