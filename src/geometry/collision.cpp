#include "geometry/collision.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <tuple>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include "geometry/collision_geometry.hpp"
#include "geometry/pose.hpp"

namespace asymov::geometry {

// ---------------------------------------------------------------------------------------------
// Names and reports

std::string describe(const World& world, const CollisionPart& part) {
  const Shape* shape = nullptr;
  std::string out;
  if (part.kind == CollisionPart::Kind::kStatic) {
    const StaticBody& body = world.staticBody(part.body());
    out = body.name;
    shape = &body.shapes.at(static_cast<std::size_t>(part.shape));
  } else {
    const Robot& robot = world.robot(part.robot());
    const Body& link = robot.link(part.link);
    out = robot.name();
    if (robot.linkCount() > 1 || robot.controlled()) out += "/" + link.name;
    shape = &link.shapes.at(static_cast<std::size_t>(part.shape));
  }
  if (!shape->name.empty()) out += ":" + shape->name;
  return out;
}

const char* categoryName(PairCategory category) {
  switch (category) {
    case PairCategory::kSelf: return "self-collision";
    case PairCategory::kRobotStatic: return "robot vs static";
    case PairCategory::kRobotRobot: return "robot vs robot";
    case PairCategory::kRobotObject: return "robot vs object";
    case PairCategory::kObjectStatic: return "object vs static";
    case PairCategory::kObjectObject: return "object vs object";
  }
  return "?";
}

PairCategory category(const CollisionPair& pair) {
  using Kind = CollisionPart::Kind;
  if (pair.self || (pair.a.kind != Kind::kStatic && pair.a.kind == pair.b.kind && pair.a.owner == pair.b.owner))
    return PairCategory::kSelf;
  Kind a = pair.a.kind;
  Kind b = pair.b.kind;
  if (a == Kind::kStatic) std::swap(a, b);
  if (b == Kind::kStatic) return a == Kind::kRobot ? PairCategory::kRobotStatic : PairCategory::kObjectStatic;
  if (a == Kind::kRobot && b == Kind::kRobot) return PairCategory::kRobotRobot;
  if (a == Kind::kObject && b == Kind::kObject) return PairCategory::kObjectObject;
  return PairCategory::kRobotObject;
}

void CollisionReport::add(const CollisionPair& pair) {
  for (const auto& p : pairs)
    if ((p.a == pair.a && p.b == pair.b) || (p.a == pair.b && p.b == pair.a)) return;
  pairs.push_back(pair);
}

std::vector<std::string> CollisionReport::describe(const World& world) const {
  std::vector<std::string> lines;
  for (const auto& p : pairs)
    lines.push_back(std::string(categoryName(category(p))) + ": " + geometry::describe(world, p.a) + " -- " +
                    geometry::describe(world, p.b));
  return lines;
}

// ---------------------------------------------------------------------------------------------
// CollisionChecker

namespace {

using Object = fcl::CollisionObjectd;

const CollisionPart& tagOf(const Object* o) { return *static_cast<const CollisionPart*>(o->getUserData()); }

// World bounds of a box (centre, half sizes) fixed in a frame at `pose`: the centre moves, the
// half sizes spread by |R| (transformBounds, without building the local box).
Eigen::AlignedBox3d turnedBounds(const Eigen::Isometry3d& pose, const Eigen::Vector3d& centre,
                                 const Eigen::Vector3d& half) {
  const Eigen::Vector3d c = pose.linear() * centre + pose.translation();
  const Eigen::Vector3d h = pose.linear().cwiseAbs() * half;
  return Eigen::AlignedBox3d(c - h, c + h);
}

bool overlaps(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  return !(a.min().x() > b.max().x() || a.min().y() > b.max().y() || a.min().z() > b.max().z() ||
           b.min().x() > a.max().x() || b.min().y() > a.max().y() || b.min().z() > a.max().z());
}

}  // namespace

struct CollisionChecker::Impl {
  struct RobotSlot {
    std::vector<std::unique_ptr<Object>> objects;  // one per flat shape
    std::vector<CollisionPart> tags;
    std::vector<Eigen::Isometry3d> shapePoses;  // shape in link frame
    // Bounds of each shape in its link's frame (centre, half sizes): exact for boxes whose
    // rotation in the link is about the link's axes, conservative otherwise.
    std::vector<Eigen::Vector3d> linkCentres, linkHalves;
    // World bounds of each shape where it was last posed: the link bounds turned. FCL's own
    // computeAABB bounds the shape's bounding sphere instead once it turns (a 1.2 m tine
    // becomes a 1.2 m cube), which let many more pairs reach the narrow phase.
    std::vector<Eigen::AlignedBox3d> bounds;
    // The FCL objects' transforms are set only when a pair reaches the narrow phase: the
    // bounds decide most checks alone, and setting every shape's full pose was a third of the
    // instructions of a check. posedAt[s] == Impl::stamp when object s has the current pose.
    std::vector<std::uint64_t> posedAt;
    // Per link, the union of its shapes' bounds in the link frame (half < 0: no shape), and
    // its world bounds where last posed. A shape's own world bounds are computed only when its
    // link's overlap something (boundsAt[s] == Impl::stamp when bounds[s] is current).
    std::vector<Eigen::Vector3d> linkBoxCentres, linkBoxHalves;
    std::vector<Eigen::AlignedBox3d> linkBounds;
    std::vector<std::uint64_t> boundsAt;
    std::vector<int> shapeLinks;
    std::vector<Eigen::Isometry3d> linkPoses;  // scratch for forward kinematics
    // Self-collision verdicts kept between checks. The shape pairs (Robot::selfCollisionShapePairs)
    // fall into classes by the variables that move one link of the pair relative to the other
    // (the joints between them and their common ancestor; a mimic joint's leader). A class whose
    // variables have the values of its last evaluation has its pairs where they were relative to
    // each other: every pair keeps its verdict (free by bounds or by the narrow phase, or
    // colliding) without a test. While the base moves alone (the roadmaps of a mobile
    // manipulator) no class changes; the PR2's 1675 pairs fall into 171 classes.
    struct PairClass {
      std::vector<int> variables;
      std::vector<double> values;  // at the last complete evaluation
      bool valid = false;          // values and verdicts are those of a complete evaluation
      bool colliding = false;      // some pair of the class collided then
      std::vector<std::uint32_t> pairs;
    };
    bool pairClassesBuilt = false;
    std::vector<PairClass> pairClasses;
    std::vector<std::int8_t> pairVerdict;       // per shape pair: 1 colliding at its class's values
    std::vector<std::uint32_t> collidingPairs;  // scratch: the pairs found colliding, for a report
  };

