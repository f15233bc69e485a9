// Shortcutting the motions of a solution (post-processing step 2, postprocess.hpp): each path
// against the static world and the other robots and objects where that step's `before`
// snapshot has them, every new segment certified free; endpoints stay, and the straight
// approaches of grasps at either end (SolutionStep::keepStart, keepEnd).
#include "post/stages.hpp"

#include "core/rng.hpp"
#include "core/stop_condition.hpp"
#include "motion/certify.hpp"
#include "motion/motion_validator.hpp"
#include "motion/path.hpp"
#include "motion/robot_adapter.hpp"
#include "motion/shortcut.hpp"

namespace asymov::post::detail {

std::pair<double, double> shortcutMotions(std::shared_ptr<const geo::World> world, hybrid::Solution& solution,
                                          const PostprocessOptions& o) {
  const geo::World& w = *world;
  Rng master(o.seed);
  double before = 0.0, after = 0.0;
  for (std::size_t i = 0; i < solution.steps.size(); ++i) {
    hybrid::SolutionStep& s = solution.steps[i];
    if (s.kind != ActionKind::kMotion) continue;
    Rng rng = master.split();
    auto space = motion::robotSpace(w, s.mover);
    motion::Path path;
    for (const auto& q : s.path) path.append(toConfig(q));
    const double length = path.length(*space);
    before += length;
    if (!o.shortcut || s.path.size() < 3) {
      after += length;
      continue;
    }
    geo::ObstacleSet obstacles(w);
    for (const auto& r : s.before.robots)
      if (r.robot.robot() != s.robot) obstacles.add(r.robot, r.config);
    for (const hybrid::ObjectWhere& obj : s.before.objects)
      if (obj.present && !obj.held && !s.mover.holds(obj.object)) obstacles.addObject(obj.object, obj.pose);
    motion::RobotChecker checker(world, s.mover);
    checker.setObstacles(&obstacles);
    motion::MotionValidator validator(*space, checker, o.resolution);
    motion::ShortcutOptions options;
    options.attempts = o.shortcutAttempts;
    // Shortcuts hug obstacles: certify every new segment free (not only its sampled points), so
    // that the fine check does not find a corner they cut between two checked configurations.
    motion::RobotClearance clearance(world, s.mover);
    clearance.setObstacles(&obstacles);
    motion::CertifierOptions certifierOptions;
    certifierOptions.displacementBound = motion::displacementBound(w, s.mover, *space);
    certifierOptions.maxQueriesPerSegment = o.shortcutCertifyQueries;
    motion::SegmentCertifier certifier(*space, clearance, certifierOptions);
    if (o.certifyShortcuts) options.certifier = &certifier;
    // The straight approaches of grasps at the ends stay (SolutionStep::keepStart, keepEnd):
    // only the part between them is shortcut.
    const std::size_t first = s.keepStart, last = s.path.size() - 1 - s.keepEnd;
    if (first + 1 >= last) {
      after += length;
      continue;
    }
    motion::Path middle;
    for (std::size_t k = first; k <= last; ++k) middle.append(path.waypoints()[k]);
    // A budget of clearance queries per motion: the certifier bounds every robot point's motion
    // by one displacement bound, which near the table makes an arm's segments split finely.
    const std::uint64_t budget = o.shortcutCertifyQueries;
    const StopCondition stop = budget == 0 ? StopCondition::never()
                                           : StopCondition::when([&] { return certifier.queries() >= budget; },
                                                                 "shortcut certification budget");
    const motion::Path shorter = motion::shortcutPath(middle, validator, rng, options, stop);
    std::vector<std::vector<double>> out(s.path.begin(), s.path.begin() + static_cast<std::ptrdiff_t>(first));
    for (const Config& q : shorter.waypoints()) out.push_back(toVector(q));
    out.insert(out.end(), s.path.begin() + static_cast<std::ptrdiff_t>(last) + 1, s.path.end());
    s.path = std::move(out);
    motion::Path result;
    for (const auto& q : s.path) result.append(toConfig(q));
    after += result.length(*space);
  }
  return {before, after};
}

}  // namespace asymov::post::detail
