// The only translation unit of asymov_motion that includes OMPL.
#include "motion/nearest_neighbors.hpp"

#include <ompl/datastructures/NearestNeighborsGNAT.h>

#include <algorithm>

namespace asymov::motion {

namespace {
// The GNAT compares items only; the query configuration travels as this sentinel item.
constexpr std::int32_t kQueryItem = -1;
// Below this size a linear scan is faster than the tree and exactly as deterministic.
constexpr std::size_t kLinearScanBelow = 24;
}  // namespace

struct NearestNeighborIndex::Impl {
  const ConfigurationSpace* space;
  std::function<const Config&(std::int32_t)> configOf;
  mutable const Config* query = nullptr;
  std::vector<std::int32_t> items;
  ompl::NearestNeighborsGNAT<std::int32_t> gnat;

  const Config& resolve(std::int32_t item) const { return item == kQueryItem ? *query : configOf(item); }

  std::vector<Hit> finish(const Config& q, const std::vector<std::int32_t>& found) const {
    std::vector<Hit> hits;
    hits.reserve(found.size());
    for (std::int32_t i : found) hits.push_back({i, space->distance(q, configOf(i))});
    std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) {
      return a.distance != b.distance ? a.distance < b.distance : a.item < b.item;
    });
    return hits;
  }
};

NearestNeighborIndex::NearestNeighborIndex(const ConfigurationSpace& space,
                                           std::function<const Config&(std::int32_t)> configOf)
    : impl_(std::make_unique<Impl>()) {
  impl_->space = &space;
  impl_->configOf = std::move(configOf);
  Impl* impl = impl_.get();
  impl_->gnat.setDistanceFunction([impl](const std::int32_t& a, const std::int32_t& b) {
    return impl->space->distance(impl->resolve(a), impl->resolve(b));
  });
}

NearestNeighborIndex::~NearestNeighborIndex() = default;

void NearestNeighborIndex::add(std::int32_t item) {
  impl_->items.push_back(item);
  impl_->gnat.add(item);
}

std::size_t NearestNeighborIndex::size() const { return impl_->items.size(); }

std::vector<NearestNeighborIndex::Hit> NearestNeighborIndex::nearestK(const Config& q, std::size_t k) const {
  if (k == 0 || impl_->items.empty()) return {};
  if (impl_->items.size() < kLinearScanBelow) {
    std::vector<Hit> hits = impl_->finish(q, impl_->items);
    if (hits.size() > k) hits.resize(k);
    return hits;
  }
  std::vector<std::int32_t> found;
  // Ask for one more so that a tie between the k-th and (k+1)-th distances is settled by index,
  // not by the tree's layout.
  impl_->query = &q;
  impl_->gnat.nearestK(kQueryItem, k + 1, found);
  impl_->query = nullptr;
  std::vector<Hit> hits = impl_->finish(q, found);
  if (hits.size() > k) hits.resize(k);
  return hits;
}

std::vector<NearestNeighborIndex::Hit> NearestNeighborIndex::withinRadius(const Config& q, double radius) const {
  if (impl_->items.empty()) return {};
  std::vector<std::int32_t> found;
  if (impl_->items.size() < kLinearScanBelow) {
    for (std::int32_t i : impl_->items)
      if (impl_->space->distance(q, impl_->configOf(i)) <= radius) found.push_back(i);
  } else {
    impl_->query = &q;
    impl_->gnat.nearestR(kQueryItem, radius, found);
    impl_->query = nullptr;
  }
  return impl_->finish(q, found);
}

}  // namespace asymov::motion
