// The placements of the geometric model (geometric_model.hpp): where the objects start and
// what they start on, which placements satisfy an object position, the stacking constraints
// (what rests on what), and the learning of grasp∩placement nodes.
#include <algorithm>
#include <cmath>
#include <functional>

#include "core/error.hpp"
#include "hybrid/geometric_model.hpp"
#include "hybrid/geometric_model_detail.hpp"

namespace asymov::hybrid {

namespace geo = asymov::geometry;
using K = io::PositionSpec::Kind;

using detail::surfaceAllowed;
using detail::yawOf;

void GeometricModel::addInitialPlacements() {
  // Where each object starts, and what it starts on: an object resting by one of its placements
  // on a surface of another object (where that one starts) is stacked on it.
  const geo::World& w = world();
  const std::size_t n = w.objectIds().size();
  std::vector<Eigen::Isometry3d> poses;
  std::vector<int> under(n, -1);  // object index it rests on
  for (std::size_t k = 0; k < n; ++k) {
    const geo::RobotId o = w.objectIds()[k];
    poses.push_back(w.robot(o).basePose(w.initialConfiguration(o)));
    if (const auto support = w.initialSupport(o)) under[k] = objectIndex(*support);
  }
  initialPlacement_.assign(n, -1);
  // Supports first; a cycle of objects each on the next cannot rest anywhere.
  std::vector<char> visiting(n, 0);
  std::function<void(std::size_t)> place = [&](std::size_t k) {
    if (initialPlacement_[k] >= 0) return;
    const geo::RobotId o = w.objectIds()[k];
    if (visiting[k])
      throw InputError(SourceLocation{w.source(), w.sourceLine(o), 0},
                       "object '" + w.robot(o).name() + "' starts in a cycle of objects resting on each other");
    visiting[k] = 1;
    int support = -1;
    if (under[k] >= 0) {
      place(static_cast<std::size_t>(under[k]));
      support = initialPlacement_[static_cast<std::size_t>(under[k])];
    }
    initialPlacement_[k] = addPlacement(o, poses[k], -1, support);
    if (initialPlacement_[k] < 0)
      throw InputError(SourceLocation{w.source(), w.sourceLine(o), 0},
                       "object '" + w.robot(o).name() + "' collides with the static world where it starts");
  };
  for (std::size_t k = 0; k < n; ++k) place(k);
}

bool GeometricModel::supported(int placement, const GeoState& s) const {
  const int support = placements_.at(static_cast<std::size_t>(placement)).support;
  if (support < 0) return true;
  const std::size_t j = static_cast<std::size_t>(placements_[static_cast<std::size_t>(support)].objectIndex);
  return s.objects[j].holder < 0 && s.objects[j].placement == support && !s.absent[j];
}

int GeometricModel::restingOn(int placement, const GeoState& s) const {
  for (std::size_t k = 0; k < s.objects.size(); ++k) {
    const ObjectAt& o = s.objects[k];
    if (o.holder < 0 && o.placement >= 0 && !s.absent[k] &&
        placements_[static_cast<std::size_t>(o.placement)].support == placement)
      return static_cast<int>(k);
  }
  return -1;
}

bool GeometricModel::placementSatisfies(int placement, PositionId p) const {
  const PlacementRecord& rec = placements_.at(static_cast<std::size_t>(placement));
  const io::PositionSpec& at = problem_->position(p).links->at;
  if (problem_->entity(problem_->position(p).entity).robot != rec.object) return false;
  switch (at.kind) {
    case K::kInitial: return placement == initialPlacement_[static_cast<std::size_t>(rec.objectIndex)];
    case K::kAny: return rec.surface >= 0 ? surfaceAllowed(at.surfaces, rec.surface) : at.surfaces.empty();
    case K::kPose: {
      double d = (rec.pose.translation() - at.pose.translation()).norm();
      Eigen::AngleAxisd aa(rec.pose.linear().transpose() * at.pose.linear());
      return d <= at.tolerance + 1e-6 && std::abs(aa.angle()) <= at.tolerance + 1e-6;
    }
    case K::kRegion: {
      if (!at.region->contains(rec.pose.translation().x(), rec.pose.translation().y(), yawOf(rec.pose))) return false;
      return rec.surface >= 0 ? surfaceAllowed(at.surfaces, rec.surface) : at.surfaces.empty();
    }
    default: return false;
  }
}

bool GeometricModel::atFixedPlacement(const LearningUnit& lu) const {
  if (lu.kind != LearningUnit::Kind::kGraspPlacement) return false;
  const K kind = problem_->position(lu.position).links->at.kind;
  return kind == K::kInitial || kind == K::kPose;
}

bool GeometricModel::learnGraspPlacement(LearningUnit& lu, LearningOutcome& out, const GeoState* context) {
  const EntityInfo& c = problem_->entity(lu.composition);
  const io::PositionSpec& at = problem_->position(lu.position).links->at;
  if (atFixedPlacement(lu)) {
    // A fixed placement: other grasp configurations there (inverse kinematics from other
    // starts), for when those found so far are blocked.
    const std::size_t before = grasps_.size();
    for (int p = 0; p < static_cast<int>(placements_.size()); ++p)
      if (placements_[static_cast<std::size_t>(p)].object == c.load && placementSatisfies(p, lu.position))
        addGraspsAt(p, lu.composition);
    out.placements += grasps_.size() - before;
    if (grasps_.size() > before) ++version_;
    return grasps_.size() > before;
  }
  motion::GraspPlacementSampler& sampler = *samplers_[lu.composition.index()];
  // Where each surface is: a static one where it is, one on a movable object where its object
  // rests in the context (else where it starts), none while held or absent; and none that the
  // position does not allow, so that no draw is spent on them. `support`: the placement a sample
  // on a surface rests on.
  const auto surfaces = world().surfaces();
  std::vector<std::optional<Eigen::Isometry3d>> surfacePoses;
  std::vector<int> support(surfaces.size(), -1);
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const geo::SupportSurface& f = surfaces[i];
    if (!surfaceAllowed(at.surfaces, static_cast<int>(i))) {
      surfacePoses.emplace_back(std::nullopt);
      continue;
    }
    if (!f.onObject()) {
      surfacePoses.emplace_back(f.pose);
      continue;
    }
    const std::size_t j = static_cast<std::size_t>(objectIndex(f.object));
    const ObjectAt o = context ? context->objects[j] : ObjectAt{initialPlacement_[j], -1, -1};
    if (o.holder >= 0 || o.placement < 0 || (context && context->absent[j]) || f.object == c.load) {
      surfacePoses.emplace_back(std::nullopt);
      continue;
    }
    surfacePoses.emplace_back(f.worldPose(placements_[static_cast<std::size_t>(o.placement)].pose));
    support[i] = o.placement;
  }
  for (std::size_t i = 0; i < options_.placementsPerLearning; ++i) {
    std::optional<motion::GraspPlacementSample> s;
    for (int tries = 0; tries < 200 && !s; ++tries) {
      s = sampler.sampleDetailed(rng_, surfacePoses);
      if (!s) continue;
      if (at.region &&
          !at.region->contains(s->objectPose.translation().x(), s->objectPose.translation().y(), yawOf(s->objectPose)))
        s.reset();
    }
    if (!s) continue;
    const std::size_t before = placements_.size();
    int p = addPlacement(c.load, s->objectPose, s->surface, support[static_cast<std::size_t>(s->surface)]);
    if (p < 0) continue;
    if (placements_[static_cast<std::size_t>(p)].grasps.empty()) {
      placements_.resize(before);  // nobody can hold it there: forget it
      continue;
    }
    ++out.placements;
    ++version_;
  }
  return out.placements > 0;
}

}  // namespace asymov::hybrid
