#pragma once
// OMPL's PRM and RRTConnect on one of our spaces and validity checkers: OMPL sees exactly our
// metric, interpolation and checking resolution (a state space that forwards to ours), so the
// comparison is between planners, not between discretisations. OMPL headers stay in the .cpp.
#include <cstdint>
#include <functional>
#include <memory>

#include "motion/config_space.hpp"
#include "motion/path.hpp"
#include "motion/validity.hpp"

namespace asymov::bench {

enum class OmplPlanner { kPrm, kRrtConnect };
const char* toString(OmplPlanner planner);

struct PlannerRun {
  bool solved = false;
  double seconds = 0.0;
  std::uint64_t stateChecks = 0;
  motion::Path path;
};

// Fixes OMPL's global seed; call once, before any OMPL object (our GNAT included) is created.
void seedOmpl(std::uint32_t seed);

PlannerRun runOmpl(OmplPlanner planner, const motion::ConfigurationSpace& space, motion::ValidityChecker& checker,
                   double resolution, const motion::Config& start, const motion::Config& goal, double timeLimit);

}  // namespace asymov::bench