  // One shape of the posed mover.
  struct MoverShape {
    RobotSlot* slot;
    std::size_t shape;
    bool isLoad;
    const Eigen::AlignedBox3d& linkBounds() const {
      return slot->linkBounds[static_cast<std::size_t>(slot->shapeLinks[shape])];
    }
  };

  struct CollideData {
    Impl* impl;
    CollisionReport* report;
    bool collided = false;
  };

  struct DistanceData {
    Impl* impl;
    bool wantPoints;
    DistanceReport best;
  };

  std::shared_ptr<const World> world;
  CollisionDetail form = CollisionDetail::kFine;
  const detail::CollisionGeometrySet* cache = nullptr;  // the geometry of that form
  std::vector<std::unique_ptr<Object>> staticObjects;
  std::vector<CollisionPart> staticTags;
  fcl::DynamicAABBTreeCollisionManagerd staticManager;  // distance queries, large worlds
  // Up to this many static shapes, collision queries loop over their bounds (kept flat) instead
  // of descending the broadphase tree: with the tens of walls and furniture parts of an indoor
  // world the tree's recursion cost more than everything else in a check (58% of the
  // instructions of a forklift search; the flat loop with a mover-bounds prefilter is a few
  // percent).
  static constexpr std::size_t kFlatStaticLimit = 256;
  std::vector<Eigen::AlignedBox3d> staticBounds;  // world AABB of each static object
  std::vector<std::size_t> staticCandidates;      // scratch: statics overlapping the mover
  std::vector<RobotSlot> robots;
  std::vector<MoverShape> mover;
  std::vector<double> held;  // scratch: the mover's configuration with its holder values (ComposedRobot)
  Eigen::AlignedBox3d moverBounds;
  std::uint64_t stamp = 0;  // bumped by every poseMover
  CheckStats stats;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::DistanceRequestd distanceRequest;
  fcl::DistanceResultd distanceResult;

