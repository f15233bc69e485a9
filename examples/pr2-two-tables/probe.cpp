// The probe behind geometry.md: collision checks, finger calibration, the
// doorway, inverse kinematics of the carry and of the grasps, approach lines and the joint-space
// straight lines from the tuck, on examples/pr2-two-tables/world.yaml. Built only with
// cmake -DASYMOV_PR2_TWO_TABLES_PROBE=ON (tests/e2e/CMakeLists.txt); commands and options: geometry.md.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/collision.hpp"
#include "geometry/composed_robot.hpp"
#include "io/world_loader.hpp"
#include "motion/cartesian_path.hpp"
#include "motion/grasp_sampler.hpp"
#include "motion/ik.hpp"
#include "motion/motion_validator.hpp"
#include "motion/robot_adapter.hpp"

using namespace asymov;
namespace geo = asymov::geometry;
using motion::Config;
using motion::Pose;

namespace {

const char* kRight[] = {"r_shoulder_pan_joint", "r_shoulder_lift_joint", "r_upper_arm_roll_joint", "r_elbow_flex_joint",
                        "r_forearm_roll_joint", "r_wrist_flex_joint",    "r_wrist_roll_joint"};
const char* kLeft[] = {"l_shoulder_pan_joint", "l_shoulder_lift_joint", "l_upper_arm_roll_joint", "l_elbow_flex_joint",
                       "l_forearm_roll_joint", "l_wrist_flex_joint",    "l_wrist_roll_joint"};

struct Ctx {
  std::shared_ptr<const geo::World> world;
  geo::RobotId pr2;
  const geo::Robot* robot = nullptr;
  std::map<std::string, int> var;
  std::unique_ptr<geo::CollisionChecker> fine, search;
  std::shared_ptr<const motion::ConfigurationSpace> fullSpace;

