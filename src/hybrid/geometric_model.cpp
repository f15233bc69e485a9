#include "hybrid/geometric_model.hpp"
#include "hybrid/geometric_model_detail.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/error.hpp"
#include "core/timer.hpp"
#include "hybrid/tuning.hpp"

namespace asymov::hybrid {

namespace geo = asymov::geometry;
using motion::Config;
using motion::NodeId;
using K = io::PositionSpec::Kind;

namespace {

std::vector<double> toStd(const Config& q) { return std::vector<double>(q.data(), q.data() + q.size()); }
Config toConfig(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

using detail::surfaceAllowed;
using detail::yawOf;

}  // namespace

GeometricModel::GeometricModel(std::shared_ptr<const HybridProblem> problem, GeometricOptions options)
    : problem_(std::move(problem)),
      options_(options),
      rng_(options.seed),
      objectChecker_(problem_->linked.world, geo::CollisionDetail::kSearch) {
  if (options_.kept) checkKept();
  buildUnits();
}

GeometricModel::~GeometricModel() = default;

int GeometricModel::robotIndex(geo::RobotId robot) const {
  const auto& ids = world().robotIds();
  auto it = std::find(ids.begin(), ids.end(), robot);
  return it == ids.end() ? -1 : static_cast<int>(it - ids.begin());
}

int GeometricModel::objectIndex(geo::RobotId object) const {
  const auto& ids = world().objectIds();
  auto it = std::find(ids.begin(), ids.end(), object);
  return it == ids.end() ? -1 : static_cast<int>(it - ids.begin());
}

int GeometricModel::transferUnit(EntityId c, int inner, int grasp) const {
  auto it = transfer_.find({c, inner, grasp});
  return it == transfer_.end() ? -1 : it->second;
}

std::vector<int> GeometricModel::unitsOf(EntityId entity) const {
  std::vector<int> out;
  for (std::size_t u = 0; u < units_.size(); ++u)
    if (units_[u]->entity == entity) out.push_back(static_cast<int>(u));
  return out;
}

std::vector<bool> GeometricModel::reachVariables(int robotIndex) const {
  const geo::RobotId robot = world().robotIds()[static_cast<std::size_t>(robotIndex)];
  const std::vector<bool> moving = world().movingVariables(robot);
  std::vector<bool> out(moving.size(), false);
  for (const EntityInfo& c : problem_->entities) {
    if (c.kind != io::EntityKind::kComposition || c.robot != robot || c.reachGroup < 0) continue;
    const std::vector<bool> group = world().groupVariables(robot, c.reachGroup);
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = out[k] || (group[k] && !moving[k]);
  }
  return out;
}

int GeometricModel::addUnit(EntityId entity, int robotIndex, int grasp, int inner) {
  const auto& worldPtr = problem_->linked.world;
  auto u = std::make_unique<Unit>();
  u->entity = entity;
  u->robotIndex = robotIndex;
  u->grasp = grasp;
  u->inner = inner;
  const geo::RobotId robot = world().robotIds()[static_cast<std::size_t>(robotIndex)];
  u->robot = geo::ComposedRobot(robot);
  const std::string base = entity.valid() ? problem_->entity(entity).name : world().robot(robot).name();
  if (grasp >= 0) {
    const EntityInfo& c = problem_->entity(entity);
    const Unit& in = unit(inner);
    u->object = c.load;
    u->robot = in.robot.withGrasp(world(), c.load, grasp);
    // A composition of a composition names the grasps of every load: ".../transfer/side+top".
    const std::string& graspName = world().grasps(c.load)[static_cast<std::size_t>(grasp)].name;
    const std::size_t cut = in.name.find("/transfer/");
    u->name = base + "/transfer/" +
              (in.grasp >= 0 && cut != std::string::npos ? in.name.substr(cut + 10) + "+" : std::string()) + graspName;
    // The held values of the robot before, with the reach group at its carry values.
    u->held = in.held;
    for (const auto& [v, value] : c.carry)
      for (auto& h : u->held)
        if (h.first == v) h.second = value;
  } else {
    u->name = base + "/transit";
    const std::vector<bool> reach = reachVariables(robotIndex);
    const std::vector<double>& q0 = world().initialConfiguration(robot);
    for (std::size_t k = 0; k < reach.size(); ++k)
      if (reach[k]) u->held.emplace_back(static_cast<int>(k), q0[k]);
  }
  // Every roadmap of one robot uses the transit space (the same metric), so that path lengths
  // compare across roadmaps. It frees the reach groups of the robot's compositions too; each
  // roadmap's own samples hold them (`held`).
  if (grasp >= 0) {
    u->space = unit(transit_[static_cast<std::size_t>(robotIndex)]).space;
  } else {
    motion::RobotSpaceOptions so;
    if (!u->held.empty()) so.alsoMoving = reachVariables(robotIndex);
    u->space = motion::robotSpace(world(), u->robot, so);
  }
  u->checker = std::make_unique<motion::RobotChecker>(worldPtr, u->robot);
  u->validator = std::make_unique<motion::MotionValidator>(*u->space, *u->checker, options_.resolution);
  u->kappa = motion::displacementBound(world(), u->robot, *u->space);
  motion::GrowerOptions grower;
  grower.seed = options_.seed * 1000003u + units_.size();
  grower.maxConnectionDistance = options_.maxConnectionDistance;
  if (options_.certify) {
    u->clearance = std::make_unique<motion::RobotClearance>(worldPtr, u->robot);
    motion::CertifierOptions c;
    c.displacementBound = u->kappa;
    u->certifier = std::make_unique<motion::SegmentCertifier>(*u->space, *u->clearance, c);
    grower.certifier = u->certifier.get();
  }
  u->roadmap = std::make_unique<motion::Roadmap>(u->space, u->name);
  u->grower = std::make_unique<motion::VisibilityPrm>(
      *u->roadmap, *u->validator,
      u->held.empty() ? nullptr : std::make_unique<motion::HeldValuesSampler>(*u->space, u->held), grower);
  u->lazy = std::make_unique<motion::LazyValidator>(*u->roadmap, options_.resolution);
  if (options_.fineResolution > 0.0 && u->kappa > 0.0) {
    // A key no body's (hash of body id and pose) is expected to take.
    u->staticFine.key = 0x9e3779b97f4a7c15ull;
    u->staticFine.checker = u->checker.get();
    u->staticFine.name = "the static world (checked finely)";
    u->staticFine.resolution = options_.fineResolution / u->kappa;
  }
  u->roadmap->addMergeListener([this](motion::ComponentId, motion::ComponentId, motion::ComponentId) { ++version_; });
  u->roadmap->addNodeListener([this](NodeId, motion::ComponentId) { ++version_; });
  units_.push_back(std::move(u));
  return static_cast<int>(units_.size()) - 1;
}

void GeometricModel::buildUnits() {
  const geo::World& w = world();
  const auto& robots = w.robotIds();
  transit_.assign(robots.size(), -1);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const EntityId e = problem_->robotEntity(robots[i]);
    int u = addUnit(e, static_cast<int>(i), -1);
    transit_[i] = u;
    if (options_.kept) restoreRoadmap(u);
    Unit& un = unit(u);
    const Config q0 = toConfig(w.initialConfiguration(robots[i]));
    motion::AddResult r = addSpecific(un, q0);
    if (!r.ok())
      throw InputError(
          SourceLocation{w.source(), w.sourceLine(robots[i]), 0},
          "the initial configuration of robot '" + w.robot(robots[i]).name() + "' is invalid: " + r.failure);
    un.initialNode = r.node;
  }
  buildCompositionUnits();
  if (options_.kept)
    for (std::size_t u = robots.size(); u < units_.size(); ++u) restoreRoadmap(static_cast<int>(u));
  // Specific configurations of robot positions.
  for (std::size_t p = 0; p < problem_->positions.size(); ++p) {
    const PositionInfo& pos = problem_->positions[p];
    if (pos.links->at.kind != K::kConfiguration) continue;
    for (int u : unitsOf(pos.entity)) {
      motion::AddResult r = addSpecific(unit(u), toConfig(pos.links->at.configuration));
      if (!r.ok())
        throw InputError(pos.links->atWhere, "the configuration of position '" + pos.links->name + "' is invalid for " +
                                                 unit(u).name + ": " + r.failure);
    }
  }
  // Initial placements, and the poses that positions name.
  addInitialPlacements();
  for (std::size_t p = 0; p < problem_->positions.size(); ++p) {
    const PositionInfo& pos = problem_->positions[p];
    if (pos.links->at.kind != K::kPose) continue;
    const EntityInfo& o = problem_->entity(pos.entity);
    if (addPlacement(o.robot, pos.links->at.pose, -1) < 0)
      throw InputError(pos.links->atWhere, "the pose of position '" + pos.links->name + "' is in collision");
  }
  if (options_.kept) restorePlacements();
  // Learning units.
  for (std::size_t u = 0; u < units_.size(); ++u) {
    if (!units_[u]->entity.valid()) continue;
    LearningUnit lu;
    lu.kind = LearningUnit::Kind::kRoadmap;
    lu.unit = static_cast<int>(u);
    lu.name = "roadmap " + units_[u]->name;
    learning_.push_back(lu);
  }
  for (std::size_t p = 0; p < problem_->positions.size(); ++p) {
    const PositionInfo& pos = problem_->positions[p];
    const EntityInfo& e = problem_->entity(pos.entity);
    if (pos.links->at.kind == K::kRegion && e.kind != io::EntityKind::kObject) {
      for (int u : unitsOf(pos.entity)) {
        LearningUnit lu;
        lu.kind = LearningUnit::Kind::kRegion;
        lu.unit = u;
        lu.position = PositionId(static_cast<std::int32_t>(p));
        lu.name = "region " + pos.links->name + " in " + unit(u).name;
        learning_.push_back(lu);
      }
    }
    // Placements sampled at `any` and `region` positions; more grasp configurations at the fixed
    // placements of `initial` and `pose` positions, where inverse kinematics from other starts
    // finds others (a closed-form solver has one answer).
    const bool sampled = pos.links->at.kind == K::kAny || pos.links->at.kind == K::kRegion;
    const bool fixed = pos.links->at.kind == K::kInitial || pos.links->at.kind == K::kPose;
    if (e.kind == io::EntityKind::kObject && (sampled || fixed)) {
      for (std::size_t c = 0; c < problem_->entities.size(); ++c) {
        if (!samplers_[c] || problem_->entities[c].load != e.robot) continue;
        if (fixed && samplers_[c]->closedForm()) continue;
        LearningUnit lu;
        lu.kind = LearningUnit::Kind::kGraspPlacement;
        lu.position = PositionId(static_cast<std::int32_t>(p));
        lu.composition = EntityId(static_cast<std::int32_t>(c));
        lu.name = "grasp-placement " + problem_->entities[c].name + " at " + pos.links->name;
        learning_.push_back(lu);
      }
    }
  }
}

std::vector<int> GeometricModel::innerUnits(const EntityInfo& c) const {
  if (problem_->entity(c.inner).kind == io::EntityKind::kComposition) return unitsOf(c.inner);
  return {transit_[static_cast<std::size_t>(robotIndex(c.robot))]};
}

void GeometricModel::buildCompositionUnits() {
  // Compositions after the compositions they are built on (a robot holding several objects):
  // one transfer roadmap per roadmap of the holder before and grasp.
  samplers_.resize(problem_->entities.size());
  auto depth = [&](std::size_t e) {
    int d = 0;
    for (EntityId k(static_cast<std::int32_t>(e)); problem_->entity(k).kind == io::EntityKind::kComposition;
         k = problem_->entity(k).inner)
      ++d;
    return d;
  };
  std::vector<std::size_t> order;
  for (std::size_t e = 0; e < problem_->entities.size(); ++e)
    if (problem_->entities[e].kind == io::EntityKind::kComposition) order.push_back(e);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return depth(a) < depth(b); });
  for (std::size_t e : order) {
    const EntityInfo& c = problem_->entities[e];
    int ri = robotIndex(c.robot);
    const EntityId ce(static_cast<std::int32_t>(e));
    for (int in : innerUnits(c))
      for (int g : c.grasps) transfer_[{ce, in, g}] = addUnit(ce, ri, g, in);
    motion::GraspPlacementOptions o;
    o.grasps = c.grasps;
    // The sampler's inverse kinematics moves the robot's group and the composition's reach group
    // only.
    std::shared_ptr<const motion::ConfigurationSpace> space = unit(transit_[static_cast<std::size_t>(ri)]).space;
    if (!unit(transit_[static_cast<std::size_t>(ri)]).held.empty()) {
      motion::RobotSpaceOptions so;
      if (c.reachGroup >= 0) so.alsoMoving = world().groupVariables(c.robot, c.reachGroup);
      space = motion::robotSpace(world(), geo::ComposedRobot(c.robot), so);
    }
    try {
      samplers_[e] = std::make_unique<motion::GraspPlacementSampler>(problem_->linked.world, c.robot, c.load, space, o);
    } catch (const std::invalid_argument&) {
      samplers_[e].reset();  // this robot cannot hold the object anywhere: no grasp∩placement
    }
  }
}