  Impl(std::shared_ptr<const World> w, CollisionDetail d) : world(std::move(w)), form(d) {
    if (!world) throw std::invalid_argument("CollisionChecker: no world");
    const detail::CollisionGeometryCache& geometry = world->collisionGeometry();
    cache = d == CollisionDetail::kSearch ? &geometry.search : &geometry.fine;
    const auto statics = world->staticBodies();
    std::size_t nStatic = 0;
    for (const auto& body : statics)
      if (body.collides) nStatic += body.shapes.size();
    staticTags.reserve(nStatic);  // tags are pointed to by the objects: no reallocation
    for (std::size_t b = 0; b < statics.size(); ++b) {
      if (!statics[b].collides) continue;
      for (std::size_t s = 0; s < statics[b].shapes.size(); ++s) {
        auto object = std::make_unique<Object>(cache->statics[b][s]);
        const Eigen::Isometry3d pose = statics[b].pose * statics[b].shapes[s].pose;
        object->setTransform(pose);
        object->computeAABB();  // for the tree (distance queries, large worlds)
        staticBounds.push_back(transformBounds(kindBounds(statics[b].shapes[s].kind), pose));
        staticTags.push_back(CollisionPart{CollisionPart::Kind::kStatic, static_cast<int>(b), 0, static_cast<int>(s)});
        object->setUserData(&staticTags.back());
        staticObjects.push_back(std::move(object));
      }
    }
    std::vector<Object*> raw;
    for (auto& o : staticObjects) raw.push_back(o.get());
    if (!raw.empty()) {
      staticManager.registerObjects(raw);
      staticManager.setup();
    }

    robots.resize(static_cast<std::size_t>(world->robotCount()));
    std::size_t maxShapes = 0;
    for (int r = 0; r < world->robotCount(); ++r) {
      const Robot& robot = world->robot(RobotId(r));
      RobotSlot& slot = robots[static_cast<std::size_t>(r)];
      const auto kind = robot.controlled() ? CollisionPart::Kind::kRobot : CollisionPart::Kind::kObject;
      const auto shapes = robot.shapes();
      slot.tags.reserve(shapes.size());
      for (std::size_t s = 0; s < shapes.size(); ++s) {
        slot.objects.push_back(std::make_unique<Object>(cache->robots[static_cast<std::size_t>(r)][s]));
        slot.tags.push_back(CollisionPart{kind, r, shapes[s].link, shapes[s].shape});
        slot.objects.back()->setUserData(&slot.tags.back());
        slot.shapePoses.push_back(robot.shape(static_cast<int>(s)).pose);
        const Eigen::AlignedBox3d inLink = shapeBounds(robot.shape(static_cast<int>(s)));
        slot.linkCentres.push_back(inLink.center());
        slot.linkHalves.push_back(0.5 * inLink.sizes());
        slot.shapeLinks.push_back(shapes[s].link);
      }
      slot.linkPoses.assign(static_cast<std::size_t>(robot.linkCount()), Eigen::Isometry3d::Identity());
      slot.bounds.resize(shapes.size());
      slot.posedAt.assign(shapes.size(), 0);
      slot.boundsAt.assign(shapes.size(), 0);
      for (int l = 0; l < robot.linkCount(); ++l) {
        Eigen::AlignedBox3d box;  // empty
        for (const Shape& shape : robot.link(l).shapes) box.extend(shapeBounds(shape));
        if (box.isEmpty()) box = Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(-2.0));
        slot.linkBoxCentres.push_back(box.center());
        slot.linkBoxHalves.push_back(0.5 * box.sizes());  // negative for a link without shapes
      }
      slot.linkBounds.resize(static_cast<std::size_t>(robot.linkCount()));
      maxShapes += shapes.size();
    }
    mover.reserve(maxShapes);
    request.num_max_contacts = 1;
  }

  void checkRobotId(RobotId id) const {
    if (!id.valid() || id.value() < 0 || id.value() >= world->robotCount())
      throw std::invalid_argument("CollisionChecker: invalid robot id");
  }

  // The links' world bounds from their poses; the shapes join the mover.
  void poseSlotShapes(RobotSlot& slot, bool isLoad) {
    for (std::size_t l = 0; l < slot.linkBounds.size(); ++l) {
      if (slot.linkBoxHalves[l].x() < 0.0) continue;
      slot.linkBounds[l] = turnedBounds(slot.linkPoses[l], slot.linkBoxCentres[l], slot.linkBoxHalves[l]);
      moverBounds.extend(slot.linkBounds[l]);
    }
    for (std::size_t s = 0; s < slot.objects.size(); ++s) mover.push_back(MoverShape{&slot, s, isLoad});
  }

  // The world bounds of shape s where it is now.
  const Eigen::AlignedBox3d& boundsOf(RobotSlot& slot, std::size_t s) {
    if (slot.boundsAt[s] != stamp) {
      slot.bounds[s] = turnedBounds(slot.linkPoses[static_cast<std::size_t>(slot.shapeLinks[s])], slot.linkCentres[s],
                                    slot.linkHalves[s]);
      slot.boundsAt[s] = stamp;
    }
    return slot.bounds[s];
  }
  const Eigen::AlignedBox3d& boundsOf(const MoverShape& m) { return boundsOf(*m.slot, m.shape); }

  // The FCL object of shape s with its current pose.
  Object* posed(RobotSlot& slot, std::size_t s) {
    Object* o = slot.objects[s].get();
    if (slot.posedAt[s] != stamp) {
      Eigen::Isometry3d pose;
      composeRigid(slot.linkPoses[static_cast<std::size_t>(slot.shapeLinks[s])], slot.shapePoses[s], pose);
      o->setTransform(pose);
      slot.posedAt[s] = stamp;
    }
    return o;
  }
  Object* posed(const MoverShape& m) { return posed(*m.slot, m.shape); }