  int v(const std::string& name) const {
    auto it = var.find(name);
    if (it == var.end()) {
      fmt::print(stderr, "no variable {}\n", name);
      std::exit(2);
    }
    return it->second;
  }
  geo::RobotId object(const std::string& name) const { return *world->findRobot(name); }
  int grasp(geo::RobotId obj, const std::string& name) const {
    auto gs = world->grasps(obj);
    for (std::size_t i = 0; i < gs.size(); ++i)
      if (gs[i].name == name) return static_cast<int>(i);
    fmt::print(stderr, "no grasp {}\n", name);
    std::exit(2);
  }
  Pose objectPose(geo::RobotId obj) const {
    const geo::Robot& b = world->robot(obj);
    return b.linkPoses(world->initialConfiguration(obj))[static_cast<std::size_t>(
        b.joints()[static_cast<std::size_t>(b.baseJoint())].child)];
  }
};

std::vector<double> parseList(const std::string& s) {
  std::vector<double> out;
  std::stringstream ss(s);
  for (std::string t; std::getline(ss, t, ',');) out.push_back(std::stod(t));
  return out;
}

// Options: --set name=value, --right a,..,g, --left a,..,g, --hold obj:grasp
struct Args {
  std::vector<std::pair<std::string, double>> sets;
  std::vector<std::pair<std::string, std::string>> holds;
  std::map<std::string, std::string> opts;
  std::vector<std::string> positional;
};

Args parseArgs(int argc, char** argv, int from) {
  Args a;
  for (int i = from; i < argc; ++i) {
    std::string s = argv[i];
    auto next = [&] { return std::string(argv[++i]); };
    if (s == "--set") {
      std::string t = next();
      auto e = t.find('=');
      a.sets.emplace_back(t.substr(0, e), std::stod(t.substr(e + 1)));
    } else if (s == "--right" || s == "--left") {
      auto vals = parseList(next());
      for (int k = 0; k < 7; ++k) a.sets.emplace_back(s == "--right" ? kRight[k] : kLeft[k], vals.at(k));
    } else if (s == "--hold") {
      std::string t = next();
      auto e = t.find(':');
      a.holds.emplace_back(t.substr(0, e), t.substr(e + 1));
    } else if (s.rfind("--", 0) == 0) {
      a.opts[s.substr(2)] = next();
    } else {
      a.positional.push_back(s);
    }
  }
  return a;
}

std::vector<double> configOf(const Ctx& c, const Args& a) {
  std::vector<double> q = c.world->initialConfiguration(c.pr2);
  for (auto& [n, val] : a.sets) q[static_cast<std::size_t>(c.v(n))] = val;
  return q;
}

geo::ComposedRobot composedOf(const Ctx& c, const std::vector<std::pair<std::string, std::string>>& holds) {
  geo::ComposedRobot r(c.pr2);
  for (auto& [o, g] : holds) {
    auto id = c.object(o);
    r = r.withGrasp(*c.world, id, c.grasp(id, g));
  }
  return r;
}

// Obstacles: every object not held, where it starts.
struct Obstacles {
  geo::ObstacleSet set;
  explicit Obstacles(const Ctx& c, const geo::ComposedRobot& r) : set(*c.world) {
    for (auto id : c.world->objectIds())
      if (!r.holds(id)) set.addObject(id, c.objectPose(id));
  }
};

void report(Ctx& c, const geo::ComposedRobot& r, const std::vector<double>& q, bool withObjects) {
  fmt::print("composed: {}\n", r.describe(*c.world));
  for (auto* cc : {c.fine.get(), c.search.get()}) {
    geo::CollisionReport rep;
    bool hit = cc->inCollision(r, q, &rep);
    if (withObjects) {
      Obstacles obs(c, r);
      hit = cc->collidesWithObstacles(r, q, obs.set, &rep) || hit;
    }
    fmt::print("{}: {}\n", cc == c.fine.get() ? "fine" : "search", hit ? "COLLIDES" : "free");
    for (auto& l : rep.describe(*c.world)) fmt::print("   {}\n", l);
  }
  // Extent relative to the base, in the base frame (assumes theta = 0 for the box).
  const double bx = q[static_cast<std::size_t>(c.v("x"))], by = q[static_cast<std::size_t>(c.v("y"))];
  auto b = c.search->bounds(r, q);
  fmt::print("bounds rel. base: x [{:.3f}, {:.3f}] y [{:.3f}, {:.3f}] z [{:.3f}, {:.3f}]\n", b.min().x() - bx,
             b.max().x() - bx, b.min().y() - by, b.max().y() - by, b.min().z(), b.max().z());
  for (const char* f : {"r_gripper", "l_gripper"}) {
    auto fi = c.robot->findFrame(f);
    Pose p = c.robot->framePose(*fi, q);
    Eigen::Vector3d t = p.translation();
    fmt::print("{}: at ({:.3f}, {:.3f}, {:.3f}) rel. base; x axis ({:.2f} {:.2f} {:.2f}) z axis ({:.2f} {:.2f} {:.2f})\n", f,
               t.x() - bx, t.y() - by, t.z(), p.linear()(0, 0), p.linear()(1, 0), p.linear()(2, 0), p.linear()(0, 2),
               p.linear()(1, 2), p.linear()(2, 2));
  }
  auto lp = c.robot->linkPoses(q);
  for (std::size_t k = 0; k < r.attachments().size(); ++k) {
    Pose p = r.loadPose(*c.world, k, lp);
    fmt::print("load {}: ({:.3f}, {:.3f}, {:.3f}) rel. base\n", c.world->robot(r.attachments()[k].object).name(),
               p.translation().x() - bx, p.translation().y() - by, p.translation().z());
  }
}

// A validity checker: self + static + the given obstacle bodies, at one detail.
class Valid final : public motion::ValidityChecker {
 public:
  Valid(Ctx& c, geo::CollisionDetail d, geo::ComposedRobot r, bool restingObjects) : cc_(c.world, d), r_(std::move(r)) {
    if (restingObjects)
      for (auto id : c.world->objectIds())
        if (!r_.holds(id)) obs_.push_back(std::make_unique<motion::BodyObstacle>(cc_, r_, id, c.objectPose(id)));
  }
  void addResting(Ctx& /*c*/, geo::RobotId id, const Pose& p) {
    obs_.push_back(std::make_unique<motion::BodyObstacle>(cc_, r_, id, p));
  }
  bool isValid(const Config& q) override {
    if (cc_.inCollision(r_, std::span<const double>(q.data(), static_cast<std::size_t>(q.size())))) return false;
    for (auto& o : obs_)
      if (!o->isValid(q)) return false;
    return true;
  }
  std::vector<std::string> explain(const Ctx& c, const Config& q) {
    geo::CollisionReport rep;
    cc_.inCollision(r_, std::span<const double>(q.data(), static_cast<std::size_t>(q.size())), &rep);
    auto out = rep.describe(*c.world);
    for (auto& o : obs_)
      if (!o->isValid(q)) out.push_back("vs " + o->name());
    return out;
  }