int GeometricModel::addPlacement(geo::RobotId object, const Eigen::Isometry3d& pose, int surface, int support) {
  PlacementRecord rec;
  rec.object = object;
  rec.objectIndex = objectIndex(object);
  rec.pose = pose;
  rec.surface = surface;
  rec.support = support;
  rec.config = world().robot(object).configurationForBasePose(pose, 1e-3);
  ++objectChecks_;
  if (objectChecker_.inCollision(geo::ComposedRobot(object), rec.config)) return -1;
  rec.lift = liftOf(rec);
  placements_.push_back(std::move(rec));
  const int p = static_cast<int>(placements_.size()) - 1;
  addGraspsAt(p);
  return p;
}

void GeometricModel::addGraspsAt(int p, EntityId only) {
  const PlacementRecord rec = placements_[static_cast<std::size_t>(p)];
  for (std::size_t c = 0; c < problem_->entities.size(); ++c) {
    const EntityInfo& comp = problem_->entities[c];
    if (comp.kind != io::EntityKind::kComposition || comp.load != rec.object || !samplers_[c]) continue;
    if (only.valid() && only.index() != c) continue;
    const EntityId ce(static_cast<std::int32_t>(c));
    const int ri = robotIndex(comp.robot);
    // A closed-form solver has one answer; IK from random starts may need several tries to find
    // a configuration, and one free of the static world.
    const int attempts = samplers_[c]->closedForm() ? 1 : tuning::kGraspIkAttempts;
    for (int tu : innerUnits(comp)) {
      for (int g : comp.grasps) {
        const int fu = transferUnit(ce, tu, g);
        Unit& T = unit(tu);
        Unit& F = unit(fu);
        std::optional<Config> q;
        std::optional<GraspWays> ways;
        std::vector<Config> wayIn, wayOut;
        const std::vector<Config> seeds = graspSeeds(rec, tu, g);
        for (int k = 0; k < attempts && !q; ++k) {
          const Config* seed = k < static_cast<int>(seeds.size()) ? &seeds[static_cast<std::size_t>(k)] : nullptr;
          q = samplers_[c]->configFor(rec.pose, g, rng_, seed);
          if (q) q = withHeld(T, comp, g, *q);
          if (q && (!T.validator->isValid(*q) || !F.validator->isValid(*q))) q.reset();
          if (q && !(ways = armApproach(T, F, *q, rec.object, g, rec.lift))) q.reset();
          if (!q || comp.reachGroup < 0) continue;
          wayIn = ways->in.empty() ? std::vector<Config>{*q} : ways->in;
          wayOut = ways->out.empty() ? std::vector<Config>{*q} : ways->out;
          if (!reachBack(T, comp, wayIn) || !reachBack(F, comp, wayOut)) q.reset();
        }
        if (!q) continue;
        // Inverse kinematics may find a configuration already there (the only one, for a
        // gantry): no second node for it.
        bool known = false;
        for (int gi : placements_[static_cast<std::size_t>(p)].grasps) {
          const GraspRecord& other = grasps_[static_cast<std::size_t>(gi)];
          known = known || (other.transitUnit == tu && other.grasp == g &&
                            T.space->distance(T.roadmap->config(other.transitNode), *q) < 1e-3);
        }
        if (known) continue;
        if (comp.reachGroup < 0) {
          wayIn = std::move(ways->in);
          wayOut = std::move(ways->out);
        }
        const auto nodes = addGraspNodes(T, F, *q, wayIn, wayOut, rec.object, g);
        if (!nodes) continue;
        const auto [aNode, bNode] = *nodes;
        GraspRecord gr{p, ri, g, tu, aNode, fu, bNode};
        const int gi = static_cast<int>(grasps_.size());
        grasps_.push_back(gr);
        placements_[static_cast<std::size_t>(p)].grasps.push_back(gi);
        for (Unit* un : {&T, &F}) {
          NodeId n = un == &T ? aNode : bNode;
          if (un->nodeGrasp.size() <= n.index()) un->nodeGrasp.resize(n.index() + 1, -1);
          un->nodeGrasp[n.index()] = gi;
          un->graspNodes.push_back(gi);
        }
      }
    }
  }
}

