#pragma once
// Path shortcutting: random shortcuts between two points anywhere on the path (not only
// waypoints), kept when the straight segment is valid and strictly shorter, then one greedy
// pass that drops every waypoint its neighbours can skip. The result is never longer than the
// input, starts and ends at the same configurations, and every new segment is checked by the
// validator at its resolution (and by the certifier when one is given). All random choices
// come from the Rng given.
#include <cstdint>

#include "core/rng.hpp"
#include "core/stop_condition.hpp"
#include "motion/certify.hpp"
#include "motion/motion_validator.hpp"
#include "motion/path.hpp"

namespace asymov::motion {

struct ShortcutOptions {
  std::size_t attempts = 200;  // random shortcut attempts
  bool dropWaypoints = true;   // the final greedy pass
  // When set, a new segment must also be certified free (certify.hpp), so that a path that was
  // certified stays certified. Not owned.
  SegmentCertifier* certifier = nullptr;
};

struct ShortcutStats {
  std::size_t attempts = 0;
  std::size_t accepted = 0;
  double lengthBefore = 0.0;
  double lengthAfter = 0.0;
  std::uint64_t stateChecks = 0;
};

// `stop` is polled with the number of attempts made.
Path shortcutPath(const Path& path, MotionValidator& validator, Rng& rng, const ShortcutOptions& options = {},
                  const StopCondition& stop = {}, ShortcutStats* stats = nullptr);

}  // namespace asymov::motion