 private:
  geo::CollisionChecker cc_;
  geo::ComposedRobot r_;
  std::vector<std::unique_ptr<motion::BodyObstacle>> obs_;
};

// The space with every variable pinned except those named.
std::shared_ptr<motion::ConfigurationSpace> pinned(const Ctx& c, const std::vector<double>& q,
                                                   const std::vector<std::string>& free) {
  std::vector<motion::JointSpec> js;
  const auto& full = *c.fullSpace;
  for (int i = 0; i < full.dimension(); ++i) {
    const std::string& n = c.robot->variables()[static_cast<std::size_t>(i)].name;
    bool isFree = std::find(free.begin(), free.end(), n) != free.end();
    const double w = full.coordinateWeight(i);
    if (!isFree) {
      js.push_back(motion::JointSpec::real(n, q[static_cast<std::size_t>(i)], q[static_cast<std::size_t>(i)], w));
    } else if (full.isAngle(i)) {
      js.push_back(motion::JointSpec::angle(n, w));
    } else {
      auto b = full.coordinateBounds(i);
      const auto& var = c.robot->variables()[static_cast<std::size_t>(i)];
      js.push_back(motion::JointSpec::real(n, var.lower, var.upper, w));
      (void)b;
    }
  }
  return std::make_shared<motion::ConfigurationSpace>(js);
}

Config toConfig(const std::vector<double>& q) { return Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size())); }

int cmdCheck(Ctx& c, const Args& a) {
  auto q = configOf(c, a);
  report(c, composedOf(c, a.holds), q, true);
  return 0;
}

// Finger angle against a 5 cm box held by grasp `--grasp` of `--object` (robot alone vs the box).
int cmdFingers(Ctx& c, const Args& a) {
  auto q = configOf(c, a);
  auto obj = c.object(a.opts.at("object"));
  int g = c.grasp(obj, a.opts.at("grasp"));
  const geo::Grasp& gr = c.world->grasps(obj)[static_cast<std::size_t>(g)];
  int frame = *c.robot->findFrame(gr.frame);
  const std::string finger = a.opts.at("finger");
  for (double ang = 0.0; ang <= 0.5481; ang += 0.01) {
    q[static_cast<std::size_t>(c.v(finger))] = ang;
    Pose fp = c.robot->framePose(frame, q);
    geo::ObstacleSet set(*c.world);
    set.addObject(obj, fp * gr.frameToObject);
    geo::DistanceReport d;
    double dist = c.fine->distanceToObstacles(geo::ComposedRobot(c.pr2), q, set, &d);
    geo::DistanceReport ds;
    double distS = c.search->distanceToObstacles(geo::ComposedRobot(c.pr2), q, set, &ds);
    fmt::print("{:.2f}: fine {:.4f} {} search {:.4f} {}\n", ang, dist, geo::describe(*c.world, d.a), distS,
               geo::describe(*c.world, ds.a));
  }
  return 0;
}

// Base line through the door: from (x0, y) to (x1, y) at theta.
int cmdDoor(Ctx& c, const Args& a) {
  auto q = configOf(c, a);
  auto r = composedOf(c, a.holds);
  const double theta = a.opts.count("theta") ? std::stod(a.opts.at("theta")) : 0.0;
  for (double y = -0.4; y <= 0.4001; y += 0.05) {
    int hitsF = 0, hitsS = 0;
    for (double x = -1.0; x <= 1.0001; x += 0.01) {
      q[static_cast<std::size_t>(c.v("x"))] = x;
      q[static_cast<std::size_t>(c.v("y"))] = y;
      q[static_cast<std::size_t>(c.v("theta"))] = theta;
      hitsF += c.fine->inCollision(r, q);
      hitsS += c.search->inCollision(r, q);
    }
    fmt::print("y {:+.2f}: fine {} search {} colliding of 201\n", y, hitsF, hitsS);
  }
  return 0;
}

struct Reach {
  int trials = 0;      // grasp members tried
  int runs = 0, converged = 0;  // IK runs (each solveIk from one start) and how many converged
  int free = 0, approach = 0, line = 0;  // grasp members with some solution: free, + approach free, + straight line free
  int memberRuns[8] = {}, memberConverged[8] = {}, memberApproach[8] = {}, memberLine[8] = {};
};

bool lineRetry = false;  // keep trying IK runs until the straight line from the start is free too

bool carrying = false;
int restarts = 5;   // IK runs per grasp member (the first from the start arm values)

