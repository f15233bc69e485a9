#pragma once
// Nearest-neighbour index over roadmap nodes, in the space's metric. Backed by OMPL's GNAT
// (kept out of this header). Results are sorted by distance, ties by node index, so they do
// not depend on the tree's internal (randomised) layout.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "motion/config_space.hpp"

namespace asymov::motion {

class NearestNeighborIndex {
 public:
  struct Hit {
    std::int32_t item;
    double distance;
  };
  // `configOf(item)` returns the configuration of an item added to the index; it must stay
  // valid (the roadmap's node storage).
  NearestNeighborIndex(const ConfigurationSpace& space, std::function<const Config&(std::int32_t)> configOf);
  ~NearestNeighborIndex();
  NearestNeighborIndex(const NearestNeighborIndex&) = delete;
  NearestNeighborIndex& operator=(const NearestNeighborIndex&) = delete;

  void add(std::int32_t item);
  std::size_t size() const;
  // The k items nearest to q.
  std::vector<Hit> nearestK(const Config& q, std::size_t k) const;
  // Every item within `radius` of q.
  std::vector<Hit> withinRadius(const Config& q, double radius) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asymov::motion
