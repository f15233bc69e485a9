#pragma once
// The geometric side of the hybrid search (paper §2 and §4): one roadmap per robot (transit)
// and per composition and grasp (transfer), each built as if its robot were alone among the
// static obstacles; the object placements found so far with, for each, the configurations of
// every robot that can grasp the object there (the grasp∩placement nodes, shared by a robot's
// transit roadmap and the composition's transfer roadmap: the links between roadmaps); the
// node sets of symbolic positions; the learning units that grow all of it; and the validation
// of a motion against the other robots and objects where they are (lazy, cached by obstacle
// key).
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/rng.hpp"
#include "geometry/collision.hpp"
#include "hybrid/kept_roadmaps.hpp"
#include "hybrid/problem.hpp"
#include "hybrid/result.hpp"
#include "motion/grasp_sampler.hpp"
#include "motion/lazy_validation.hpp"
#include "motion/roadmap.hpp"
#include "motion/robot_adapter.hpp"
#include "motion/visibility_prm.hpp"
#include "task/state_registry.hpp"

namespace asymov::hybrid {

struct GeometricOptions {
  double resolution = 0.02;  // local-planner resolution (metric units)
  // Roadmap edges also certified free by clearance (motion/certify.hpp): about 4x slower; off by
  // default, the final trajectories being re-checked finely and independently (src/post).
  bool certify = false;
  std::uint64_t seed = 1;
  std::size_t prmStepsPerLearning = 20;   // visibility-PRM steps of one learning action
  std::size_t samplesPerLearning = 10;    // region draws of one learning action
  std::size_t placementsPerLearning = 1;  // grasp∩placement draws of one learning action
  double maxConnectionDistance = 6.0;
  std::size_t pathSearches = 100;  // lazy re-searches of one motion validation
  // Validation checks every edge of a path the search would use, against the movable
  // obstacles and once more against the static world, so that no point of the robot (or its
  // load) moves more than this between two checked configurations (metres; the final check of
  // the trajectories, src/post, samples as finely). Roadmap edges are grown at `resolution` in
  // the metric, which lets a load far out on the forks cut a wall's corner by a few
  // centimetres; the static verdicts are kept per edge. 0: movable obstacles at `resolution`,
  // the static world not checked again.
  double fineResolution = 0.01;
  // Roadmaps learnt before in the same world (`solve --roadmaps`, kept_roadmaps.hpp): the model
  // starts from them instead of empty ones. Their fingerprint must be this problem's and these
  // options' (InputError, exit kRoadmapsMismatch, otherwise).
  std::shared_ptr<const KeptRoadmaps> kept;
};

// Where one world robot is: a node of one of its roadmaps (transit, or the transfer roadmap of
// what it holds).
struct RobotAt {
  int unit = -1;
  motion::NodeId node;
  friend bool operator==(const RobotAt&, const RobotAt&) = default;
};
// Where one world object is: resting at a placement, or held by a robot (index into
// World::robotIds()) with a grasp.
struct ObjectAt {
  int placement = -1;
  int holder = -1;
  int grasp = -1;
  friend bool operator==(const ObjectAt&, const ObjectAt&) = default;
};
// The geometric part of a hybrid state.
struct GeoState {
  std::vector<RobotAt> robots;    // per World::robotIds()
  std::vector<ObjectAt> objects;  // per World::objectIds()
  std::vector<bool> absent;       // per World::objectIds(): not an obstacle now (effects)
  friend bool operator==(const GeoState&, const GeoState&) = default;
};

// A roadmap of one (composed) robot.
struct Unit {
  std::string name;          // "forklift-1/transit", "forklift-1-with-flat-box/transfer/end-a"
  EntityId entity;           // the robot or composition entity (invalid: a world robot no entity names)
  int robotIndex = -1;       // index into World::robotIds()
  int grasp = -1;            // transfer roadmaps: the grasp
  geometry::RobotId object;  // transfer roadmaps: the load it took last
  // Transfer roadmaps: the roadmap of the robot before it took `object` (its transit roadmap, or
  // a transfer roadmap of the composition holding what it took before).
  int inner = -1;
  // Joint groups (docs/links-format.md): the configuration values (index, value) that this
  // roadmap's own samples hold, the reach groups of the robot's compositions at their rest
  // (initial) or carry values; the growth moves the rest. Empty: every free value is sampled.
  std::vector<std::pair<int, double>> held;
  geometry::ComposedRobot robot;
  std::shared_ptr<const motion::ConfigurationSpace> space;
  std::unique_ptr<motion::RobotChecker> checker;
  std::unique_ptr<motion::MotionValidator> validator;
  std::unique_ptr<motion::RobotClearance> clearance;
  std::unique_ptr<motion::SegmentCertifier> certifier;
  std::unique_ptr<motion::Roadmap> roadmap;
  std::unique_ptr<motion::VisibilityPrm> grower;
  std::unique_ptr<motion::LazyValidator> lazy;
  std::unordered_map<std::uint64_t, std::unique_ptr<motion::BodyObstacle>> bodies;
  double kappa = 0.0;  // motion::displacementBound of this robot in this space (bodies' sweep test)
  // The static world as an obstacle of lazy validation at GeometricOptions::fineResolution.
  motion::Obstacle staticFine;
  std::unordered_set<std::int32_t> certifiedEdges, condemnedEdges;  // certifyStatic: proven free, or not
  std::vector<int> nodeGrasp;   // per node: index into GeometricModel::grasps(), or -1
  std::vector<int> graspNodes;  // grasp records with a node in this roadmap
  motion::NodeId initialNode;   // transit roadmaps
  motion::GrowthStats growth;   // every learning action on it
  // Per node, filled on first use: the base's planar pose (x, y, yaw) for `region` positions
  // (nodes never move once added).
  mutable std::vector<Eigen::Vector3d> nodeBase;
  mutable std::vector<char> nodeBaseKnown;
};

// A stable placement of an object found so far.
struct PlacementRecord {
  geometry::RobotId object;
  int objectIndex = -1;  // index into World::objectIds()
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::vector<double> config;  // the object's configuration for the pose
  int surface = -1;            // -1: the initial pose
  // Stacking: the placement (index into GeometricModel::placements()) of the object this one
  // rests on, -1 when it rests on the static world. It is where the object can be only while
  // that object rests there.
  int support = -1;
  std::vector<int> grasps;  // grasp records at this placement
  // The straight way up off the support (world coordinates: the surface's normal times the
  // placement's `lift`), that an arm's gripper follows with the object after it takes it; zero
  // when the placement has none.
  Eigen::Vector3d lift = Eigen::Vector3d::Zero();
};

// A grasp∩placement configuration: robot `robotIndex` holds the object of `placement` with
// grasp `grasp`; the same configuration is node `transitNode` of the roadmap the robot is in
// before it takes the object (its transit roadmap, or the transfer roadmap of what it holds
// already) and node `transferNode` of the composition's transfer roadmap for that grasp.
struct GraspRecord {
  int placement = -1;
  int robotIndex = -1;
  int grasp = -1;
  int transitUnit = -1;
  motion::NodeId transitNode;
  int transferUnit = -1;
  motion::NodeId transferNode;
};

// What a learning action grows.
struct LearningUnit {
  enum class Kind { kRoadmap, kRegion, kGraspPlacement };
  Kind kind = Kind::kRoadmap;
  std::string name;
  int unit = -1;         // kRoadmap, kRegion: the roadmap
  PositionId position;   // kRegion: the robot position; kGraspPlacement: the object's position
  EntityId composition;  // kGraspPlacement: the composition entity
  std::uint64_t calls = 0;
  std::uint64_t useful = 0;  // calls that added a node with a new component, a merge or a grasp
  double seconds = 0.0;
  std::uint64_t checks = 0;  // collision checks made (the work, independent of the machine)
};

struct LearningOutcome {
  std::size_t nodesAdded = 0;
  std::size_t merges = 0;
  std::size_t placements = 0;
  double seconds = 0.0;
  std::uint64_t checks = 0;
  bool useful() const { return merges > 0 || placements > 0 || nodesAdded > 0; }
};

// A motion found valid against the other robots and objects.
struct MotionPath {
  int unit = -1;
  std::vector<motion::NodeId> nodes;
  double length = 0.0;
};

// What stood in the way of a motion: names for the explanation, indices for adaptation.
struct Blockers {
  std::vector<std::string> names;
  std::vector<int> objects;    // World::objectIds() indices
  std::vector<int> robots;     // World::robotIds() indices
  bool searchLimited = false;  // the lazy search ran out of its searches
  // Adds another answer's blockers (a name once; indices as they come).
  void add(const Blockers& other);
};

// The answer to a motion question: the path, or what blocked it.
struct MotionAnswer {
  std::optional<MotionPath> path;
  Blockers blockers;
};

class GeometricModel {
 public:
  GeometricModel(std::shared_ptr<const HybridProblem> problem, GeometricOptions options);
  ~GeometricModel();
  GeometricModel(const GeometricModel&) = delete;
  GeometricModel& operator=(const GeometricModel&) = delete;