std::vector<Config> GeometricModel::graspSeeds(const PlacementRecord& rec, int tu, int g) const {
  // The grasp configurations of the same object, grasp and roadmap at the other placements
  // nearest this one (at most tuning::kGraspIkSeeds): inverse kinematics from them first finds
  // configurations on the same branch, which the roadmap joins more easily, and converges more
  // often at the edge of the arm's reach than from random starts.
  std::vector<std::pair<double, int>> near;
  for (int gi : unit(tu).graspNodes) {  // the grasp records with a node in that roadmap
    const GraspRecord& other = grasps_[static_cast<std::size_t>(gi)];
    if (other.transitUnit != tu || other.grasp != g) continue;
    const PlacementRecord& at = placements_[static_cast<std::size_t>(other.placement)];
    const double d = (at.pose.translation() - rec.pose.translation()).norm();
    // Not the same pose: a start there gives the configuration known already.
    if (at.object != rec.object || d < 1e-6) continue;
    near.emplace_back(d, gi);
  }
  const std::size_t n = std::min(near.size(), static_cast<std::size_t>(tuning::kGraspIkSeeds));
  std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(n), near.end());
  std::vector<Config> out;
  for (std::size_t k = 0; k < n; ++k) {
    const GraspRecord& other = grasps_[static_cast<std::size_t>(near[k].second)];
    out.push_back(unit(tu).roadmap->config(other.transitNode));
  }
  return out;
}