  // The mover and configuration of the last poseMover: posing them again changes nothing (the
  // certifier's clearance asks self-collision, then the distances, of one configuration).
  ComposedRobot posedRobot;
  std::vector<double> posedValues;
  std::span<const double> posedFkValues;  // what the forward kinematics took: posedValues or `held`
  bool posedValid = false;

  // Forward kinematics of the mover and its loads; fills `mover`.
  void poseMover(const ComposedRobot& m, std::span<const double> q) {
    checkRobotId(m.robot());
    if (posedValid && q.size() == posedValues.size() &&
        std::memcmp(q.data(), posedValues.data(), q.size() * sizeof(double)) == 0 && m == posedRobot)
      return;
    posedValid = false;  // until the pose is complete (forward kinematics may throw)
    RobotSlot& slot = robots[m.robot().index()];
    const Robot& robot = world->robot(m.robot());
    if (m.setsHolderValues()) {
      m.holderConfiguration(q, held);
      robot.forwardKinematics(held, slot.linkPoses);
    } else {
      robot.forwardKinematics(q, slot.linkPoses);
    }
    mover.clear();
    moverBounds.setEmpty();
    ++stamp;
    poseSlotShapes(slot, false);
    for (const Attachment& a : m.attachments()) {
      checkRobotId(a.object);
      RobotSlot& load = robots[a.object.index()];
      composeRigid(robot.framePose(a.frame, slot.linkPoses), a.frameToObject, load.linkPoses[0]);
      poseSlotShapes(load, true);
    }
    posedRobot = m;
    posedValues.assign(q.begin(), q.end());
    posedFkValues = m.setsHolderValues() ? std::span<const double>(held) : std::span<const double>(posedValues);
    posedValid = true;
  }

  bool narrow(const Object* a, const Object* b) {
    ++stats.narrowphaseTests;
    result.clear();
    fcl::collide(a, b, request, result);
    return result.isCollision();
  }

  static bool collideCallback(Object* o1, Object* o2, void* raw) {
    auto* data = static_cast<CollideData*>(raw);
    if (!data->impl->narrow(o1, o2)) return false;
    data->collided = true;
    if (!data->report) return true;
    const CollisionPart& t1 = tagOf(o1);
    const CollisionPart& t2 = tagOf(o2);
    if (t1.kind == CollisionPart::Kind::kStatic)
      data->report->add(CollisionPair{t2, t1, false});
    else
      data->report->add(CollisionPair{t1, t2, false});
    return false;
  }

  static bool distanceCallback(Object* o1, Object* o2, void* raw, double& dist) {
    auto* data = static_cast<DistanceData*>(raw);
    Impl& impl = *data->impl;
    ++impl.stats.narrowphaseTests;
    impl.distanceResult.clear();
    double d = fcl::distance(o1, o2, impl.distanceRequest, impl.distanceResult);
    if (d < 0) d = 0;
    if (d < data->best.distance) {
      bool firstIsStatic = tagOf(o1).kind == CollisionPart::Kind::kStatic;
      data->best.distance = d;
      data->best.a = tagOf(firstIsStatic ? o2 : o1);
      data->best.b = tagOf(firstIsStatic ? o1 : o2);
      if (data->wantPoints) {
        data->best.pointA = impl.distanceResult.nearest_points[firstIsStatic ? 1 : 0];
        data->best.pointB = impl.distanceResult.nearest_points[firstIsStatic ? 0 : 1];
      }
    }
    dist = data->best.distance;
    return data->best.distance <= 0.0;
  }

  // The distance between two boxes (0 when they overlap): a lower bound on the distance
  // between anything they hold.
  static double boxDistance(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
    const Eigen::Vector3d gap = (a.min() - b.max()).cwiseMax(b.min() - a.max()).cwiseMax(0.0);
    return gap.norm();
  }

  // Smallest distance from the posed mover to the static world through the flat bounds: every
  // (mover shape, static shape) pair is bounded below by the distance of their bounds (the
  // mover's turned link-frame bounds, tighter than FCL's once a shape turns), the pairs are
  // measured from the smallest bound up, and the measuring stops when the next bound is no
  // smaller than the best distance found: the minimum is the one the tree search gives, at a
  // fraction of the exact distance queries.
  struct DistanceCandidate {
    double bound;
    std::uint32_t shape;   // index in `mover`
    std::uint32_t fixed;   // index in staticObjects
  };
  std::vector<DistanceCandidate> distanceCandidates;  // scratch