  const HybridProblem& problem() const { return *problem_; }
  const geometry::World& world() const { return problem_->world(); }
  const GeometricOptions& options() const { return options_; }

  // ---- the data
  std::size_t unitCount() const { return units_.size(); }
  Unit& unit(int u) { return *units_.at(static_cast<std::size_t>(u)); }
  const Unit& unit(int u) const { return *units_.at(static_cast<std::size_t>(u)); }
  int transitUnit(int robotIndex) const { return transit_.at(static_cast<std::size_t>(robotIndex)); }
  // The transfer roadmap of composition entity `c` for `grasp`, taken from the robot in unit
  // `inner` (its transit roadmap, or a transfer roadmap of c's inner composition); -1 when none.
  int transferUnit(EntityId c, int inner, int grasp) const;
  // Roadmaps of an entity (one for a robot, one per grasp for a composition).
  std::vector<int> unitsOf(EntityId entity) const;
  const std::vector<PlacementRecord>& placements() const { return placements_; }
  const std::vector<GraspRecord>& grasps() const { return grasps_; }
  const std::vector<LearningUnit>& learningUnits() const { return learning_; }
  const LearningUnit& learningUnit(LearningUnitId l) const { return learning_.at(l.index()); }
  int robotIndex(geometry::RobotId robot) const;    // index into World::robotIds(), -1
  int objectIndex(geometry::RobotId object) const;  // index into World::objectIds(), -1

