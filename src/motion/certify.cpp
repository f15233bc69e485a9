#include "motion/certify.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace asymov::motion {

SegmentCertifier::SegmentCertifier(const ConfigurationSpace& space, ClearanceFunction& clearance,
                                   CertifierOptions options)
    : space_(&space), clearance_(&clearance), options_(options) {
  if (!(options_.displacementBound > 0.0) || !std::isfinite(options_.displacementBound))
    throw std::invalid_argument("segment certifier: displacementBound must be positive");
  if (!(options_.minClearance > 0.0)) throw std::invalid_argument("segment certifier: minClearance must be positive");
}

double SegmentCertifier::clearanceOf(const Config& q) {
  ++queries_;
  return clearance_->clearance(q);
}

bool SegmentCertifier::certify(const Config& a, const Config& b) {
  const double kappa = options_.displacementBound;
  const double minC = options_.minClearance;
  struct Piece {
    Config a, b;
    double ca, cb;
  };
  const double ca = clearanceOf(a);
  const double cb = clearanceOf(b);
  if (ca < minC || cb < minC) return false;
  std::vector<Piece> stack;
  stack.push_back({a, b, ca, cb});
  std::uint64_t used = 2;
  while (!stack.empty()) {
    Piece p = std::move(stack.back());
    stack.pop_back();
    if (kappa * space_->distance(p.a, p.b) < p.ca + p.cb) continue;  // this piece is free
    if (++used > options_.maxQueriesPerSegment) return false;
    Config mid = space_->interpolate(p.a, p.b, 0.5);
    const double cm = clearanceOf(mid);
    if (cm < minC) return false;
    stack.push_back({mid, std::move(p.b), cm, p.cb});
    stack.push_back({std::move(p.a), std::move(mid), p.ca, cm});
  }
  return true;
}

bool SegmentCertifier::certify(const Path& path) {
  const auto& w = path.waypoints();
  if (w.empty()) return false;
  if (w.size() == 1) return clearanceOf(w.front()) >= options_.minClearance;
  for (std::size_t i = 0; i + 1 < w.size(); ++i)
    if (!certify(w[i], w[i + 1])) return false;
  return true;
}

}  // namespace asymov::motion