  void flatStaticDistance(DistanceData& data) {
    distanceCandidates.clear();
    for (std::size_t k = 0; k < mover.size(); ++k) {
      const Eigen::AlignedBox3d& box = boundsOf(mover[k]);
      for (std::size_t i = 0; i < staticBounds.size(); ++i)
        distanceCandidates.push_back(
            {boxDistance(box, staticBounds[i]), static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(i)});
    }
    // Smallest bound first, as a sort would give them, from a heap: the measuring stops after a
    // few pairs, and sorting all of them was 7% of a forklift run's post-processing.
    const auto later = [](const DistanceCandidate& x, const DistanceCandidate& y) {
      return std::tie(y.bound, y.shape, y.fixed) < std::tie(x.bound, x.shape, x.fixed);
    };
    std::make_heap(distanceCandidates.begin(), distanceCandidates.end(), later);
    for (auto end = distanceCandidates.end(); end != distanceCandidates.begin(); --end) {
      std::pop_heap(distanceCandidates.begin(), end, later);
      const DistanceCandidate& c = *(end - 1);
      if (c.bound >= data.best.distance) break;
      double ignored = 0.0;
      // (static, mover), the order the tree gives them in
      if (distanceCallback(staticObjects[c.fixed].get(), posed(mover[c.shape]), &data, ignored)) break;
    }
  }

  // Static world, mover already posed.
  bool staticCollision(CollisionReport* report) {
    if (staticObjects.empty()) return false;
    if (staticObjects.size() > kFlatStaticLimit) {
      CollideData data{this, report};
      for (const MoverShape& s : mover) {
        Object* o = posed(s);
        o->computeAABB();  // the tree reads FCL's own bounds
        staticManager.collide(o, &data, &collideCallback);
        if (data.collided && !report) return true;
      }
      return data.collided;
    }
    staticCandidates.clear();
    for (std::size_t i = 0; i < staticBounds.size(); ++i)
      if (staticBounds[i].intersects(moverBounds)) staticCandidates.push_back(i);
    bool collided = false;
    for (const MoverShape& s : mover) {
      const Eigen::AlignedBox3d& link = s.linkBounds();
      for (std::size_t i : staticCandidates) {
        if (!overlaps(link, staticBounds[i]) || !overlaps(boundsOf(s), staticBounds[i])) continue;
        const Object* other = staticObjects[i].get();
        const Object* o = posed(s);
        if (!narrow(o, other)) continue;
        collided = true;
        if (!report) return true;
        report->add(CollisionPair{tagOf(o), tagOf(other), false});
      }
    }
    return collided;
  }

  bool testPair(RobotSlot& slotA, std::size_t shapeA, RobotSlot& slotB, std::size_t shapeB, bool self,
                CollisionReport* report) {
    if (!overlaps(boundsOf(slotA, shapeA), boundsOf(slotB, shapeB))) return false;
    const Object* a = posed(slotA, shapeA);
    const Object* b = posed(slotB, shapeB);
    if (!narrow(a, b)) return false;
    if (report) report->add(CollisionPair{tagOf(a), tagOf(b), self});
    return true;
  }

  // Which (load shape, holder shape) pairs of one attachment can touch in some configuration of
  // the holder: flags indexed [load shape * holder shapes + holder shape]. The link the load
  // hangs on and the frame's touch links are never tested (flag 0).
  struct LoadFilter {
    int robot = 0;
    Attachment attachment;
    std::vector<char> mayTouch;
  };
  std::vector<LoadFilter> loadFilters;

  const std::vector<char>& loadFilter(const ComposedRobot& m, const Attachment& a) {
    for (const LoadFilter& f : loadFilters)
      if (f.robot == m.robot().value() && f.attachment == a) return f.mayTouch;
    const Robot& robot = world->robot(m.robot());
    const Robot& object = world->robot(a.object);
    const AttachmentFrame& frame = robot.frame(a.frame);
    const Eigen::Isometry3d toLoad = frame.pose * a.frameToObject;
    const auto holderShapes = robot.shapes();
    LoadFilter filter{m.robot().value(), a, {}};
    filter.mayTouch.assign(object.shapes().size() * holderShapes.size(), 0);
    for (std::size_t ls = 0; ls < object.shapes().size(); ++ls) {
      // The object's base link is the load frame; shapes of other links (none for objects) are
      // kept conservatively.
      const bool onBase = object.shapes()[ls].link == 0;
      const Eigen::AlignedBox3d box = transformBounds(shapeBounds(object.shape(static_cast<int>(ls))), toLoad);
      for (std::size_t s = 0; s < holderShapes.size(); ++s) {
        const int link = holderShapes[s].link;
        if (link == frame.link ||
            std::find(frame.touchLinks.begin(), frame.touchLinks.end(), link) != frame.touchLinks.end())
          continue;
        const auto swept = onBase ? robot.sweptBounds(link, frame.link, box) : std::nullopt;
        filter.mayTouch[ls * holderShapes.size() + s] =
            !swept || swept->intersects(shapeBounds(robot.shape(static_cast<int>(s))));
      }
    }
    loadFilters.push_back(std::move(filter));
    return loadFilters.back().mayTouch;
  }

