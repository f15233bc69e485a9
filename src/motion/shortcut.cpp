#include "motion/shortcut.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace asymov::motion {

namespace {
// Cumulative arc length at each waypoint.
std::vector<double> arcLengths(const ConfigurationSpace& space, const std::vector<Config>& w) {
  std::vector<double> s(w.size(), 0.0);
  for (std::size_t i = 1; i < w.size(); ++i) s[i] = s[i - 1] + space.distance(w[i - 1], w[i]);
  return s;
}

// Index i of the segment [w[i], w[i+1]] that contains arc length t.
std::size_t segmentAt(const std::vector<double>& s, double t) {
  auto it = std::upper_bound(s.begin(), s.end(), t);
  std::size_t i = it == s.begin() ? 0 : static_cast<std::size_t>(it - s.begin()) - 1;
  return std::min(i, s.size() - 2);
}

Config pointAt(const ConfigurationSpace& space, const std::vector<Config>& w, const std::vector<double>& s,
               std::size_t seg, double t) {
  const double len = s[seg + 1] - s[seg];
  const double f = len > 0.0 ? std::clamp((t - s[seg]) / len, 0.0, 1.0) : 0.0;
  return space.interpolate(w[seg], w[seg + 1], f);
}
}  // namespace

Path shortcutPath(const Path& path, MotionValidator& validator, Rng& rng, const ShortcutOptions& options,
                  const StopCondition& stop, ShortcutStats* stats) {
  const ConfigurationSpace& space = validator.space();
  const std::uint64_t checksBefore = validator.stateChecks();
  ShortcutStats local;
  std::vector<Config> w = path.waypoints();
  local.lengthBefore = path.length(space);

  // Drop zero-length segments first: they only confuse the arc-length bookkeeping.
  {
    std::vector<Config> clean;
    for (const Config& q : w)
      if (clean.empty() || space.distance(clean.back(), q) > 0.0) clean.push_back(q);
    if (clean.size() == 1 && w.size() > 1) clean.push_back(w.back());
    w = std::move(clean);
  }

  for (std::size_t attempt = 0; attempt < options.attempts && w.size() >= 3; ++attempt) {
    if (stop(local.attempts)) break;
    ++local.attempts;
    const std::vector<double> s = arcLengths(space, w);
    const double total = s.back();
    double t1 = rng.uniform(0.0, total), t2 = rng.uniform(0.0, total);
    if (t1 > t2) std::swap(t1, t2);
    const std::size_t i1 = segmentAt(s, t1), i2 = segmentAt(s, t2);
    if (i1 == i2) continue;  // within one straight segment: nothing to gain
    const Config c1 = pointAt(space, w, s, i1, t1);
    const Config c2 = pointAt(space, w, s, i2, t2);
    const double direct = space.distance(c1, c2);
    // Keep only real gains; also guards against rounding making the path longer.
    if (!(direct < (t2 - t1) - 1e-9 * std::max(1.0, total))) continue;
    if (!validator.isValid(c1) || !validator.isValid(c2) || !validator.checkMotion(c1, c2)) continue;
    if (options.certifier && !options.certifier->certify(c1, c2)) continue;
    std::vector<Config> next(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(i1) + 1);
    if (space.distance(next.back(), c1) > 0.0) next.push_back(c1);
    if (space.distance(next.back(), c2) > 0.0) next.push_back(c2);
    for (std::size_t k = i2 + 1; k < w.size(); ++k)
      if (space.distance(next.back(), w[k]) > 0.0) next.push_back(w[k]);
    if (next.size() < 2) next.push_back(w.back());
    // Accept only when the whole path got shorter (splitting a segment keeps its length up to
    // rounding; this check makes "never longer" hold exactly).
    if (Path(next).length(space) < Path(w).length(space)) {
      w = std::move(next);
      ++local.accepted;
    }
  }

  if (options.dropWaypoints) {
    for (std::size_t i = 1; i + 1 < w.size();) {
      const double via = space.distance(w[i - 1], w[i]) + space.distance(w[i], w[i + 1]);
      const double direct = space.distance(w[i - 1], w[i + 1]);
      if (direct < via && validator.checkMotion(w[i - 1], w[i + 1]) &&
          (!options.certifier || options.certifier->certify(w[i - 1], w[i + 1]))) {
        w.erase(w.begin() + static_cast<std::ptrdiff_t>(i));
        ++local.accepted;
      } else {
        ++i;
      }
    }
  }

  Path out(std::move(w));
  local.lengthAfter = out.length(space);
  local.stateChecks = validator.stateChecks() - checksBefore;
  if (stats) *stats = local;
  return out;
}

}  // namespace asymov::motion
