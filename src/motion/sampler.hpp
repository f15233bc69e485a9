#pragma once
// Where roadmap growth draws its candidate configurations from. A sampler proposes one
// configuration per call; the grower then checks it against its validity checker. A sampler may
// fail (returns false), which counts as an unsuccessful sample in the growth statistics.
//
// Constrained samplers (grasp∩placement: a placement of the object on a support, a grasp from
// its grasp set, then the robot configuration by inverse kinematics) implement this same
// interface; see ik.hpp for the generic pose-target sampler and grasp_sampler.hpp for the
// grasp∩placement one.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/rng.hpp"
#include "motion/config_space.hpp"
#include "motion/motion_validator.hpp"

namespace asymov::motion {

class Sampler {
 public:
  virtual ~Sampler() = default;
  // Writes a candidate into `out` (resized as needed). False when no candidate was found.
  virtual bool sample(Rng& rng, Config& out) = 0;
  virtual std::string name() const = 0;
  // True when the samples lie on a constraint (grasp∩placement): growers then never draw
  // configurations of their own (no expansion around nodes).
  virtual bool constrained() const { return false; }
};

// Uniform over the space's bounds.
class UniformSampler final : public Sampler {
 public:
  explicit UniformSampler(const ConfigurationSpace& space) : space_(&space) {}
  bool sample(Rng& rng, Config& out) override;
  std::string name() const override { return "uniform"; }

 private:
  const ConfigurationSpace* space_;
};

// Uniform over the space's bounds with some coordinates held at given values (a robot's arm at
// its carry configuration while the base roams: hybrid::Unit::held). Constrained, so that a
// grower never expands around a node, which would move the held coordinates.
class HeldValuesSampler final : public Sampler {
 public:
  // `held`: (coordinate index, value) pairs. Throws std::invalid_argument on an index outside
  // the space.
  HeldValuesSampler(const ConfigurationSpace& space, std::vector<std::pair<int, double>> held);
  bool sample(Rng& rng, Config& out) override;
  std::string name() const override { return "uniform, held values"; }
  bool constrained() const override { return true; }

 private:
  const ConfigurationSpace* space_;
  std::vector<std::pair<int, double>> held_;
};

// The bridge test (Hsu et al. 2003) mixed with uniform sampling: with probability
// `uniformFraction` a uniform sample; otherwise a colliding q1, a colliding q2 drawn at metric
// distance ~ sigma around it, and their midpoint proposed (free midpoints of colliding pairs lie
// mostly in narrow passages). Uses the validator's checker for q1 and q2 (counted there).
class BridgeTestSampler final : public Sampler {
 public:
  // Throws std::invalid_argument unless sigma > 0 and 0 <= uniformFraction <= 1.
  BridgeTestSampler(const ConfigurationSpace& space, MotionValidator& validator, double sigma,
                    double uniformFraction = 0.5);
  bool sample(Rng& rng, Config& out) override;
  std::string name() const override { return "bridge-test"; }

 private:
  const ConfigurationSpace* space_;
  MotionValidator* validator_;
  double sigma_;
  double uniformFraction_;
  Config q1_, q2_;
};

}  // namespace asymov::motion