  // The world state at the start: robots at their initial nodes, objects at initial placements.
  GeoState initialState(const task::FactSet& facts) const;
  // Object presence from the symbolic facts (links effects).
  void applyEffects(GeoState& state, task::StateView facts) const;

  // ---- symbolic positions
  // Does node n of unit u satisfy robot/composition position p, in state `s` (a robot's
  // grasp∩placement position needs the grasped object to rest where the node grasps it)?
  bool nodeSatisfies(int u, motion::NodeId n, PositionId p, const GeoState& s) const;
  // Does placement `placement` satisfy object position p?
  bool placementSatisfies(int placement, PositionId p) const;
  // Stacking (the paper's constraint lists): is the object a placement rests on (if any) there in
  // s, resting where the placement needs it? And the first object (index into
  // World::objectIds()) resting on placement `placement` in s, -1 when none: an object with
  // something on it cannot be taken.
  bool supported(int placement, const GeoState& s) const;
  int restingOn(int placement, const GeoState& s) const;
  // The accessibility list: nodes of u satisfying p in the component of `from`.
  std::vector<motion::NodeId> accessible(int u, motion::NodeId from, PositionId p, const GeoState& s) const;
  // Does any node of u satisfy p in state s, anywhere (for the heuristic)?
  bool anyNodeSatisfies(int u, PositionId p, const GeoState& s) const;