  // The variables that move link `a` relative to link `b` (RobotSlot::pairVariables), sorted.
  static std::vector<int> relativeVariables(const Robot& robot, int a, int b) {
    std::vector<int> chainA;  // a and its ancestors, a first
    for (int l = a; l >= 0; l = robot.joints()[static_cast<std::size_t>(robot.parentJoint(l))].parent)
      chainA.push_back(l);
    std::vector<int> joints;
    int common = b;
    for (; common >= 0 && std::find(chainA.begin(), chainA.end(), common) == chainA.end();
         common = robot.joints()[static_cast<std::size_t>(robot.parentJoint(common))].parent)
      joints.push_back(robot.parentJoint(common));
    for (int l : chainA) {
      if (l == common) break;
      joints.push_back(robot.parentJoint(l));
    }
    std::vector<int> vars;
    for (int j : joints) {
      const Joint& joint = robot.joints()[static_cast<std::size_t>(j)];
      if (joint.mimic) {
        vars.push_back(robot.firstVariable(joint.mimic->joint));
        continue;
      }
      for (int k = 0; k < robot.ownVariableCount(j); ++k) vars.push_back(robot.firstVariable(j) + k);
    }
    std::sort(vars.begin(), vars.end());
    vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
    return vars;
  }

  void buildPairClasses(const Robot& robot, RobotSlot& slot) {
    const auto pairs = robot.selfCollisionShapePairs();
    std::map<std::vector<int>, std::size_t> classOf;
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      std::vector<int> vars = relativeVariables(robot, slot.shapeLinks[static_cast<std::size_t>(pairs[p].first)],
                                                slot.shapeLinks[static_cast<std::size_t>(pairs[p].second)]);
      auto [it, fresh] = classOf.try_emplace(vars, slot.pairClasses.size());
      if (fresh) slot.pairClasses.push_back(RobotSlot::PairClass{std::move(vars), {}, false, false, {}});
      slot.pairClasses[it->second].pairs.push_back(static_cast<std::uint32_t>(p));
    }
    for (auto& c : slot.pairClasses) c.values.assign(c.variables.size(), 0.0);
    slot.pairVerdict.assign(pairs.size(), 0);
    slot.pairClassesBuilt = true;
  }

  // Self-collision, mover already posed. Shape pairs that no configuration can bring together
  // (Robot::selfCollisionShapePairs, loadFilter) are not tested.
  bool selfCollision(const ComposedRobot& m, CollisionReport* report) {
    const Robot& robot = world->robot(m.robot());
    RobotSlot& slot = robots[m.robot().index()];
    if (!slot.pairClassesBuilt) buildPairClasses(robot, slot);
    const auto pairs = robot.selfCollisionShapePairs();
    const auto& links = slot.shapeLinks;
    const auto valueOf = [&](int v) { return posedFkValues[static_cast<std::size_t>(v)]; };
    slot.collidingPairs.clear();
    for (RobotSlot::PairClass& c : slot.pairClasses) {
      bool same = c.valid;
      for (std::size_t k = 0; same && k < c.variables.size(); ++k) same = c.values[k] == valueOf(c.variables[k]);
      if (same) {
        if (!c.colliding) continue;
        if (!report) return true;
        for (std::uint32_t p : c.pairs)
          if (slot.pairVerdict[p]) slot.collidingPairs.push_back(p);
        continue;
      }
      c.valid = false;
      c.colliding = false;
      for (std::uint32_t p : c.pairs) {
        const auto i = static_cast<std::size_t>(pairs[p].first);
        const auto j = static_cast<std::size_t>(pairs[p].second);
        // The links' bounds first (already turned by poseMover; a link's only shape has its link's bounds).
        const bool hit = overlaps(slot.linkBounds[static_cast<std::size_t>(links[i])],
                                  slot.linkBounds[static_cast<std::size_t>(links[j])]) &&
                         overlaps(boundsOf(slot, i), boundsOf(slot, j)) && narrow(posed(slot, i), posed(slot, j));
        slot.pairVerdict[p] = hit ? 1 : 0;
        if (!hit) continue;
        if (!report) return true;  // the class stays invalid: its later pairs were not tested
        c.colliding = true;
        slot.collidingPairs.push_back(p);
      }
      for (std::size_t k = 0; k < c.variables.size(); ++k) c.values[k] = valueOf(c.variables[k]);
      c.valid = true;
    }
    // The report lists the pairs in the robot's order, whatever the classes' order.
    std::sort(slot.collidingPairs.begin(), slot.collidingPairs.end());
    for (std::uint32_t p : slot.collidingPairs)
      report->add(CollisionPair{slot.tags[static_cast<std::size_t>(pairs[p].first)],
                                slot.tags[static_cast<std::size_t>(pairs[p].second)], true});
    bool collided = !slot.collidingPairs.empty();
    const auto attachments = m.attachments();
    for (std::size_t k = 0; k < attachments.size(); ++k) {
      RobotSlot& load = robots[attachments[k].object.index()];
      const std::vector<char>& mayTouch = loadFilter(m, attachments[k]);
      for (std::size_t ls = 0; ls < load.objects.size(); ++ls) {
        for (std::size_t s = 0; s < slot.objects.size(); ++s) {
          if (!mayTouch[ls * slot.objects.size() + s]) continue;
          if (testPair(load, ls, slot, s, true, report)) {
            if (!report) return true;
            collided = true;
          }
        }
        for (std::size_t k2 = k + 1; k2 < attachments.size(); ++k2) {
          RobotSlot& other = robots[attachments[k2].object.index()];
          for (std::size_t os = 0; os < other.objects.size(); ++os)
            if (testPair(load, ls, other, os, true, report)) {
              if (!report) return true;
              collided = true;
            }
        }
      }
    }
    return collided;
  }

  void checkObstacles(const ComposedRobot& m, const ObstacleSet& obstacles) const {
    if (&obstacles.world() != world.get())
      throw std::invalid_argument("CollisionChecker: the obstacle set belongs to another world");
    if (obstacles.contains(m.robot()))
      throw std::invalid_argument("CollisionChecker: the obstacle set contains the robot itself");
    for (const auto& a : m.attachments())
      if (obstacles.contains(a.object))
        throw std::invalid_argument("CollisionChecker: the obstacle set contains a held object");
  }

  // Obstacles, mover already posed.
  bool obstacleCollision(const ObstacleSet& obstacles, CollisionReport* report) {
    if (obstacles.parts().empty() || !moverBounds.intersects(obstacles.bounds())) return false;
    bool collided = false;
    for (const MoverShape& s : mover) {
      if (!overlaps(s.linkBounds(), obstacles.bounds())) continue;
      const Eigen::AlignedBox3d& box = boundsOf(s);
      if (!overlaps(box, obstacles.bounds())) continue;
      for (const auto& part : obstacles.parts()) {
        if (!overlaps(box, part.bounds)) continue;
        ++stats.narrowphaseTests;
        result.clear();
        const auto& geometry = cache->robots[part.robot.index()][static_cast<std::size_t>(part.shape)];
        const Object* o = posed(s);
        fcl::collide(o->collisionGeometry().get(), o->getTransform(), geometry.get(), part.pose, request, result);
        if (!result.isCollision()) continue;
        collided = true;
        if (!report) return true;
        const CollisionPart& other = robots[part.robot.index()].tags[static_cast<std::size_t>(part.shape)];
        report->add(CollisionPair{tagOf(posed(s)), other, false});
      }
    }
    return collided;
  }

  double obstacleDistance(const ObstacleSet& obstacles, DistanceReport* closest) {
    DistanceReport best;
    fcl::DistanceRequestd req(closest != nullptr);
    for (const MoverShape& s : mover) {
      const Eigen::AlignedBox3d& box = boundsOf(s);
      for (const auto& part : obstacles.parts()) {
        if (boxDistance(box, part.bounds) >= best.distance) continue;  // cannot be closer
        ++stats.narrowphaseTests;
        distanceResult.clear();
        const auto& geometry = cache->robots[part.robot.index()][static_cast<std::size_t>(part.shape)];
        const Object* o = posed(s);
        double d = fcl::distance(o->collisionGeometry().get(), o->getTransform(), geometry.get(), part.pose, req,
                                 distanceResult);
        if (d < 0) d = 0;
        if (d < best.distance) {
          best.distance = d;
          best.a = tagOf(o);
          best.b = robots[part.robot.index()].tags[static_cast<std::size_t>(part.shape)];
          best.pointA = distanceResult.nearest_points[0];
          best.pointB = distanceResult.nearest_points[1];
        }
        if (best.distance <= 0) break;
      }
      if (best.distance <= 0) break;
    }
    if (closest) *closest = best;
    return best.distance;
  }
};

