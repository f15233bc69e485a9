#pragma once
// The links model: what ties the symbolic side of a problem (PDDL objects, the fixed predicates
// compose / belongs-to / is-specific-pos) to its geometric side (the World's robots, objects,
// static bodies). It is plain data, read from a links file (docs/links-format.md) by
// io::loadLinks and checked against the World and the PDDL domain and problem by
// io::validateLinks; the hybrid planner reads it and holds no other copy of these facts.
//
// Names are PDDL names (lower-case) unless said otherwise; `where` fields point into the links
// file. Every world id in the model is resolved by validateLinks (invalid() before).
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/error.hpp"
#include "geometry/composed_robot.hpp"
#include "geometry/world.hpp"

namespace asymov::io {

// The roadmap a symbolic position lives in (the paper's ?road-type).
enum class RoadType {
  kTransit,         // a robot alone: its transit roadmap
  kTransfer,        // a composition (robot holding an object): its transfer roadmap
  kGraspPlacement,  // grasp∩placement: a robot (or a composition) whose attachment frame holds
                    // the object while the object rests in a stable placement; the switch
                    // between a robot's transit roadmap and the composition's transfer roadmap
  kPlacement        // an object resting (objects do not move by themselves: no roadmap)
};
// "transit", "transfer", "grasp-placement", "placement" (also the PDDL constants).
const char* roadTypeName(RoadType road);
std::optional<RoadType> roadTypeFromName(const std::string& name);

// What kind of thing a PDDL entity stands for.
enum class EntityKind { kRobot, kObject, kComposition };

// A PDDL object of type robot or obj, and what it is in the world.
struct LinksEntity {
  std::string name;  // PDDL object
  EntityKind kind = EntityKind::kRobot;
  std::string worldName;    // the world robot or object; for a composition, its robot's name
  geometry::RobotId world;  // the robot or object (for a composition: its robot)
  SourceLocation where;     // the `entities` entry, or the composition; the file when implicit
};

// The paper's (compose ?robot ?object ?composition). `robot` may name another composition: the
// composed robot then holds several objects (a two-armed robot with a load in each hand), its
// inner composition's first.
struct LinksComposition {
  std::string name;   // PDDL object naming the composed robot
  std::string robot;  // PDDL names: a robot, or a composition
  std::string object;
  std::vector<std::string> graspNames;  // as written; empty: every grasp the robot can use
  // Joint groups (docs/links-format.md, "Joint groups of a composition"): `reach` is the group
  // that moves between the grasp and the roadmap, the rest of the robot still; `carry` the
  // values that group holds while the object is carried (as written, then resolved).
  std::string reach;  // empty: none (grasp nodes join the roadmap directly)
  struct JointValue {
    std::string joint;
    double value = 0.0;
    SourceLocation where;
  };
  std::vector<JointValue> carryValues;
  SourceLocation reachWhere;
  geometry::RobotId robotId;  // resolved: the world robot (of the innermost robot)
  geometry::RobotId objectId;
  std::vector<int> grasps;  // resolved indices into World::grasps(objectId), never empty
  bool innerIsComposition = false;           // resolved: `robot` names a composition
  int reachGroup = -1;                       // resolved index into Robot::groups(), -1: none
  std::vector<std::pair<int, double>> carry;  // resolved: (variable index, value), reach joints only
  SourceLocation where;
};

// A region of the plane: the base (x, y, yaw) of a robot or composition, or the x, y (and yaw
// about z) of an object's frame. Bounds are inclusive; yaw bounds are wrapped intervals
// [lo, hi] (lo > hi goes through pi), absent: any yaw.
struct PlanarRegion {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
  std::optional<std::pair<double, double>> yaw;
  bool contains(double x, double y, double yawValue) const;
};

// x, y and yaw of the base link of `robot` at configuration q: what a PlanarRegion constrains.
Eigen::Vector3d basePlanar(const geometry::Robot& robot, std::span<const double> q);

// The geometric meaning of a symbolic position (the links file's `at`).
struct PositionSpec {
  enum class Kind {
    kInitial,        // the entity's initial configuration in the world
    kAny,            // any configuration of the roadmap (any stable placement, for objects)
    kConfiguration,  // one configuration (robots, compositions): `configuration`
    kPose,           // an object's pose within `tolerance` (metres, and radians of rotation)
    kRegion,         // the planar region `region`, optionally resting on `surfaces`
    kGraspPlacement  // holding `object` (by one of the composition's or robot's grasps) while
                     // it rests in a stable placement, optionally on `surfaces` / in `region`
  };
  Kind kind = Kind::kAny;
  std::vector<double> configuration;                       // kConfiguration: full, in the robot's variable order
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // kPose, world frame
  double tolerance = 0.0;                                  // kPose
  std::optional<PlanarRegion> region;                      // kRegion (always); kGraspPlacement (optional): of the
                                                           // object's frame there, of the entity's base for kRegion
  std::vector<std::string> surfaceNames;                   // "body/surface" or "body" (all its surfaces)
  std::vector<int> surfaces;                               // resolved indices into World::surfaces(); empty: any
  std::string object;                                      // kGraspPlacement: PDDL name of the object held
  geometry::RobotId objectId;                              // resolved
  // kConfiguration as written: joint name -> its values (validateLinks fills `configuration`).
  struct JointValues {
    std::string joint;
    std::vector<double> values;
    SourceLocation where;
  };
  std::vector<JointValues> joints;
};
const char* positionKindName(PositionSpec::Kind kind);

// A symbolic position: (belongs-to name entity road) and its geometric meaning.
struct LinksPosition {
  std::string name;    // PDDL object of type position
  std::string entity;  // PDDL robot, obj or composition
  RoadType road = RoadType::kTransit;
  PositionSpec at;
  SourceLocation where;    // the entry
  SourceLocation atWhere;  // its `at` (the entry when absent)
};

// A geometric side effect of a symbolic fact: `obstacle` is present (collides) only while the
// ground fact `predicate(arguments)` has the truth value `presentWhile`.
struct LinksEffect {
  std::string predicate;
  std::vector<std::string> arguments;
  std::string obstacle;                        // a static body or an object of the world
  std::optional<geometry::BodyId> staticBody;  // resolved: one of the two
  std::optional<geometry::RobotId> object;
  bool presentWhile = false;
  SourceLocation where;
  std::string fact() const;  // "(door-open door-1)"
};

struct Links {
  std::string file;  // the links file, for messages
  int version = 1;
  std::filesystem::path world;   // absolute or relative to the current directory (resolved
  std::filesystem::path domain;  // against the links file's folder on reading)
  std::filesystem::path problem;
  SourceLocation worldWhere, domainWhere, problemWhere;  // their keys' values in the file
  std::vector<LinksEntity> entities;                     // explicit entries; validateLinks adds the implicit ones
  std::vector<LinksComposition> compositions;
  std::vector<LinksPosition> positions;
  std::vector<LinksEffect> effects;

  const LinksEntity* findEntity(const std::string& name) const;
  const LinksComposition* findComposition(const std::string& name) const;
  const LinksPosition* findPosition(const std::string& name) const;
  // Positions of one entity, in file order.
  std::vector<const LinksPosition*> positionsOf(const std::string& entity) const;
};

// The composed robot of composition `c` (resolved by validateLinks) with each combination of
// the grasps of its loads (the inner composition's loads first), in that order.
std::vector<geometry::ComposedRobot> composedShapes(const geometry::World& world, const Links& links,
                                                    const LinksComposition& c);

}  // namespace asymov::io