void GeometricModel::addApproach(Unit& T, NodeId grasp, const Config& q, geo::RobotId object, int g) {
  // The way in to a resting object, as its grasp declares it (geometry::GraspApproach): the same
  // configuration with the base moved `distance` along the horizontal part of the approach
  // direction, joined to the grasp node by a straight edge when that motion is free of the
  // static world. Without it the edges out of a grasp node may lower the forks while they are
  // still under the load. Other robots (arms): armApproach.
  const geo::World& w = world();
  const std::optional<geo::GraspApproach>& approach = w.grasps(object)[static_cast<std::size_t>(g)].approach;
  if (!approach || approach->distance <= 0.0) return;
  const geo::Robot& robot = w.robot(T.robot.robot());
  const geo::Joint& base = robot.joints()[static_cast<std::size_t>(robot.baseJoint())];
  if (base.type != geo::JointType::kPlanar) return;
  auto frame = w.graspFrame(T.robot.robot(), object, g);
  if (!frame) return;
  const auto v = toStd(q);
  const Eigen::Vector3d out = robot.framePose(*frame, v).linear() * approach->direction;
  Eigen::Vector2d dir(out.x(), out.y());
  if (dir.norm() < 1e-6) return;
  dir.normalize();
  // The base's x, y are in the planar joint's frame: turn the world direction into it.
  const Eigen::Matrix3d r = base.origin.linear().transpose();
  const Eigen::Vector3d local = r * Eigen::Vector3d(dir.x(), dir.y(), 0.0);
  Config back = q;
  const int x = robot.firstVariable(robot.baseJoint());
  back[x] += approach->distance * local.x();
  back[x + 1] += approach->distance * local.y();
  if (!T.space->satisfiesBounds(back) || !T.validator->isValid(back)) return;
  if (!T.validator->checkMotion(back, q)) return;
  motion::AddResult a = T.grower->addConfiguration(back);
  if (!a.ok()) return;
  T.roadmap->addEdge(a.node, grasp);
}

