#include "motion/robot_adapter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

#include "geometry/contact.hpp"

namespace asymov::motion {

namespace geo = asymov::geometry;

namespace {

// Points bounding every shape of `link` at `pose`: the corners of its bounds.
void appendCorners(const geo::Body& link, const Eigen::Isometry3d& pose, std::vector<Eigen::Vector3d>& out) {
  for (const geo::Shape& s : link.shapes) {
    const Eigen::AlignedBox3d b = geo::shapeBounds(s);
    for (int c = 0; c < 8; ++c) out.push_back(pose * b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  }
}

// The links that joint `joint` moves: its child and everything below it.
std::vector<bool> movedLinks(const geo::Robot& robot, int joint) {
  std::vector<bool> moved(static_cast<std::size_t>(robot.linkCount()), false);
  moved[static_cast<std::size_t>(robot.joints()[static_cast<std::size_t>(joint)].child)] = true;
  // Joints are few: iterate to a fixed point rather than build child lists.
  for (bool changed = true; changed;) {
    changed = false;
    for (const geo::Joint& j : robot.joints())
      if (j.parent >= 0 && moved[static_cast<std::size_t>(j.parent)] && !moved[static_cast<std::size_t>(j.child)]) {
        moved[static_cast<std::size_t>(j.child)] = true;
        changed = true;
      }
  }
  return moved;
}

struct Hasher {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  void add(std::uint64_t v) {
    // FNV-1a over the 8 bytes, then a final mix (splitmix64) for good spreading.
    for (int i = 0; i < 8; ++i) {
      h ^= (v >> (8 * i)) & 0xff;
      h *= 0x100000001b3ULL;
    }
  }
  void add(double d) { add(std::bit_cast<std::uint64_t>(d == 0.0 ? 0.0 : d)); }  // -0 == +0
  void add(const Eigen::Isometry3d& pose) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) add(pose.matrix()(r, c));
  }
  std::uint64_t value() const {
    std::uint64_t z = h + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
};

}  // namespace

std::vector<double> automaticAngleWeights(const geo::World& world, const geo::ComposedRobot& robot) {
  const geo::Robot& r = world.robot(robot.robot());
  std::vector<double> weights(static_cast<std::size_t>(r.variableCount()), 0.0);
  const std::vector<double> q = r.neutralConfiguration();
  const std::vector<Eigen::Isometry3d> poses = r.linkPoses(q);
  for (std::size_t j = 0; j < r.joints().size(); ++j) {
    const geo::Joint& joint = r.joints()[j];
    const int count = r.ownVariableCount(static_cast<int>(j));  // 0 for a mimic: its leader's weight stands
    if (count == 0 || joint.type == geo::JointType::kPrismatic) continue;
    const std::vector<bool> moved = movedLinks(r, static_cast<int>(j));
    std::vector<Eigen::Vector3d> points;
    for (int l = 0; l < r.linkCount(); ++l)
      if (moved[static_cast<std::size_t>(l)]) appendCorners(r.link(l), poses[static_cast<std::size_t>(l)], points);
    for (std::size_t a = 0; a < robot.attachments().size(); ++a) {
      const geo::AttachmentFrame& frame = r.frame(robot.attachments()[a].frame);
      if (!moved[static_cast<std::size_t>(frame.link)]) continue;
      const Eigen::Isometry3d loadPose = robot.loadPose(world, a, poses);
      const geo::Robot& object = world.robot(robot.attachments()[a].object);
      // An object is one link on its base joint; place its links at their neutral poses.
      const std::vector<Eigen::Isometry3d> objectPoses = object.linkPoses(object.neutralConfiguration());
      const Eigen::Isometry3d base = objectPoses.front();
      for (int l = 0; l < object.linkCount(); ++l)
        appendCorners(object.link(l), loadPose * base.inverse() * objectPoses[static_cast<std::size_t>(l)], points);
    }
    // The joint's frame in the world at the neutral configuration.
    const Eigen::Isometry3d parent =
        joint.parent < 0 ? Eigen::Isometry3d::Identity() : poses[static_cast<std::size_t>(joint.parent)];
    const Eigen::Isometry3d frame = parent * joint.origin;
    const Eigen::Vector3d origin = frame.translation();
    const int first = r.firstVariable(static_cast<int>(j));
    auto radiusAbout = [&](const Eigen::Vector3d& axis) {
      double radius = 0.0;
      for (const Eigen::Vector3d& p : points) {
        const Eigen::Vector3d d = p - origin;
        radius = std::max(radius, (d - d.dot(axis) * axis).norm());
      }
      return radius;
    };
    auto radiusFromOrigin = [&]() {
      double radius = 0.0;
      for (const Eigen::Vector3d& p : points) radius = std::max(radius, (p - origin).norm());
      return radius;
    };
    switch (joint.type) {
      case geo::JointType::kRevolute:
        weights[static_cast<std::size_t>(first)] = radiusAbout(frame.linear() * joint.axis);
        break;
      case geo::JointType::kPlanar:
        weights[static_cast<std::size_t>(first + 2)] = radiusAbout(frame.linear() * Eigen::Vector3d::UnitZ());
        break;
      case geo::JointType::kFree:
        for (int k = 3; k < 6; ++k) weights[static_cast<std::size_t>(first + k)] = radiusFromOrigin();
        break;
      default: break;
    }
  }
  return weights;
}

std::shared_ptr<const ConfigurationSpace> robotSpace(const geo::World& world, const geo::ComposedRobot& robot,
                                                     const RobotSpaceOptions& options) {
  const geo::Robot& r = world.robot(robot.robot());
  if (r.variableCount() == 0)
    throw std::invalid_argument(fmt::format("robot '{}' has no configuration values", r.name()));
  const std::vector<double> automatic = automaticAngleWeights(world, robot);
  std::vector<bool> moving = world.movingVariables(robot.robot());
  for (std::size_t k = 0; k < options.alsoMoving.size() && k < moving.size(); ++k)
    moving[k] = moving[k] || options.alsoMoving[k];
  const std::vector<double>& initial = world.initialConfiguration(robot.robot());
  std::vector<JointSpec> joints;
  for (int i = 0; i < r.variableCount(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const geo::Variable& v = r.variables()[k];
    const double angleWeight =
        options.angleWeight > 0.0 ? options.angleWeight : std::max(options.minAngleWeight, automatic[k]);
    if (!moving[k]) {  // outside the group the robot moves: kept at its initial value
      joints.push_back(
          JointSpec::real(v.name, initial[k], initial[k], v.kind == geo::VariableKind::kLinear ? 1.0 : angleWeight));
      continue;
    }
    switch (v.kind) {
      case geo::VariableKind::kLinear:
        joints.push_back(JointSpec::real(v.name, v.lower, v.upper, options.linearWeight));
        break;
      case geo::VariableKind::kAngle: joints.push_back(JointSpec::real(v.name, v.lower, v.upper, angleWeight)); break;
      case geo::VariableKind::kWrappingAngle: joints.push_back(JointSpec::angle(v.name, angleWeight)); break;
    }
  }
  return std::make_shared<const ConfigurationSpace>(std::move(joints));
}

RobotChecker::RobotChecker(std::shared_ptr<const geo::World> world, geo::ComposedRobot robot, double clearance)
    : checker_(std::move(world), geo::CollisionDetail::kSearch), robot_(std::move(robot)), clearance_(clearance) {
  if (!(clearance >= 0.0) || !std::isfinite(clearance))
    throw std::invalid_argument("robot checker: clearance must be a finite value >= 0");
}

bool RobotChecker::isValid(const Config& q) {
  const std::span<const double> values(q.data(), static_cast<std::size_t>(q.size()));
  if (clearance_ > 0.0) {
    if (checker_.selfCollides(robot_, values)) return false;
    if (checker_.distanceToStatic(robot_, values) < clearance_) return false;
    return !obstacles_ || !checker_.collidesWithObstacles(robot_, values, *obstacles_);
  }
  return obstacles_ ? !checker_.inCollision(robot_, values, *obstacles_) : !checker_.inCollision(robot_, values);
}

std::vector<std::string> RobotChecker::explain(const Config& q) {
  const std::span<const double> values(q.data(), static_cast<std::size_t>(q.size()));
  geo::CollisionReport report;
  if (obstacles_)
    checker_.inCollision(robot_, values, *obstacles_, &report);
  else
    checker_.inCollision(robot_, values, &report);
  std::vector<std::string> lines = report.describe(checker_.world());
  if (clearance_ > 0.0 && lines.empty()) {
    geo::DistanceReport closest;
    const double d = checker_.distanceToStatic(robot_, values, &closest);
    if (d < clearance_)
      lines.push_back(fmt::format("closer than the clearance {} m: {} -- {} ({:.4f} m)", clearance_,
                                  geo::describe(checker_.world(), closest.a),
                                  geo::describe(checker_.world(), closest.b), d));
  }
  return lines;
}

RobotClearance::RobotClearance(std::shared_ptr<const geo::World> world, geo::ComposedRobot robot)
    : checker_(std::move(world), geo::CollisionDetail::kSearch), robot_(std::move(robot)) {}

double RobotClearance::clearance(const Config& q) {
  const std::span<const double> values(q.data(), static_cast<std::size_t>(q.size()));
  if (checker_.selfCollides(robot_, values)) return -1.0;
  double d = checker_.distanceToStatic(robot_, values);
  if (obstacles_) d = std::min(d, checker_.distanceToObstacles(robot_, values, *obstacles_));
  return d;
}

namespace {
double cornerNorm(const geo::Body& link, const Eigen::Isometry3d& pose) {
  std::vector<Eigen::Vector3d> corners;
  appendCorners(link, pose, corners);
  double r = 0.0;
  for (const Eigen::Vector3d& c : corners) r = std::max(r, c.norm());
  return r;
}

double travel(const geo::Joint& joint) {
  double t = 0.0;
  switch (joint.type) {
    case geo::JointType::kPrismatic:
      for (const auto& [lo, hi] : joint.limits) t = std::max({t, std::abs(lo), std::abs(hi)});
      return t;
    case geo::JointType::kPlanar:
    case geo::JointType::kFree:
      for (const auto& [lo, hi] : joint.limits) {
        const double m = std::max(std::abs(lo), std::abs(hi));
        t += m * m;
      }
      return std::sqrt(t);
    default: return 0.0;
  }
}
}  // namespace

namespace {
// For each link, the farthest point moved with it (its subtree and the loads held there) from
// its frame origin over all configurations, and per joint the extra factor of the mimic joints
// that follow it.
struct Reach {
  std::vector<double> reach;      // per link
  std::vector<double> followers;  // per joint
};

Reach reachOf(const geo::World& world, const geo::ComposedRobot& robot) {
  const geo::Robot& r = world.robot(robot.robot());
  const std::size_t links = static_cast<std::size_t>(r.linkCount());
  // How far from its own frame origin a point of each link (or of a load it holds) can be.
  std::vector<double> own(links, 0.0);
  for (std::size_t l = 0; l < links; ++l)
    own[l] = cornerNorm(r.link(static_cast<int>(l)), Eigen::Isometry3d::Identity());
  for (const geo::Attachment& a : robot.attachments()) {
    const geo::AttachmentFrame& frame = r.frame(a.frame);
    const geo::Robot& object = world.robot(a.object);
    const std::vector<Eigen::Isometry3d> poses = object.linkPoses(object.neutralConfiguration());
    for (int l = 0; l < object.linkCount(); ++l) {
      const Eigen::Isometry3d inLink =
          frame.pose * a.frameToObject * poses.front().inverse() * poses[static_cast<std::size_t>(l)];
      own[static_cast<std::size_t>(frame.link)] =
          std::max(own[static_cast<std::size_t>(frame.link)], cornerNorm(object.link(l), inLink));
    }
  }
  // reach[l]: the farthest point moved with link l, from l's frame origin, over all
  // configurations (children first: joints may be listed in any order, so iterate).
  std::vector<double> reach = own;
  for (std::size_t pass = 0; pass <= r.joints().size(); ++pass)
    for (const geo::Joint& j : r.joints())
      if (j.parent >= 0) {
        const double via = j.origin.translation().norm() + travel(j) + reach[static_cast<std::size_t>(j.child)];
        reach[static_cast<std::size_t>(j.parent)] = std::max(reach[static_cast<std::size_t>(j.parent)], via);
      }
  // A mimic joint moves with its leader: per unit of the leader's value its points move by
  // |multiplier| (prismatic) or |multiplier| * reach (revolute), added to the leader's own factor.
  std::vector<double> followers(r.joints().size(), 0.0);
  for (const geo::Joint& j : r.joints())
    if (j.mimic)
      followers[static_cast<std::size_t>(j.mimic->joint)] +=
          std::abs(j.mimic->multiplier) *
          (j.type == geo::JointType::kPrismatic ? 1.0 : reach[static_cast<std::size_t>(j.child)]);
  return Reach{std::move(reach), std::move(followers)};
}
}  // namespace

double displacementBound(const geo::World& world, const geo::ComposedRobot& robot, const ConfigurationSpace& space) {
  const geo::Robot& r = world.robot(robot.robot());
  if (space.dimension() != r.variableCount())
    throw std::invalid_argument("displacementBound: the space does not fit the robot");
  const auto [reach, followers] = reachOf(world, robot);
  // Displacement <= sum over groups of c_g * (weighted change of group g) <= sqrt(sum c_g^2) * metric.
  double sum = 0.0;
  for (std::size_t ji = 0; ji < r.joints().size(); ++ji) {
    const geo::Joint& j = r.joints()[ji];
    if (j.mimic) continue;  // counted with its leader
    const int first = r.firstVariable(static_cast<int>(ji));
    const double childReach = reach[static_cast<std::size_t>(j.child)];
    auto w = [&](int k) { return space.coordinateWeight(first + k); };
    if (followers[ji] > 0.0 && (j.type == geo::JointType::kPrismatic || j.type == geo::JointType::kRevolute)) {
      const double c = (j.type == geo::JointType::kPrismatic ? 1.0 : childReach) + followers[ji];
      sum += (c / w(0)) * (c / w(0));
      continue;
    }
    switch (j.type) {
      case geo::JointType::kPrismatic: sum += 1.0 / (w(0) * w(0)); break;
      case geo::JointType::kRevolute: sum += (childReach / w(0)) * (childReach / w(0)); break;
      case geo::JointType::kPlanar: {
        const double c = 1.0 / std::min(w(0), w(1));
        sum += c * c + (childReach / w(2)) * (childReach / w(2));
        break;
      }
      case geo::JointType::kFree: {
        const double c = 1.0 / std::min({w(0), w(1), w(2)});
        sum += c * c;
        for (int k = 3; k < 6; ++k) sum += (childReach / w(k)) * (childReach / w(k));
        break;
      }
      case geo::JointType::kFixed: break;
    }
  }
  return std::max(std::sqrt(sum), 1e-9);
}

std::vector<double> displacementFactors(const geo::World& world, const geo::ComposedRobot& robot) {
  const geo::Robot& r = world.robot(robot.robot());
  const auto [reach, followers] = reachOf(world, robot);
  std::vector<double> out(static_cast<std::size_t>(r.variableCount()), 0.0);
  for (std::size_t ji = 0; ji < r.joints().size(); ++ji) {
    const geo::Joint& j = r.joints()[ji];
    if (j.mimic) continue;  // counted with its leader
    const int first = r.firstVariable(static_cast<int>(ji));
    const double childReach = reach[static_cast<std::size_t>(j.child)];
    auto set = [&](int k, double c) { out[static_cast<std::size_t>(first + k)] = c; };
    switch (j.type) {
      case geo::JointType::kPrismatic: set(0, 1.0 + followers[ji]); break;
      case geo::JointType::kRevolute: set(0, childReach + followers[ji]); break;
      case geo::JointType::kPlanar:
        set(0, 1.0);
        set(1, 1.0);
        set(2, childReach);
        break;
      case geo::JointType::kFree:
        for (int k = 0; k < 3; ++k) set(k, 1.0);
        for (int k = 3; k < 6; ++k) set(k, childReach);
        break;
      case geo::JointType::kFixed: break;
    }
  }
  return out;
}

std::uint64_t obstacleKey(const geo::ComposedRobot& thing, std::span<const double> q) {
  Hasher h;
  h.add(std::uint64_t{1});
  h.add(static_cast<std::uint64_t>(thing.robot().value()));
  for (const geo::Attachment& a : thing.attachments()) {
    h.add(static_cast<std::uint64_t>(a.object.value()));
    h.add(static_cast<std::uint64_t>(a.frame));
    h.add(a.frameToObject);
  }
  h.add(static_cast<std::uint64_t>(q.size()));
  for (double v : q) h.add(v);
  return h.value();
}

std::uint64_t obstacleKey(geo::RobotId object, const Eigen::Isometry3d& pose) {
  Hasher h;
  h.add(std::uint64_t{2});
  h.add(static_cast<std::uint64_t>(object.value()));
  h.add(pose);
  return h.value();
}

BodyObstacle::BodyObstacle(geo::CollisionChecker& checker, geo::ComposedRobot robot, const geo::ComposedRobot& other,
                           std::span<const double> otherConfig)
    : checker_(&checker), robot_(std::move(robot)), set_(checker.world()) {
  set_.add(other, otherConfig);
  key_ = obstacleKey(other, otherConfig);
  name_ = fmt::format("{} at ({})", other.describe(checker.world()),
                      fmt::join(otherConfig.begin(), otherConfig.end(), ", "));
}

BodyObstacle::BodyObstacle(geo::CollisionChecker& checker, geo::ComposedRobot robot, geo::RobotId object,
                           const Eigen::Isometry3d& pose)
    : checker_(&checker), robot_(std::move(robot)), set_(checker.world()) {
  set_.addObject(object, pose);
  key_ = obstacleKey(object, pose);
  const Eigen::Vector3d t = pose.translation();
  name_ = fmt::format("{} at ({:.3f}, {:.3f}, {:.3f})", checker.world().robot(object).name(), t.x(), t.y(), t.z());
  approachable_ = geo::mayApproach(checker.world(), robot_.robot(), object);
  object_ = object;
  pose_ = pose;
}

void BodyObstacle::setSweepTest(const ConfigurationSpace& space, double kappa, double margin) {
  if (!(kappa > 0.0) || !(margin > 0.0) || !std::isfinite(kappa) || !std::isfinite(margin))
    throw std::invalid_argument("BodyObstacle::setSweepTest: kappa and margin must be positive");
  sweepSpace_ = &space;
  kappa_ = kappa;
  margin_ = margin;
}

bool BodyObstacle::segmentClear(const Config& a, const Config& b) {
  if (!sweepSpace_ || set_.parts().empty()) return false;
  const double length = sweepSpace_->distance(a, b);
  const double pieces = std::ceil(kappa_ * length / (2.0 * margin_));
  if (!(pieces >= 1.0) || pieces > 64.0) return false;  // not worth it: check step by step
  const int k = static_cast<int>(pieces);
  const Eigen::AlignedBox3d& obstacle = set_.bounds();
  const Eigen::Vector3d grow = Eigen::Vector3d::Constant(margin_);
  sweepScratch_.resize(a.size());
  for (int i = 0; i <= k; ++i) {
    sweepSpace_->interpolate(a, b, static_cast<double>(i) / k, sweepScratch_);
    const std::span<const double> v(sweepScratch_.data(), static_cast<std::size_t>(sweepScratch_.size()));
    Eigen::AlignedBox3d box = checker_->bounds(robot_, v);
    box.min() -= grow;
    box.max() += grow;
    if (box.intersects(obstacle)) return false;
  }
  return true;
}

bool BodyObstacle::isValid(const Config& q) {
  const std::span<const double> v(q.data(), static_cast<std::size_t>(q.size()));
  if (!approachable_) return !checker_->collidesWithObstacles(robot_, v, set_);
  const geo::World& world = checker_->world();
  const geo::Robot& robot = world.robot(robot_.robot());
  linkPoses_.resize(static_cast<std::size_t>(robot.linkCount()));
  robot.forwardKinematics(v, linkPoses_);
  const std::vector<int> links = geo::approachLinks(world, robot_.robot(), linkPoses_, object_, pose_);
  if (links.empty()) return !checker_->collidesWithObstacles(robot_, v, set_);
  report_.clear();
  if (!checker_->collidesWithObstacles(robot_, v, set_, &report_)) return true;
  return geo::onlyAllowedContacts(report_, robot_.robot(), links, object_);
}

}  // namespace asymov::motion
