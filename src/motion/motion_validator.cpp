#include "motion/motion_validator.hpp"

#include <cmath>
#include <deque>
#include <stdexcept>
#include <utility>

namespace asymov::motion {

std::vector<int> bisectionOrder(int n) {
  std::vector<int> order;
  if (n <= 1) return order;
  order.reserve(n - 1);
  // Breadth-first over intervals: the midpoint of [0, n], then those of its two halves, ...
  std::deque<std::pair<int, int>> intervals{{0, n}};
  while (!intervals.empty()) {
    auto [lo, hi] = intervals.front();
    intervals.pop_front();
    if (hi - lo < 2) continue;
    const int mid = lo + (hi - lo) / 2;
    order.push_back(mid);
    intervals.emplace_back(lo, mid);
    intervals.emplace_back(mid, hi);
  }
  return order;
}

MotionValidator::MotionValidator(const ConfigurationSpace& space, ValidityChecker& checker, double resolution)
    : space_(&space), checker_(&checker), resolution_(resolution) {
  if (!std::isfinite(resolution) || !(resolution > 0.0))
    throw std::invalid_argument("motion validator: resolution must be positive");
  scratch_.resize(space.dimension());
}

int MotionValidator::stepCount(const Config& a, const Config& b, double resolution) const {
  const double steps = std::ceil(space_->distance(a, b) / resolution);
  if (!(steps >= 1.0)) return 1;
  if (steps > 1e8) throw std::invalid_argument("motion validator: segment too long for the resolution");
  return static_cast<int>(steps);
}

bool MotionValidator::isValid(const Config& q) {
  ++stateChecks_;
  return checker_->isValid(q);
}

bool MotionValidator::checkMotion(const Config& a, const Config& b) { return checkMotionWith(*checker_, a, b); }

bool MotionValidator::checkMotionWith(ValidityChecker& checker, const Config& a, const Config& b) {
  return checkMotionWith(checker, a, b, resolution_);
}

bool MotionValidator::checkMotionWith(ValidityChecker& checker, const Config& a, const Config& b, double resolution) {
  if (!std::isfinite(resolution) || !(resolution > 0.0))
    throw std::invalid_argument("motion validator: resolution must be positive");
  ++motionChecks_;
  const int n = stepCount(a, b, resolution);
  if (n <= 1) return true;
  if (n > 2 && checker.segmentClear(a, b)) return true;
  const std::vector<int>& order = orderFor(n);
  const double inv = 1.0 / n;
  for (int k : order) {
    space_->interpolate(a, b, k * inv, scratch_);
    ++stateChecks_;
    if (!checker.isValid(scratch_)) return false;
  }
  return true;
}

const std::vector<int>& MotionValidator::orderFor(int n) {
  // Orders for short segments are cached, once per thread for every validator (the hybrid
  // planner has two per roadmap); long ones are rare and rebuilt.
  constexpr int kCached = 4096;
  // Sized once: references handed out stay valid.
  static thread_local std::vector<std::vector<int>> orderCache(kCached);
  if (n < kCached) {
    std::vector<int>& o = orderCache[static_cast<std::size_t>(n)];
    if (o.empty()) o = bisectionOrder(n);
    return o;
  }
  static thread_local std::vector<int> longOrder;
  longOrder = bisectionOrder(n);
  return longOrder;
}

}  // namespace asymov::motion