  // ---- validation against the others (§5.4); geometric_answers.hpp asks these for one action
  // The cheapest path in unit u from `from` to one of `targets`, free of every robot and object
  // of `s` except robot `robotIndex` itself (and what it holds). Without a path, the answer says
  // what blocked (the last searches' blockages) and whether the lazy search ran out of its
  // searches (GeometricOptions::pathSearches).
  MotionAnswer findPath(int u, motion::NodeId from, std::span<const motion::NodeId> targets, const GeoState& s);
  // Proves every edge of `path` free of the static world by clearance (motion/certify.hpp; once
  // per edge). An edge that cannot be proven free is condemned: validation avoids it from now
  // on. False when one was.
  bool certifyStatic(const MotionPath& path);
  // Condemns edge e of unit u: validation holds it blocked from now on (certifyStatic does it to
  // an edge it cannot prove free).
  void condemn(int u, motion::EdgeId e);
  // Does `path` cross an edge condemned so far?
  bool crossesCondemned(const MotionPath& path) const;
  // Is robot `robotIndex` at node n of u free of the others in s?
  bool configurationFree(int u, motion::NodeId n, const GeoState& s);
  // Is the object of `placement` free of every robot (but `exceptRobot`) and object of s?
  bool placementFree(int placement, const GeoState& s, int exceptRobot);

  // ---- learning
  // `context`: the state the search learns from; placements on movable objects are sampled on
  // them where they rest there (without it, where they start).
  LearningOutcome learn(LearningUnitId learningUnit, const GeoState* context = nullptr);
  // Learning units useful for a motion of `entity` to position `p`, or a place at object
  // position `p` by composition `entity` (its kind says which).
  std::vector<LearningUnitId> learningFor(EntityId entity, PositionId p) const;
  std::vector<LearningUnitId> roadmapLearning(int unit) const;
  // Does grasp∩placement unit lu add configurations at a fixed placement (an object's
  // `initial` or `pose` position) rather than sample placements?
  bool atFixedPlacement(const LearningUnit& lu) const;

  // What stays true in every problem of this world (kept_roadmaps.hpp): every roadmap with its
  // verdicts, and the placements on static surfaces with their grasp records.
  KeptRoadmaps kept() const;

  // Every roadmap as a drawing (the viewer's toggles).
  std::vector<RoadmapDrawing> drawings() const;

  // ---- statistics
  std::uint64_t collisionChecks() const;
  std::size_t totalNodes() const;

  // The grasp record (index into grasps()) of node n of unit u, -1 when the node grasps nothing.
  int graspAt(int u, motion::NodeId n) const {
    const Unit& un = unit(u);
    return n.index() < un.nodeGrasp.size() ? un.nodeGrasp[n.index()] : -1;
  }
  // The world configuration of a robot at (unit, node).
  const motion::Config& config(int u, motion::NodeId n) const { return unit(u).roadmap->config(n); }
  // The snapshot of where everything is (for the solution).
  std::vector<double> toVector(const motion::Config& q) const;

  // A stable id of the roadmaps' connectivity (changes whenever a component merges or a node is
  // added): for re-trying pending actions.
  std::uint64_t version() const { return version_; }

