#pragma once
// The one source of randomness in asymov. Every random choice goes through an Rng built from an
// explicit seed, so the same seed gives the same result on every machine: the generator is
// std::mt19937_64 (fully specified by the standard) and the distributions below are our own
// (the standard library's distributions are implementation-defined).
#include <cstdint>
#include <random>

namespace asymov {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  std::uint64_t next() { return engine_(); }
  // Uniform in [0, 1).
  double uniform01();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // Uniform integer in [0, n), n > 0.
  std::uint64_t below(std::uint64_t n);
  // Standard normal (Box-Muller).
  double gaussian();
  // True with probability p.
  bool bernoulli(double p) { return uniform01() < p; }
  // A new generator whose stream is derived from this one (for independent sub-tasks).
  Rng split() { return Rng(next() ^ 0x9E3779B97F4A7C15ULL); }

 private:
  std::mt19937_64 engine_;
  bool haveSpare_ = false;
  double spare_ = 0.0;
};

}  // namespace asymov
