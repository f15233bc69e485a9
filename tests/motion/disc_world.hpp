#pragma once
// Test scenes for the motion layer: a disc robot (or a point, radius 0) translating in a
// rectangle among axis-aligned boxes, with an analytic validity checker, and an independent
// path checker that does not use the motion layer's interpolation or validator.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "motion/certify.hpp"
#include "motion/config_space.hpp"
#include "motion/path.hpp"
#include "motion/roadmap_grower.hpp"
#include "motion/validity.hpp"

namespace asymov::motion::test {

struct Box {
  double xmin, ymin, xmax, ymax;
};

struct DiscWorld {
  double width = 10.0;
  double height = 10.0;
  double radius = 0.25;
  std::vector<Box> boxes;

  // x, y in the rectangle shrunk by the radius (the disc stays inside).
  std::shared_ptr<const ConfigurationSpace> space() const {
    return std::make_shared<const ConfigurationSpace>(std::vector<JointSpec>{
        JointSpec::real("x", radius, width - radius), JointSpec::real("y", radius, height - radius)});
  }

  // Distance from the disc's boundary to the nearest box or wall (negative inside).
  double clearance(double x, double y) const {
    double d = std::min({x - radius, width - radius - x, y - radius, height - radius - y});
    for (const Box& b : boxes) {
      const double dx = std::max({b.xmin - x, 0.0, x - b.xmax});
      const double dy = std::max({b.ymin - y, 0.0, y - b.ymax});
      const double outside = std::hypot(dx, dy);
      const double inside = -std::min({x - b.xmin, b.xmax - x, y - b.ymin, b.ymax - y});
      d = std::min(d, (outside > 0.0 ? outside : inside) - radius);
    }
    return d;
  }

  // Exact test, with `padding` added to the radius.
  bool free(double x, double y, double padding = 0.0) const {
    const double r = radius + padding;
    if (x < radius || x > width - radius || y < radius || y > height - radius) return false;
    for (const Box& b : boxes) {
      const double dx = std::max({b.xmin - x, 0.0, x - b.xmax});
      const double dy = std::max({b.ymin - y, 0.0, y - b.ymax});
      // Inside the box (dx = dy = 0), or closer to it than r.
      if ((dx == 0.0 && dy == 0.0) || dx * dx + dy * dy < r * r) return false;
    }
    return true;
  }
};

// The planner's checker: the world with a safety padding (discretised checking cuts corners by
// up to a fraction of its resolution), counting its calls.
class DiscChecker final : public ValidityChecker {
 public:
  DiscChecker(const DiscWorld& world, double padding) : world_(&world), padding_(padding) {}
  bool isValid(const Config& q) override {
    ++calls;
    return world_->free(q[0], q[1], padding_);
  }
  long calls = 0;

 private:
  const DiscWorld* world_;
  double padding_;
};

// The disc's clearance, for the segment certifier (a translating disc: displacement bound 1).
class DiscClearance final : public ClearanceFunction {
 public:
  explicit DiscClearance(const DiscWorld& world) : world_(&world) {}
  double clearance(const Config& q) override { return world_->clearance(q[0], q[1]); }

 private:
  const DiscWorld* world_;
};

// Independent re-check: every segment cut into steps of at most `step` (plain 2D linear
// interpolation), every point tested exactly (no padding).
inline bool independentlyFree(const DiscWorld& world, const Path& path, double step) {
  const auto& w = path.waypoints();
  if (w.empty()) return false;
  for (const Config& q : w)
    if (!world.free(q[0], q[1])) return false;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const double dx = w[i + 1][0] - w[i][0], dy = w[i + 1][1] - w[i][1];
    const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(dx, dy) / step)));
    for (int k = 1; k < n; ++k) {
      const double t = double(k) / n;
      if (!world.free(w[i][0] + t * dx, w[i][1] + t * dy)) return false;
    }
  }
  return true;
}

// 10 x 10 room, a few boxes.
inline DiscWorld clutteredWorld() {
  DiscWorld w;
  w.boxes = {{2, 2, 3, 6}, {4, 6, 8, 7}, {5, 1, 6, 5}, {7, 2, 9, 3}, {1, 8, 3, 9}};
  return w;
}

// A wall across x in [4.75, 5.25] with one gap of `gapFactor` times the disc's diameter, centred
// on y = 5: the only way from the left half to the right half.
inline DiscWorld narrowPassageWorld(double gapFactor = 1.2) {
  DiscWorld w;
  const double gap = gapFactor * 2 * w.radius;
  w.boxes = {{4.75, 0.0, 5.25, 5.0 - gap / 2}, {4.75, 5.0 + gap / 2, 5.25, 10.0}};
  return w;
}

// The wall without a gap.
inline DiscWorld closedWallWorld() {
  DiscWorld w;
  w.boxes = {{4.75, 0.0, 5.25, 10.0}};
  return w;
}

inline GrowerOptions growerOptions(std::uint64_t seed,
                                   double maxConnectionDistance = std::numeric_limits<double>::infinity()) {
  GrowerOptions o;
  o.seed = seed;
  o.maxConnectionDistance = maxConnectionDistance;
  return o;
}

inline Config xy(double x, double y) {
  Config q(2);
  q << x, y;
  return q;
}

}  // namespace asymov::motion::test
