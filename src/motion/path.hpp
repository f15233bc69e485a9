#pragma once
// A path in configuration space: waypoints joined by geodesic segments of the space.
#include <vector>

#include "motion/config_space.hpp"

namespace asymov::motion {

class Path {
 public:
  Path() = default;
  explicit Path(std::vector<Config> waypoints) : waypoints_(std::move(waypoints)) {}

  const std::vector<Config>& waypoints() const { return waypoints_; }
  std::vector<Config>& waypoints() { return waypoints_; }
  std::size_t size() const { return waypoints_.size(); }
  bool empty() const { return waypoints_.empty(); }
  const Config& front() const { return waypoints_.front(); }
  const Config& back() const { return waypoints_.back(); }
  void append(const Config& q) { waypoints_.push_back(q); }

  // Sum of the metric lengths of the segments.
  double length(const ConfigurationSpace& space) const;
  // The configuration at arc length s from the start (clamped to [0, length]).
  Config at(const ConfigurationSpace& space, double s) const;
  // Waypoints added so that no segment is longer than maxStep (for output and re-checks).
  Path densified(const ConfigurationSpace& space, double maxStep) const;

 private:
  std::vector<Config> waypoints_;
};

}  // namespace asymov::motion
