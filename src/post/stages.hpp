#pragma once
// Internal to post-processing: the stages that postprocess (postprocess.cpp) runs in order on
// the solution model (post/solution_model.hpp, post/timeline.hpp), one file each:
// shortcut_motions.cpp (step 2), coordination.cpp (the sequential and the coordinated
// schedule, steps 3 and 4) and tracks.cpp (step 5). The fine re-check (step 6) is the public
// checkTrajectories, in fine_check.cpp.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "post/postprocess.hpp"
#include "post/timeline.hpp"

namespace asymov::post::detail {

// Shortcuts every motion of `solution` in place; returns the total lengths before and after.
std::pair<double, double> shortcutMotions(std::shared_ptr<const geo::World> world, hybrid::Solution& solution,
                                          const PostprocessOptions& o);

// The steps one after another, each lasting its duration.
std::vector<TimedStep> sequentialSchedule(const Model& m, const PostprocessOptions& o);

// In plan order, each step at the earliest start that its dependencies on earlier steps and the
// steps already placed allow, collisions checked every `dt` seconds; a step that fits nowhere
// starts after everything before it, with a note saying so.
std::vector<TimedStep> coordinatedSchedule(const Model& m, std::shared_ptr<const geo::World> world,
                                           const PostprocessOptions& o, double dt, std::vector<std::string>& notes);

// The tracks of every robot and object that moves under `schedule` (carried objects sampled at
// least every dt seconds while they move).
std::vector<Track> tracksOf(const Model& m, const std::vector<TimedStep>& schedule, double dt);

// When each object is absent under `schedule`: its initial state, then per changing step (in
// time order; an object's changing steps do not overlap) its state during the step and after.
std::vector<Absence> absencesOf(const Model& m, const std::vector<TimedStep>& schedule);

}  // namespace asymov::post::detail