GeoState GeometricModel::initialState(const task::FactSet& facts) const {
  GeoState s;
  for (std::size_t i = 0; i < transit_.size(); ++i) s.robots.push_back({transit_[i], unit(transit_[i]).initialNode});
  for (int p : initialPlacement_) s.objects.push_back({p, -1, -1});
  s.absent.assign(initialPlacement_.size(), false);
  applyEffects(s, facts.view());
  return s;
}

void GeometricModel::applyEffects(GeoState& s, task::StateView facts) const {
  for (const EffectInfo& e : problem_->effects) {
    bool value = e.fact ? facts.contains(*e.fact) : e.constantValue;
    int k = objectIndex(e.object);
    if (k >= 0) s.absent[static_cast<std::size_t>(k)] = value != e.links->presentWhile;
  }
}

bool GeometricModel::nodeSatisfies(int u, NodeId n, PositionId p, const GeoState& s) const {
  const Unit& un = unit(u);
  const io::PositionSpec& at = problem_->position(p).links->at;
  switch (at.kind) {
    case K::kInitial: return n == un.initialNode;
    case K::kAny: return true;
    case K::kConfiguration: {
      const Config q = toConfig(at.configuration);
      return un.space->distance(q, un.roadmap->config(n)) < 1e-6;
    }
    case K::kRegion: {
      if (un.nodeBase.size() <= n.index()) {
        un.nodeBase.resize(un.roadmap->nodeCount());
        un.nodeBaseKnown.resize(un.roadmap->nodeCount(), 0);
      }
      if (!un.nodeBaseKnown[n.index()]) {
        un.nodeBase[n.index()] = io::basePlanar(world().robot(un.robot.robot()), toStd(un.roadmap->config(n)));
        un.nodeBaseKnown[n.index()] = 1;
      }
      const Eigen::Vector3d& b = un.nodeBase[n.index()];
      return at.region->contains(b.x(), b.y(), b.z());
    }
    case K::kGraspPlacement: {
      const int g = graspAt(u, n);
      if (g < 0) return false;
      const GraspRecord& gr = grasps_[static_cast<std::size_t>(g)];
      const PlacementRecord& rec = placements_[static_cast<std::size_t>(gr.placement)];
      if (rec.object != at.objectId) return false;
      if (at.region && !at.region->contains(rec.pose.translation().x(), rec.pose.translation().y(), yawOf(rec.pose)))
        return false;
      if (!at.surfaces.empty() && !surfaceAllowed(at.surfaces, rec.surface)) return false;
      if (!supported(gr.placement, s)) return false;
      // A robot (or a composition holding other objects) takes the object where it rests now.
      if (gr.transitUnit == u) {
        const ObjectAt& o = s.objects[static_cast<std::size_t>(rec.objectIndex)];
        if (o.holder >= 0 || o.placement != gr.placement) return false;
      }
      return true;
    }
    default: return false;
  }
}