// For a base pose and object pose: for each grasp member of `frameName`, up to `restarts` IK
// runs; the first converged solution that is free, whose approach line is followed and free,
// is the member's; then the straight joint line from the start arm values (q) to its pre-grasp.
void reachOnce(Ctx& c, const std::vector<double>& q, const geo::ComposedRobot& holder, geo::RobotId obj,
               const Pose& objPose, const std::string& frameName, Rng& rng, Reach& out, bool verbose) {
  const bool right = frameName == "r_gripper";
  std::vector<std::string> arm;
  for (int k = 0; k < 7; ++k) arm.emplace_back(right ? kRight[k] : kLeft[k]);
  auto space = pinned(c, q, arm);
  int frame = *c.robot->findFrame(frameName);
  motion::FrameKinematics model(*c.robot, frame);
  auto grasps = c.world->grasps(obj);
  for (std::size_t g = 0; g < grasps.size(); ++g) {
    if (grasps[g].frame != frameName) continue;
    ++out.trials;
    // Carrying: the robot holds obj by this member (a place); else obj rests at objPose (a pick).
    const geo::ComposedRobot who = carrying ? holder.withGrasp(*c.world, obj, static_cast<int>(g)) : holder;
    Valid alone(c, geo::CollisionDetail::kSearch, who, false);
    Valid aloneFine(c, geo::CollisionDetail::kFine, who, false);
    for (auto id : c.world->objectIds())
      if (!who.holds(id) && id != obj) {
        alone.addResting(c, id, c.objectPose(id));
        aloneFine.addResting(c, id, c.objectPose(id));
      }
    if (!carrying) {
      alone.addResting(c, obj, objPose);
      aloneFine.addResting(c, obj, objPose);
    }
    motion::MotionValidator mv(*space, alone, 0.01);
    motion::MotionValidator mvFine(*space, aloneFine, 0.01);
    const Pose target = objPose * grasps[g].frameToObject.inverse();
    std::string why = "no IK";
    bool gotFree = false, gotApproach = false, gotLine = false;
    const int m = static_cast<int>(g % 4);
    for (int run = 0; run < restarts && !(lineRetry ? gotLine : gotApproach); ++run) {
      ++out.runs;
      ++out.memberRuns[m];
      auto res = motion::solveIk(model, *space, target, run == 0 ? toConfig(q) : space->sample(rng));
      if (!res.converged) continue;
      ++out.converged;
      ++out.memberConverged[m];
      if (!alone.isValid(res.q)) {
        why = "grasp collides:";
        for (auto& l : alone.explain(c, res.q)) why += " [" + l + "]";
        continue;
      }
      gotFree = true;
      const Eigen::Vector3d disp = target.linear() * grasps[g].approach->direction * grasps[g].approach->distance;
      auto line = motion::followStraightLine(model, *space, res.q, disp);
      if (!line.ok()) {
        why = "approach line: " + line.failure;
        continue;
      }
      bool lineFree = true;
      for (std::size_t k = 1; k < line.waypoints.size() && lineFree; ++k)
        lineFree = alone.isValid(line.waypoints[k]) && mv.checkMotion(line.waypoints[k - 1], line.waypoints[k]);
      if (!lineFree) {
        why = "approach line collides";
        continue;
      }
      gotApproach = true;
      const Config& pre = line.waypoints.back();
      const bool straight = mv.checkMotion(toConfig(q), pre);
      const bool straightFine = mvFine.checkMotion(toConfig(q), pre);
      gotLine = straight;
      if (verbose) {
        fmt::print("  {}: run {} ok; straight line from start: search {} fine {}\n", grasps[g].name, run,
                   straight ? "free" : "COLLIDES", straightFine ? "free" : "COLLIDES");
        std::string s, s2;
        for (auto& n : arm) s += fmt::format("{:.3f},", pre[c.v(n)]);
        for (auto& n : arm) s2 += fmt::format("{:.3f},", res.q[c.v(n)]);
        fmt::print("     grasp {}\n     pre-grasp {}\n", s2, s);
        if (!straight) {
          for (int k = 1; k < 100; ++k) {
            Config m = space->interpolate(toConfig(q), pre, k / 100.0);
            if (!alone.isValid(m)) {
              fmt::print("     first collision at t = {:.2f}:", k / 100.0);
              for (auto& l : alone.explain(c, m)) fmt::print(" [{}]", l);
              fmt::print("\n");
              break;
            }
          }
        }
      }
    }
    out.free += gotFree;
    out.approach += gotApproach;
    out.line += gotLine;
    out.memberApproach[m] += gotApproach;
    out.memberLine[m] += gotLine;
    if (verbose && !gotApproach) fmt::print("  {}: {}\n", grasps[g].name, why);
  }
}

