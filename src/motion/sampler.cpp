#include "motion/sampler.hpp"

#include <cmath>
#include <stdexcept>

namespace asymov::motion {

bool UniformSampler::sample(Rng& rng, Config& out) {
  space_->sample(rng, out);
  return true;
}

HeldValuesSampler::HeldValuesSampler(const ConfigurationSpace& space, std::vector<std::pair<int, double>> held)
    : space_(&space), held_(std::move(held)) {
  for (const auto& [i, v] : held_)
    if (i < 0 || i >= space.dimension())
      throw std::invalid_argument("held-values sampler: coordinate " + std::to_string(i) + " is outside the space");
}

bool HeldValuesSampler::sample(Rng& rng, Config& out) {
  space_->sample(rng, out);
  for (const auto& [i, v] : held_) out[i] = v;
  return true;
}

BridgeTestSampler::BridgeTestSampler(const ConfigurationSpace& space, MotionValidator& validator, double sigma,
                                     double uniformFraction)
    : space_(&space), validator_(&validator), sigma_(sigma), uniformFraction_(uniformFraction) {
  if (!std::isfinite(sigma) || !(sigma > 0.0))
    throw std::invalid_argument("bridge-test sampler: sigma must be positive");
  if (!(uniformFraction >= 0.0 && uniformFraction <= 1.0))
    throw std::invalid_argument("bridge-test sampler: uniformFraction must be in [0, 1]");
}

bool BridgeTestSampler::sample(Rng& rng, Config& out) {
  if (rng.bernoulli(uniformFraction_)) {
    space_->sample(rng, out);
    return true;
  }
  space_->sample(rng, q1_);
  if (validator_->isValid(q1_)) return false;
  space_->sampleGaussian(rng, q1_, sigma_, q2_);
  if (validator_->isValid(q2_)) return false;
  space_->interpolate(q1_, q2_, 0.5, out);
  return true;
}

}  // namespace asymov::motion