std::vector<NodeId> GeometricModel::accessible(int u, NodeId from, PositionId p, const GeoState& s) const {
  const Unit& un = unit(u);
  std::vector<NodeId> out;
  const motion::ComponentId comp = un.roadmap->componentOf(from);
  const K kind = problem_->position(p).links->at.kind;
  if (kind == K::kGraspPlacement) {
    for (int g : un.graspNodes) {
      const GraspRecord& gr = grasps_[static_cast<std::size_t>(g)];
      NodeId n = gr.transitUnit == u ? gr.transitNode : gr.transferNode;
      if (un.roadmap->componentOf(n) == comp && nodeSatisfies(u, n, p, s)) out.push_back(n);
    }
  } else if (kind == K::kInitial) {
    if (un.initialNode.valid() && un.roadmap->componentOf(un.initialNode) == comp) out.push_back(un.initialNode);
  } else {
    for (NodeId n : un.roadmap->componentNodes(comp))
      if (nodeSatisfies(u, n, p, s)) out.push_back(n);
  }
  if (!std::is_sorted(out.begin(), out.end())) std::sort(out.begin(), out.end());
  return out;
}

bool GeometricModel::anyNodeSatisfies(int u, PositionId p, const GeoState& s) const {
  const Unit& un = unit(u);
  const K kind = problem_->position(p).links->at.kind;
  if (kind == K::kGraspPlacement) {
    for (int g : un.graspNodes) {
      const GraspRecord& gr = grasps_[static_cast<std::size_t>(g)];
      if (nodeSatisfies(u, gr.transitUnit == u ? gr.transitNode : gr.transferNode, p, s)) return true;
    }
    return false;
  }
  for (std::size_t n = 0; n < un.roadmap->nodeCount(); ++n)
    if (nodeSatisfies(u, NodeId(static_cast<std::int32_t>(n)), p, s)) return true;
  return false;
}

motion::ValidityChecker* GeometricModel::obstacleFor(Unit& un, const geo::ComposedRobot& other, const Config& q,
                                                     std::uint64_t& key, std::string& name) {
  const auto v = toStd(q);
  key = motion::obstacleKey(other, v);
  auto it = un.bodies.find(key);
  if (it == un.bodies.end()) {
    it = un.bodies
             .emplace(key, std::make_unique<motion::BodyObstacle>(un.checker->collisionChecker(), un.robot, other, v))
             .first;
    it->second->setSweepTest(*un.space, un.kappa);
  }
  name = it->second->name();
  return it->second.get();
}

motion::ValidityChecker* GeometricModel::objectObstacleFor(Unit& un, int placement, std::uint64_t& key,
                                                           std::string& name) {
  const PlacementRecord& rec = placements_[static_cast<std::size_t>(placement)];
  key = motion::obstacleKey(rec.object, rec.pose);
  auto it = un.bodies.find(key);
  if (it == un.bodies.end()) {
    it = un.bodies
             .emplace(key, std::make_unique<motion::BodyObstacle>(un.checker->collisionChecker(), un.robot, rec.object,
                                                                  rec.pose))
             .first;
    it->second->setSweepTest(*un.space, un.kappa);
  }
  name = it->second->name();
  return it->second.get();
}

std::vector<motion::Obstacle> GeometricModel::obstaclesFor(int u, const GeoState& s, std::vector<int>& kinds) {
  Unit& un = unit(u);
  std::vector<motion::Obstacle> out;
  kinds.clear();
  for (std::size_t j = 0; j < s.robots.size(); ++j) {
    if (static_cast<int>(j) == un.robotIndex) continue;
    const Unit& other = unit(s.robots[j].unit);
    motion::Obstacle o;
    o.checker = obstacleFor(un, other.robot, other.roadmap->config(s.robots[j].node), o.key, o.name);
    out.push_back(o);
    kinds.push_back(static_cast<int>(j));
  }
  for (std::size_t k = 0; k < s.objects.size(); ++k) {
    const ObjectAt& o = s.objects[k];
    if (o.holder >= 0 || s.absent[k] || o.placement < 0) continue;
    motion::Obstacle ob;
    ob.checker = objectObstacleFor(un, o.placement, ob.key, ob.name);
    out.push_back(ob);
    kinds.push_back(-1 - static_cast<int>(k));
  }
  return out;
}