CollisionChecker::CollisionChecker(std::shared_ptr<const World> world, CollisionDetail detail)
    : impl_(std::make_unique<Impl>(std::move(world), detail)) {}
CollisionChecker::~CollisionChecker() = default;
CollisionChecker::CollisionChecker(CollisionChecker&&) noexcept = default;
CollisionChecker& CollisionChecker::operator=(CollisionChecker&&) noexcept = default;

const World& CollisionChecker::world() const { return *impl_->world; }
const std::shared_ptr<const World>& CollisionChecker::worldPointer() const { return impl_->world; }
CollisionDetail CollisionChecker::detail() const { return impl_->form; }
const CheckStats& CollisionChecker::stats() const { return impl_->stats; }
void CollisionChecker::resetStats() { impl_->stats = CheckStats{}; }

bool CollisionChecker::collidesWithStatic(const ComposedRobot& robot, std::span<const double> q,
                                          CollisionReport* report) {
  ++impl_->stats.checks;
  impl_->poseMover(robot, q);
  return impl_->staticCollision(report);
}

bool CollisionChecker::selfCollides(const ComposedRobot& robot, std::span<const double> q, CollisionReport* report) {
  ++impl_->stats.checks;
  impl_->poseMover(robot, q);
  return impl_->selfCollision(robot, report);
}

