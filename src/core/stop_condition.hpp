#pragma once
// Composable stop conditions, passed to every loop that may run long (searches, roadmap
// growth). A condition is cheap to poll; time is read from the clock only every few polls.
//
//   auto stop = StopCondition::timeLimit(5.0) | StopCondition::stepLimit(100000);
//   while (!stop(steps)) { ... ++steps; }
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace asymov {

class StopCondition {
 public:
  // Never stops.
  StopCondition() = default;

  static StopCondition never() { return {}; }
  // Stops once `seconds` of wall time have passed since the condition was created.
  static StopCondition timeLimit(double seconds);
  // Stops once the step count given to shouldStop reaches `steps`.
  static StopCondition stepLimit(std::uint64_t steps);
  // Stops when `predicate` returns true; `reason` is reported by reason().
  static StopCondition when(std::function<bool()> predicate, std::string reason);

  // True when any part says stop. `steps` is the caller's step count (expansions, samples).
  bool shouldStop(std::uint64_t steps = 0) const;
  bool operator()(std::uint64_t steps = 0) const { return shouldStop(steps); }

  // Why the last shouldStop() returned true ("time limit", "step limit", ...), or "".
  std::string reason() const;

  // Stops when either stops.
  friend StopCondition operator|(StopCondition a, StopCondition b);

 private:
  struct Part;
  std::vector<std::shared_ptr<Part>> parts_;
};

}  // namespace asymov