// Reach an object where it starts (or --at u,v on --surface) from base poses on a grid.
int cmdReach(Ctx& c, const Args& a) {
  auto q = configOf(c, a);
  auto holder = composedOf(c, a.holds);
  auto obj = c.object(a.opts.at("object"));
  const std::string frameName = a.opts.at("frame");
  Pose objPose = c.objectPose(obj);
  if (a.opts.count("at")) {
    auto uv = parseList(a.opts.at("at"));
    const auto& s = c.world->surfaces()[static_cast<std::size_t>(*c.world->findSurface(a.opts.at("surface")))];
    objPose = geo::restingPose(s, c.world->placements(obj)[0], uv.at(0), uv.at(1), uv.size() > 2 ? uv[2] : 0.0);
  }
  auto xs = parseList(a.opts.at("xs"));
  auto ys = parseList(a.opts.at("ys"));
  auto ts = parseList(a.opts.at("thetas"));
  Rng rng(1);
  Reach total;
  const bool verbose = a.opts.count("verbose");
  if (a.opts.count("restarts")) restarts = std::stoi(a.opts.at("restarts"));
  carrying = a.opts.count("carrying") > 0;
  lineRetry = a.opts.count("line-retry") > 0;
  for (double x : xs)
    for (double y : ys)
      for (double t : ts) {
        q[static_cast<std::size_t>(c.v("x"))] = x;
        q[static_cast<std::size_t>(c.v("y"))] = y;
        q[static_cast<std::size_t>(c.v("theta"))] = t;
        Reach r;
        if (verbose) fmt::print("base ({:.2f}, {:.2f}, {:.2f}):\n", x, y, t);
        if (c.search->inCollision(holder, q)) {
          if (verbose) fmt::print("  base pose collides\n");
          continue;
        }
        reachOnce(c, q, holder, obj, objPose, frameName, rng, r, verbose);
        fmt::print("base ({:.2f}, {:.2f}, {:.2f}): grasps {} IK runs {}/{} free {} approach {} straight {}\n", x, y, t,
                   r.trials, r.converged, r.runs, r.free, r.approach, r.line);
        total.trials += r.trials;
        total.runs += r.runs;
        total.converged += r.converged;
        total.free += r.free;
        total.approach += r.approach;
        total.line += r.line;
        for (int m = 0; m < 8; ++m) {
          total.memberRuns[m] += r.memberRuns[m];
          total.memberConverged[m] += r.memberConverged[m];
          total.memberApproach[m] += r.memberApproach[m];
          total.memberLine[m] += r.memberLine[m];
        }
      }
  fmt::print("total: grasps {} IK runs converged {}/{} ({:.0f}%) free {} approach {} straight {}\n", total.trials,
             total.converged, total.runs, 100.0 * total.converged / std::max(1, total.runs), total.free, total.approach,
             total.line);
  for (int m = 0; m < 4; ++m)
    fmt::print("member {}: IK runs converged {}/{} ({:.0f}%), approach {}, straight {}\n", m, total.memberConverged[m],
               total.memberRuns[m], 100.0 * total.memberConverged[m] / std::max(1, total.memberRuns[m]),
               total.memberApproach[m], total.memberLine[m]);
  return 0;
}

