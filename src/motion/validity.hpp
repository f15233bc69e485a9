#pragma once
// What the motion layer needs to know about the world: whether one configuration is free.
// robot_adapter.hpp implements it for a robot among the static bodies (RobotChecker, with FCL);
// tests implement it analytically. isValid is not const: a checker may move collision objects
// into place before testing (one checker per thread).
#include <functional>
#include <utility>

#include "motion/config_space.hpp"

namespace asymov::motion {

class ValidityChecker {
 public:
  virtual ~ValidityChecker() = default;
  // True when q is collision-free (and satisfies whatever else the checker requires).
  virtual bool isValid(const Config& q) = 0;
  // True when every configuration of the interpolated segment a-b is known valid without
  // checking them one by one (a cheap conservative test); false means "check them". The
  // default knows nothing.
  virtual bool segmentClear(const Config& a, const Config& b) {
    (void)a;
    (void)b;
    return false;
  }
};

// A checker made of a callable: FunctionChecker checker([&](const Config& q) { return ...; });
class FunctionChecker final : public ValidityChecker {
 public:
  explicit FunctionChecker(std::function<bool(const Config&)> fn) : fn_(std::move(fn)) {}
  bool isValid(const Config& q) override { return fn_(q); }

 private:
  std::function<bool(const Config&)> fn_;
};

}  // namespace asymov::motion
