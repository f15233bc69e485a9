#pragma once
// The local planner: the straight (geodesic) segment between two configurations, validated by
// discretised interpolation. A segment of metric length L is cut into n = ceil(L / resolution)
// equal steps and its n - 1 interior points are checked in bisection order (midpoint first, then
// the quarter points, ...), so that a colliding segment is usually rejected after few checks.
// The resolution is absolute, in the space's metric units (metres), not a fraction of extent.
//
// Discretised checking can miss a collision between two checked points (a point robot can cut
// a corner by up to resolution / 2): plan with a checker padded by about the resolution when the
// path must survive a finer re-check (docs/motion.md).
#include <cstdint>
#include <vector>

#include "motion/config_space.hpp"
#include "motion/validity.hpp"

namespace asymov::motion {

// Interior indices 1..n-1 of an n-step segment in bisection order (empty for n <= 1).
std::vector<int> bisectionOrder(int n);

class MotionValidator {
 public:
  // Throws std::invalid_argument unless resolution > 0. Keeps references to space and checker.
  MotionValidator(const ConfigurationSpace& space, ValidityChecker& checker, double resolution);

  const ConfigurationSpace& space() const { return *space_; }
  ValidityChecker& checker() const { return *checker_; }
  double resolution() const { return resolution_; }

  // Number of steps a segment a-b is cut into (at least 1), at the validator's resolution or
  // another.
  int stepCount(const Config& a, const Config& b) const { return stepCount(a, b, resolution_); }
  int stepCount(const Config& a, const Config& b, double resolution) const;

  // One configuration (counted).
  bool isValid(const Config& q);
  // The segment a-b; both endpoints are assumed already checked (roadmap nodes are).
  bool checkMotion(const Config& a, const Config& b);
  // The same segment against another checker (a movable obstacle, ...), same resolution.
  bool checkMotionWith(ValidityChecker& checker, const Config& a, const Config& b);
  // ... at another resolution (metric units; > 0).
  bool checkMotionWith(ValidityChecker& checker, const Config& a, const Config& b, double resolution);

  // Configurations checked so far, through this validator.
  std::uint64_t stateChecks() const { return stateChecks_; }
  std::uint64_t motionChecks() const { return motionChecks_; }

 private:
  const std::vector<int>& orderFor(int n);

  const ConfigurationSpace* space_;
  ValidityChecker* checker_;
  double resolution_;
  std::uint64_t stateChecks_ = 0;
  std::uint64_t motionChecks_ = 0;
  Config scratch_;
};

}  // namespace asymov::motion