bool CollisionChecker::collidesWithObstacles(const ComposedRobot& robot, std::span<const double> q,
                                             const ObstacleSet& obstacles, CollisionReport* report) {
  impl_->checkObstacles(robot, obstacles);
  ++impl_->stats.checks;
  impl_->poseMover(robot, q);
  return impl_->obstacleCollision(obstacles, report);
}

bool CollisionChecker::inCollision(const ComposedRobot& robot, std::span<const double> q, CollisionReport* report) {
  ++impl_->stats.checks;
  impl_->poseMover(robot, q);
  bool self = impl_->selfCollision(robot, report);
  if (self && !report) return true;
  return impl_->staticCollision(report) || self;
}

bool CollisionChecker::inCollision(const ComposedRobot& robot, std::span<const double> q, const ObstacleSet& obstacles,
                                   CollisionReport* report) {
  impl_->checkObstacles(robot, obstacles);
  ++impl_->stats.checks;
  impl_->poseMover(robot, q);
  bool self = impl_->selfCollision(robot, report);
  if (self && !report) return true;
  bool fixed = impl_->staticCollision(report);
  if (fixed && !report) return true;
  return impl_->obstacleCollision(obstacles, report) || self || fixed;
}

Eigen::AlignedBox3d CollisionChecker::bounds(const ComposedRobot& robot, std::span<const double> q) {
  impl_->poseMover(robot, q);
  return impl_->moverBounds;
}

double CollisionChecker::distanceToStatic(const ComposedRobot& robot, std::span<const double> q,
                                          DistanceReport* closest) {
  ++impl_->stats.distanceQueries;
  impl_->poseMover(robot, q);
  Impl::DistanceData data{impl_.get(), closest != nullptr, DistanceReport{}};
  impl_->distanceRequest.enable_nearest_points = closest != nullptr;
  if (!impl_->staticObjects.empty() && impl_->staticObjects.size() <= Impl::kFlatStaticLimit) {
    impl_->flatStaticDistance(data);
  } else if (!impl_->staticObjects.empty()) {
    for (const auto& s : impl_->mover) {
      Object* o = impl_->posed(s);
      o->computeAABB();  // the tree reads FCL's own bounds
      impl_->staticManager.distance(o, &data, &Impl::distanceCallback);
      if (data.best.distance <= 0) break;
    }
  }
  if (closest) *closest = data.best;
  return data.best.distance;
}

double CollisionChecker::distanceToObstacles(const ComposedRobot& robot, std::span<const double> q,
                                             const ObstacleSet& obstacles, DistanceReport* closest) {
  impl_->checkObstacles(robot, obstacles);
  ++impl_->stats.distanceQueries;
  impl_->poseMover(robot, q);
  return impl_->obstacleDistance(obstacles, closest);
}

CollisionReport CollisionChecker::checkState(const WorldState& state) {
  const World& w = *impl_->world;
  if (state.configurations.size() != static_cast<std::size_t>(w.robotCount()))
    throw std::invalid_argument("CollisionChecker::checkState: the state has " +
                                std::to_string(state.configurations.size()) + " configurations for " +
                                std::to_string(w.robotCount()) + " robots and objects");
  CollisionReport report;
  for (int i = 0; i < w.robotCount(); ++i) {
    const auto& qi = state.configurations[static_cast<std::size_t>(i)];
    if (qi.empty()) continue;
    ComposedRobot mover{RobotId(i)};
    inCollision(mover, qi, &report);
    ObstacleSet later(w);
    for (int j = i + 1; j < w.robotCount(); ++j) {
      const auto& qj = state.configurations[static_cast<std::size_t>(j)];
      if (!qj.empty()) later.add(ComposedRobot(RobotId(j)), qj);
    }
    collidesWithObstacles(mover, qi, later, &report);
  }
  return report;
}

}  // namespace asymov::geometry