 private:
  void buildUnits();
  // The roadmaps composition c takes its object from: its robot's transit roadmap, or every
  // roadmap of the composition it is built on.
  std::vector<int> innerUnits(const EntityInfo& c) const;
  // The transfer roadmaps and grasp∩placement samplers of the compositions.
  void buildCompositionUnits();
  int addUnit(EntityId entity, int robotIndex, int grasp, int inner = -1);
  // The values of `robotIndex` that reach groups of its compositions move (and its own group
  // does not).
  std::vector<bool> reachVariables(int robotIndex) const;
  // The grasp node configuration q of composition `c` taken from unit T, with every value
  // outside c's reach group that T holds set to T's value; nullopt when that moves the grasp's
  // attachment frame (a held value in its chain).
  std::optional<motion::Config> withHeld(const Unit& T, const EntityInfo& c, int grasp, motion::Config q) const;
  // The way from a grasp node's approach end `out` back to the values unit u holds (the reach
  // group of `c` moving alone), appended to `way` when it is free; false when it is not.
  bool reachBack(Unit& u, const EntityInfo& c, std::vector<motion::Config>& way) const;
  int addPlacement(geometry::RobotId object, const Eigen::Isometry3d& pose, int surface, int support = -1);
  void addInitialPlacements();
  // ---- roadmaps kept from before (geometric_model_kept.cpp)
  // Refuses kept roadmaps of another world (fingerprint), before any unit is built.
  void checkKept() const;
  // The kept roadmap of unit u (built, still empty): its nodes, edges and verdicts.
  void restoreRoadmap(int u);
  // The kept placements and their grasp records, once every unit has its roadmap.
  void restorePlacements();
  // A specific configuration of unit u: a kept node at exactly q (the problem before started
  // there too), else added (motion::RoadmapGrower::addConfiguration).
  motion::AddResult addSpecific(Unit& un, const motion::Config& q);
  [[noreturn]] void failKept(const std::string& message, bool mismatch) const;
  // The grasp∩placement nodes of every composition (or of `only`) at the placement.
  void addGraspsAt(int placement, EntityId only = EntityId());
  // Starts for the inverse kinematics of a grasp node (addGraspsAt).
  std::vector<motion::Config> graspSeeds(const PlacementRecord& placement, int transitUnit, int grasp) const;
  void addApproach(Unit& transit, motion::NodeId node, const motion::Config& q, geometry::RobotId object, int grasp);
  // The lift of `placement`'s object off its support, when a placement of it with a `lift`
  // rests it there (PlacementRecord::lift).
  Eigen::Vector3d liftOf(const PlacementRecord& placement) const;
  // The straight ways of an arm (a robot without a planar base) out of grasp `grasp` at q, q
  // first: `in`, the grasp's approach, backing off without the object (checked free of the
  // static world in the transit unit); `out`, with the object: the placement's `lift` when it
  // is not zero, else the approach again (checked in the transfer unit). A way is empty when
  // there is none for this robot (or the base is planar: addApproach); nullopt when one is
  // blocked or inverse kinematics cannot follow it.
  struct GraspWays {
    std::vector<motion::Config> in, out;
  };
  std::optional<GraspWays> armApproach(Unit& transit, Unit& transfer, const motion::Config& q,
                                       geometry::RobotId object, int grasp, const Eigen::Vector3d& lift);
  // The grasp nodes of q in the transit and the transfer unit, with the approach `way`
  // (armApproach) or, when it is empty, joined to the roadmaps directly (and addApproach).
  // With a reach group, the ways differ after the approach: each ends where its unit's own
  // samples hold the group (reachBack).
  std::optional<std::pair<motion::NodeId, motion::NodeId>> addGraspNodes(Unit& transit, Unit& transfer,
                                                                         const motion::Config& q,
                                                                         const std::vector<motion::Config>& wayIn,
                                                                         const std::vector<motion::Config>& wayOut,
                                                                         geometry::RobotId object, int grasp);
  // One learning action of un's roadmap with the objects where `context` rests them as
  // obstacles as well as the static world.
  motion::GrowthStats learnAround(Unit& un, const GeoState& context);
  bool learnRegion(LearningUnit& lu, LearningOutcome& out);
  bool learnGraspPlacement(LearningUnit& lu, LearningOutcome& out, const GeoState* context);
  motion::ValidityChecker* obstacleFor(Unit& unit, const geometry::ComposedRobot& other, const motion::Config& q,
                                       std::uint64_t& key, std::string& name);
  motion::ValidityChecker* objectObstacleFor(Unit& unit, int placement, std::uint64_t& key, std::string& name);
  std::vector<motion::Obstacle> obstaclesFor(int u, const GeoState& s, std::vector<int>& kinds);

  std::shared_ptr<const HybridProblem> problem_;
  GeometricOptions options_;
  Rng rng_;
  std::vector<std::unique_ptr<Unit>> units_;
  std::vector<int> transit_;                          // per robot index
  std::map<std::tuple<EntityId, int, int>, int> transfer_;  // (composition entity, inner unit, grasp) -> unit
  std::vector<PlacementRecord> placements_;
  std::vector<GraspRecord> grasps_;
  std::vector<LearningUnit> learning_;
  std::vector<std::unique_ptr<motion::GraspPlacementSampler>> samplers_;  // per composition entity (or null)
  std::vector<int> initialPlacement_;                                     // per object index
  geometry::CollisionChecker objectChecker_;
  std::uint64_t version_ = 0;
  std::uint64_t objectChecks_ = 0;
};

}  // namespace asymov::hybrid