void Blockers::add(const Blockers& other) {
  for (const auto& n : other.names)
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  objects.insert(objects.end(), other.objects.begin(), other.objects.end());
  robots.insert(robots.end(), other.robots.begin(), other.robots.end());
  searchLimited = searchLimited || other.searchLimited;
}

MotionAnswer GeometricModel::findPath(int u, NodeId from, std::span<const NodeId> targets, const GeoState& s) {
  MotionAnswer answer;
  Blockers& blockers = answer.blockers;
  std::vector<int> kinds;
  std::vector<motion::Obstacle> obstacles = obstaclesFor(u, s, kinds);
  Unit& un = unit(u);
  // Checked finely (GeometricOptions::fineResolution): the movable obstacles, and the static
  // world again.
  constexpr int kStatic = std::numeric_limits<int>::min();
  if (un.staticFine.checker) {
    for (motion::Obstacle& o : obstacles) o.resolution = un.staticFine.resolution;
    obstacles.push_back(un.staticFine);
    kinds.push_back(kStatic);
  }
  auto report = [&](const std::string& name, int kind) {
    if (std::find(blockers.names.begin(), blockers.names.end(), name) == blockers.names.end())
      blockers.names.push_back(name);
    if (kind == kStatic) return;
    if (kind < 0) blockers.objects.push_back(-1 - kind);
    if (kind >= 0) blockers.robots.push_back(kind);
  };
  // The targets first: when every one of them is taken, say by what (the lazy search would only
  // find them excluded by earlier verdicts, and name nothing).
  std::vector<NodeId> free;
  std::vector<std::size_t> takenBy;
  for (NodeId t : targets) {
    bool ok = true;
    for (std::size_t i = 0; i < obstacles.size() && ok; ++i)
      if (!un.lazy->nodeValid(t, obstacles[i])) {
        ok = false;
        takenBy.push_back(i);
      }
    if (ok) free.push_back(t);
  }
  if (free.empty()) {
    for (std::size_t i : takenBy) report(obstacles[i].name, kinds[i]);
    return answer;
  }
  const NodeId start[1] = {from};
  motion::LazyPathResult r = un.lazy->findPath(start, free, obstacles, StopCondition::stepLimit(options_.pathSearches));
  if (!r.path) {
    blockers.searchLimited = r.stopped;
    for (const motion::Blockage& b : r.blockages) report(obstacles[b.obstacle].name, kinds[b.obstacle]);
    return answer;
  }
  MotionPath& m = answer.path.emplace();
  m.unit = u;
  m.nodes = r.path->nodes;
  for (motion::EdgeId e : r.path->edges) m.length += un.roadmap->edge(e).cost;
  return answer;
}

bool GeometricModel::certifyStatic(const MotionPath& path) {
  Unit& un = unit(path.unit);
  if (!un.staticFine.checker) return true;
  if (!un.certifier) {
    un.clearance = std::make_unique<motion::RobotClearance>(problem_->linked.world, un.robot);
    motion::CertifierOptions c;
    c.displacementBound = un.kappa;
    un.certifier = std::make_unique<motion::SegmentCertifier>(*un.space, *un.clearance, c);
  }
  bool all = true;
  for (std::size_t i = 0; i + 1 < path.nodes.size(); ++i) {
    const motion::EdgeId e = un.roadmap->findEdge(path.nodes[i], path.nodes[i + 1]);
    if (!e.valid() || un.certifiedEdges.contains(e.value())) continue;
    if (un.condemnedEdges.contains(e.value())) {
      all = false;
      continue;
    }
    if (un.certifier->certify(un.roadmap->config(path.nodes[i]), un.roadmap->config(path.nodes[i + 1]))) {
      un.certifiedEdges.insert(e.value());
    } else {
      condemn(path.unit, e);
      all = false;
    }
  }
  return all;
}

void GeometricModel::condemn(int u, motion::EdgeId e) {
  Unit& un = unit(u);
  un.lazy->condemn(e, un.staticFine.key);
  un.condemnedEdges.insert(e.value());
}

bool GeometricModel::crossesCondemned(const MotionPath& path) const {
  const Unit& un = unit(path.unit);
  if (un.condemnedEdges.empty()) return false;
  for (std::size_t i = 0; i + 1 < path.nodes.size(); ++i) {
    const motion::EdgeId e = un.roadmap->findEdge(path.nodes[i], path.nodes[i + 1]);
    if (e.valid() && un.condemnedEdges.contains(e.value())) return true;
  }
  return false;
}

bool GeometricModel::configurationFree(int u, NodeId n, const GeoState& s) {
  std::vector<int> kinds;
  std::vector<motion::Obstacle> obstacles = obstaclesFor(u, s, kinds);
  for (const motion::Obstacle& o : obstacles)
    if (!unit(u).lazy->nodeValid(n, o)) return false;
  return true;
}