// IK of --frame to --target x,y,z[,roll,pitch,yaw] in the base frame (base at its values), from
// --tries random starts; prints the collision-free solutions (fine and search) with the extent.
int cmdIk(Ctx& c, const Args& a) {
  auto q = configOf(c, a);
  auto holder = composedOf(c, a.holds);
  const std::string frameName = a.opts.at("frame");
  const bool right = frameName == "r_gripper";
  std::vector<std::string> arm;
  for (int k = 0; k < 7; ++k) arm.emplace_back(right ? kRight[k] : kLeft[k]);
  auto space = pinned(c, q, arm);
  motion::FrameKinematics model(*c.robot, *c.robot->findFrame(frameName));
  auto t = parseList(a.opts.at("target"));
  t.resize(6, 0.0);
  const double bx = q[static_cast<std::size_t>(c.v("x"))], by = q[static_cast<std::size_t>(c.v("y"))],
               bt = q[static_cast<std::size_t>(c.v("theta"))];
  Pose base = Pose::Identity();
  base.translation() = Eigen::Vector3d(bx, by, 0);
  base.linear() = Eigen::AngleAxisd(bt, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Pose rel = Pose::Identity();
  rel.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  rel.linear() = (Eigen::AngleAxisd(t[5], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(t[4], Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(t[3], Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  const Pose target = base * rel;
  const int tries = a.opts.count("tries") ? std::stoi(a.opts.at("tries")) : 30;
  Rng rng(a.opts.count("seed") ? std::stoull(a.opts.at("seed")) : 1);
  for (int k = 0; k < tries; ++k) {
    Config start = k == 0 ? toConfig(q) : space->sample(rng);
    auto res = motion::solveIk(model, *space, target, start);
    if (!res.converged) continue;
    std::vector<double> qq(res.q.data(), res.q.data() + res.q.size());
    const bool fs = !c.search->inCollision(holder, qq);
    const bool ff = !c.fine->inCollision(holder, qq);
    auto b = c.search->bounds(holder, qq);
    std::string s;
    for (auto& n : arm) s += fmt::format("{:.3f},", qq[static_cast<std::size_t>(c.v(n))]);
    s.pop_back();
    if (a.opts.count("free") && !(fs && ff)) continue;
    fmt::print("W {:.3f} {} search {} fine {} y [{:.3f}, {:.3f}] x max {:.3f}\n", right ? by - b.min().y() : b.max().y() - by, s, fs ? "free" : "COLL", ff ? "free" : "COLL",
               b.min().y() - by, b.max().y() - by, b.max().x() - bx);
  }
  return 0;
}

// Sweeps --j1 over [lo,hi] and --j2 over [lo,hi] (--r1 lo,hi,step --r2 ...) and counts the
// configurations where links --a and --b touch, fine and search.
int cmdPair(Ctx& c, const Args& a) {
  auto q = configOf(c, a);
  geo::ComposedRobot r(c.pr2);
  auto r1 = parseList(a.opts.at("r1")), r2 = parseList(a.opts.at("r2"));
  const int j1 = c.v(a.opts.at("j1")), j2 = c.v(a.opts.at("j2"));
  const int la = *c.robot->findLink(a.opts.at("a")), lb = *c.robot->findLink(a.opts.at("b"));
  int n = 0, hf = 0, hs = 0;
  double firstF = 1e9, firstS = 1e9;
  for (double v1 = r1[0]; v1 <= r1[1] + 1e-9; v1 += r1[2])
    for (double v2 = r2[0]; v2 <= r2[1] + 1e-9; v2 += r2[2]) {
      q[static_cast<std::size_t>(j1)] = v1;
      q[static_cast<std::size_t>(j2)] = v2;
      ++n;
      for (auto* cc : {c.fine.get(), c.search.get()}) {
        geo::CollisionReport rep;
        cc->selfCollides(r, q, &rep);
        for (auto& p : rep.pairs)
          if ((p.a.link == la && p.b.link == lb) || (p.a.link == lb && p.b.link == la)) {
            if (cc == c.fine.get()) {
              ++hf;
              firstF = std::min(firstF, std::abs(v1));
            } else {
              ++hs;
              firstS = std::min(firstS, std::abs(v1));
            }
            break;
          }
      }
    }
  fmt::print("{} configurations: the pair touches at {} (fine), {} (search); smallest |j1| touching: fine {:.3f} search {:.3f}\n",
             n, hf, hs, firstF, firstS);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    fmt::print(stderr, "probe WORLD check|fingers|door|reach ...\n");
    return 2;
  }
  Ctx c;
  c.world = io::loadWorld(argv[1]);
  c.pr2 = *c.world->findRobot("pr2");
  c.robot = &c.world->robot(c.pr2);
  for (std::size_t i = 0; i < c.robot->variables().size(); ++i) c.var[c.robot->variables()[i].name] = static_cast<int>(i);
  c.fine = std::make_unique<geo::CollisionChecker>(c.world, geo::CollisionDetail::kFine);
  c.search = std::make_unique<geo::CollisionChecker>(c.world, geo::CollisionDetail::kSearch);
  c.fullSpace = motion::robotSpace(*c.world, geo::ComposedRobot(c.pr2));
  Args a = parseArgs(argc, argv, 3);
  std::string cmd = argv[2];
  if (cmd == "check") return cmdCheck(c, a);
  if (cmd == "fingers") return cmdFingers(c, a);
  if (cmd == "door") return cmdDoor(c, a);
  if (cmd == "reach") return cmdReach(c, a);
  if (cmd == "ik") return cmdIk(c, a);
  if (cmd == "pair") return cmdPair(c, a);
  fmt::print(stderr, "unknown command\n");
  return 2;
}
