#pragma once
// Certifying that a whole segment is free, not only its sampled points (after Schwarzer, Saha
// and Latombe 2005). Discretised checking at resolution r can miss a collision between two
// checked configurations: paths that hug obstacles (shortcuts do) then fail a finer re-check.
// The certifier uses the clearance of the robot (distance to everything it must avoid) and a
// bound kappa on how far any point of the robot moves per unit of metric distance: a segment
// a-b of metric length L is free when  kappa * L < clearance(a) + clearance(b),  since every
// intermediate configuration is then closer (in displacement) to one end than that end's
// clearance. Otherwise the segment is split at its midpoint and both halves are certified.
// It costs distance queries, so it is used where it matters: on shortcuts and final paths.
#include <cstdint>

#include "motion/config_space.hpp"
#include "motion/path.hpp"

namespace asymov::motion {

// Distance from the robot at q to what it must avoid; <= 0 when in collision.
class ClearanceFunction {
 public:
  virtual ~ClearanceFunction() = default;
  virtual double clearance(const Config& q) = 0;
};

struct CertifierOptions {
  // No point of the robot moves more than displacementBound * metric distance (metres per
  // metric unit; sqrt(2) for a rigid planar robot whose yaw weight is its radius).
  double displacementBound = 1.5;
  // Configurations closer than this to an obstacle are not certified (also stops the
  // recursion near contact).
  double minClearance = 1e-4;
  // Clearance queries allowed per segment before giving up (the segment is then uncertified).
  std::uint64_t maxQueriesPerSegment = 20000;
};

class SegmentCertifier {
 public:
  // Throws std::invalid_argument unless displacementBound > 0 and minClearance > 0.
  SegmentCertifier(const ConfigurationSpace& space, ClearanceFunction& clearance, CertifierOptions options = {});

  // True when the whole segment a-b is proven collision-free (every configuration whose
  // clearance was queried, the ends included, is at least minClearance away from everything);
  // false when that could not be shown.
  bool certify(const Config& a, const Config& b);
  // Every segment of the path.
  bool certify(const Path& path);

  std::uint64_t queries() const { return queries_; }
  const CertifierOptions& options() const { return options_; }
  const ConfigurationSpace& space() const { return *space_; }

 private:
  double clearanceOf(const Config& q);

  const ConfigurationSpace* space_;
  ClearanceFunction* clearance_;
  CertifierOptions options_;
  std::uint64_t queries_ = 0;
};

}  // namespace asymov::motion
