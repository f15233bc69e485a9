#include "motion/path.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace asymov::motion {

double Path::length(const ConfigurationSpace& space) const {
  double len = 0.0;
  for (std::size_t i = 1; i < waypoints_.size(); ++i) len += space.distance(waypoints_[i - 1], waypoints_[i]);
  return len;
}

Config Path::at(const ConfigurationSpace& space, double s) const {
  if (waypoints_.empty()) throw std::logic_error("Path::at on an empty path");
  if (s <= 0.0) return waypoints_.front();
  for (std::size_t i = 1; i < waypoints_.size(); ++i) {
    const double d = space.distance(waypoints_[i - 1], waypoints_[i]);
    if (s <= d) return space.interpolate(waypoints_[i - 1], waypoints_[i], d > 0.0 ? s / d : 1.0);
    s -= d;
  }
  return waypoints_.back();
}

Path Path::densified(const ConfigurationSpace& space, double maxStep) const {
  if (!(maxStep > 0.0)) throw std::invalid_argument("Path::densified: maxStep must be positive");
  Path out;
  if (waypoints_.empty()) return out;
  out.append(waypoints_.front());
  for (std::size_t i = 1; i < waypoints_.size(); ++i) {
    const double d = space.distance(waypoints_[i - 1], waypoints_[i]);
    const int n = std::max(1, static_cast<int>(std::ceil(d / maxStep)));
    for (int k = 1; k < n; ++k) out.append(space.interpolate(waypoints_[i - 1], waypoints_[i], double(k) / n));
    out.append(waypoints_[i]);
  }
  return out;
}

}  // namespace asymov::motion
