#include "core/stop_condition.hpp"

#include <chrono>

namespace asymov {

struct StopCondition::Part {
  enum class Kind { kTime, kSteps, kPredicate } kind;
  std::chrono::steady_clock::time_point deadline{};
  std::uint64_t steps = 0;
  std::function<bool()> predicate;
  std::string reason;
  mutable std::uint32_t pollsUntilClock = 0;
  mutable bool fired = false;
};

StopCondition StopCondition::timeLimit(double seconds) {
  StopCondition c;
  auto p = std::make_shared<Part>();
  p->kind = Part::Kind::kTime;
  // Limits beyond ~30 years (or infinity, or NaN) mean "no limit"; the cast would overflow.
  if (!(seconds < 1e9)) {
    p->deadline = std::chrono::steady_clock::time_point::max();
  } else {
    p->deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                         std::chrono::duration<double>(seconds < 0 ? 0 : seconds));
  }
  p->reason = "time limit";
  c.parts_.push_back(std::move(p));
  return c;
}

StopCondition StopCondition::stepLimit(std::uint64_t steps) {
  StopCondition c;
  auto p = std::make_shared<Part>();
  p->kind = Part::Kind::kSteps;
  p->steps = steps;
  p->reason = "step limit";
  c.parts_.push_back(std::move(p));
  return c;
}

StopCondition StopCondition::when(std::function<bool()> predicate, std::string reason) {
  StopCondition c;
  auto p = std::make_shared<Part>();
  p->kind = Part::Kind::kPredicate;
  p->predicate = std::move(predicate);
  p->reason = std::move(reason);
  c.parts_.push_back(std::move(p));
  return c;
}

bool StopCondition::shouldStop(std::uint64_t steps) const {
  for (const auto& p : parts_) {
    if (p->fired) return true;
    switch (p->kind) {
      case Part::Kind::kTime:
        // Reading the clock costs ~20 ns; poll it every 16 calls.
        if (p->pollsUntilClock == 0) {
          p->pollsUntilClock = 16;
          if (std::chrono::steady_clock::now() >= p->deadline) p->fired = true;
        }
        --p->pollsUntilClock;
        break;
      case Part::Kind::kSteps:
        if (steps >= p->steps) p->fired = true;
        break;
      case Part::Kind::kPredicate:
        if (p->predicate()) p->fired = true;
        break;
    }
    if (p->fired) return true;
  }
  return false;
}

std::string StopCondition::reason() const {
  for (const auto& p : parts_)
    if (p->fired) return p->reason;
  return "";
}

StopCondition operator|(StopCondition a, StopCondition b) {
  a.parts_.insert(a.parts_.end(), b.parts_.begin(), b.parts_.end());
  return a;
}

}  // namespace asymov