bool GeometricModel::placementFree(int placement, const GeoState& s, int exceptRobot) {
  const PlacementRecord& rec = placements_.at(static_cast<std::size_t>(placement));
  geo::ObstacleSet set(world());
  for (std::size_t j = 0; j < s.robots.size(); ++j) {
    if (static_cast<int>(j) == exceptRobot) continue;
    const Unit& other = unit(s.robots[j].unit);
    set.add(other.robot, toStd(other.roadmap->config(s.robots[j].node)));
  }
  for (std::size_t k = 0; k < s.objects.size(); ++k) {
    const ObjectAt& o = s.objects[k];
    if (static_cast<int>(k) == rec.objectIndex || o.holder >= 0 || s.absent[k] || o.placement < 0) continue;
    set.addObject(world().objectIds()[k], placements_[static_cast<std::size_t>(o.placement)].pose);
  }
  ++objectChecks_;
  return !objectChecker_.collidesWithObstacles(geo::ComposedRobot(rec.object), rec.config, set);
}

std::vector<LearningUnitId> GeometricModel::roadmapLearning(int u) const {
  std::vector<LearningUnitId> out;
  for (std::size_t i = 0; i < learning_.size(); ++i)
    if (learning_[i].kind == LearningUnit::Kind::kRoadmap && learning_[i].unit == u)
      out.push_back(LearningUnitId(static_cast<std::int32_t>(i)));
  return out;
}

std::vector<LearningUnitId> GeometricModel::learningFor(EntityId entity, PositionId p) const {
  std::vector<LearningUnitId> out;
  const PositionInfo& pos = problem_->position(p);
  const EntityInfo& owner = problem_->entity(pos.entity);
  if (owner.kind == io::EntityKind::kObject) {
    // A place of `entity` (a composition) at object position p.
    for (std::size_t i = 0; i < learning_.size(); ++i)
      if (learning_[i].kind == LearningUnit::Kind::kGraspPlacement && learning_[i].position == p &&
          learning_[i].composition == entity)
        out.push_back(LearningUnitId(static_cast<std::int32_t>(i)));
    for (int u : unitsOf(entity))
      for (LearningUnitId l : roadmapLearning(u)) out.push_back(l);
    return out;
  }
  for (int u : unitsOf(pos.entity)) {
    for (LearningUnitId l : roadmapLearning(u)) out.push_back(l);
    for (std::size_t i = 0; i < learning_.size(); ++i)
      if (learning_[i].kind == LearningUnit::Kind::kRegion && learning_[i].unit == u && learning_[i].position == p)
        out.push_back(LearningUnitId(static_cast<std::int32_t>(i)));
  }
  // A motion to a grasp of an object at a fixed placement: more grasp configurations there, for
  // the compositions that take it from this entity or leave it.
  const io::PositionSpec& at = pos.links->at;
  if (at.kind == K::kGraspPlacement) {
    for (std::size_t i = 0; i < learning_.size(); ++i) {
      const LearningUnit& lu = learning_[i];
      if (lu.kind != LearningUnit::Kind::kGraspPlacement) continue;
      const EntityInfo& c = problem_->entity(lu.composition);
      if (c.load == at.objectId && (c.inner == pos.entity || lu.composition == pos.entity) && atFixedPlacement(lu))
        out.push_back(LearningUnitId(static_cast<std::int32_t>(i)));
    }
  }
  return out;
}

std::uint64_t GeometricModel::collisionChecks() const {
  std::uint64_t n = objectChecker_.stats().checks;
  for (const auto& u : units_) n += u->checker->collisionChecker().stats().checks;
  return n;
}

std::size_t GeometricModel::totalNodes() const {
  std::size_t n = 0;
  for (const auto& u : units_) n += u->roadmap->nodeCount();
  return n;
}

std::vector<double> GeometricModel::toVector(const Config& q) const { return toStd(q); }

std::vector<RoadmapDrawing> GeometricModel::drawings() const {
  std::vector<RoadmapDrawing> out;
  for (const auto& un : units_) {
    RoadmapDrawing d;
    d.name = un->name;
    d.robot = un->robot.robot();
    for (std::size_t n = 0; n < un->roadmap->nodeCount(); ++n)
      d.nodes.push_back(toVector(un->roadmap->config(NodeId(static_cast<std::int32_t>(n)))));
    for (std::size_t e = 0; e < un->roadmap->edgeCount(); ++e) {
      const auto& edge = un->roadmap->edge(motion::EdgeId(static_cast<std::int32_t>(e)));
      d.edges.push_back({static_cast<int>(edge.a.value()), static_cast<int>(edge.b.value())});
    }
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace asymov::hybrid
