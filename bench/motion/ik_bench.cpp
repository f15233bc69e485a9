// Inverse kinematics of the Panda's arm (examples/panda-table: the chain from the world to its
// `gripper` frame, panda_hand + 0.1034 m along z): our damped least squares (motion/ik.hpp, the
// options the grasp∩placement sampler uses) against Orocos KDL's ChainIkSolverPos_LMA
// (Levenberg-Marquardt, no joint limits) and ChainIkSolverPos_NR_JL (Newton-Raphson with the
// pseudo-inverse, joint limits), on the same chain. Targets are reachable: the frame's pose at
// uniform random configurations within the limits; each solver starts from the same random
// configuration, and the "+ 3 restarts" rows restart from the same further random configurations
// (the sampler's solveIkWithRestarts with 3 restarts). A solve succeeds when our forward
// kinematics puts the frame within 1e-4 m and 1e-3 rad of the target at a configuration within
// the joint limits (KDL's revolute values are first brought within 2 pi of their range).
//
//   ik_bench [--world FILE] [--targets 300] [--seed 1] [--frame gripper]
// The KDL chain is built from our robot model (joint origins and axes), not from the URDF, and its
// forward kinematics is checked against ours before timing.
#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/statistics.hpp"
#include "geometry/composed_robot.hpp"
#include "io/world_loader.hpp"
#include "motion/grasp_sampler.hpp"
#include "motion/robot_adapter.hpp"

#ifndef ASYMOV_SOURCE_DIR
#define ASYMOV_SOURCE_DIR "."
#endif

namespace asymov::bench {
namespace {

namespace geo = asymov::geometry;
using motion::Config;
using motion::Pose;

KDL::Frame toKdl(const Eigen::Isometry3d& p) {
  const Eigen::Matrix3d& r = p.linear();
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
                    KDL::Vector(p.translation().x(), p.translation().y(), p.translation().z()));
}

Pose fromKdl(const KDL::Frame& f) {
  Pose p = Pose::Identity();
  for (int i = 0; i < 3; ++i) {
    p.translation()[i] = f.p(i);
    for (int j = 0; j < 3; ++j) p.linear()(i, j) = f.M(i, j);
  }
  return p;
}

// The world -> frame chain of `robot` as KDL segments: per joint a fixed segment for its origin,
// then one for its motion (revolute or prismatic about its axis); last, the frame's pose on its
// link. `variables` gets, per KDL joint, the index of its value in our configurations, and
// `limits` its limits (+-1e9 for a continuous joint).
KDL::Chain kdlChain(const geo::Robot& robot, int frame, std::vector<int>& variables,
                    std::vector<std::pair<double, double>>& limits) {
  std::vector<int> joints;
  for (int link = robot.frame(frame).link; link >= 0;) {
    const int j = robot.parentJoint(link);
    joints.push_back(j);
    link = robot.joints()[static_cast<std::size_t>(j)].parent;
  }
  std::reverse(joints.begin(), joints.end());
  KDL::Chain chain;
  for (int j : joints) {
    const geo::Joint& joint = robot.joints()[static_cast<std::size_t>(j)];
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), toKdl(joint.origin)));
    if (joint.type == geo::JointType::kFixed) continue;
    if (joint.mimic || (joint.type != geo::JointType::kRevolute && joint.type != geo::JointType::kPrismatic))
      throw std::runtime_error("ik_bench: the chain has a joint other than revolute, prismatic or fixed");
    const KDL::Vector axis(joint.axis.x(), joint.axis.y(), joint.axis.z());
    const auto type = joint.type == geo::JointType::kRevolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis;
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Vector::Zero(), axis, type), KDL::Frame::Identity()));
    variables.push_back(robot.firstVariable(j));
    limits.push_back(joint.limits.empty() ? std::pair{-1e9, 1e9} : joint.limits.front());
  }
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), toKdl(robot.frame(frame).pose)));
  return chain;
}

// Counts the forward-kinematics calls of a KDL solver: one per NR_JL iteration.
class CountingFk final : public KDL::ChainFkSolverPos_recursive {
 public:
  using KDL::ChainFkSolverPos_recursive::ChainFkSolverPos_recursive;
  int JntToCart(const KDL::JntArray& q, KDL::Frame& p, int segment = -1) override {
    ++calls;
    return ChainFkSolverPos_recursive::JntToCart(q, p, segment);
  }
  int JntToCart(const KDL::JntArray& q, std::vector<KDL::Frame>& p, int segment = -1) override {
    ++calls;
    return ChainFkSolverPos_recursive::JntToCart(q, p, segment);
  }
  long calls = 0;
};

struct Problem {
  Pose target;
  Config start;
  std::uint64_t restartSeed;
};

struct Solve {
  bool ok = false;
  double seconds = 0;
  double iterations = 0;
  double attempts = 1;
  int missedTolerance = 0, outOfLimits = 0;  // runs called converged that were not
};

struct Context {
  std::shared_ptr<const geo::World> world;
  const geo::Robot* robot = nullptr;
  int frame = 0;
  std::shared_ptr<const motion::ConfigurationSpace> space;
  std::unique_ptr<motion::FrameKinematics> model;
  KDL::Chain chain;
  std::vector<int> variables;
  KDL::JntArray qMin, qMax;
};

// What one run gave: the target within the tolerances and limits, or why not.
enum class Outcome { kReached, kFailed, kMissedTolerance, kOutOfLimits };

// Our check of a run's result; `claimed`: the solver said it converged.
Outcome check(const Context& c, const Pose& target, const Config& q, bool claimed) {
  if (!claimed) return Outcome::kFailed;
  const motion::Vector6 e = motion::poseError(target, c.model->forward(q));
  if (e.head<3>().norm() > 1e-4 || e.tail<3>().norm() > 1e-3) return Outcome::kMissedTolerance;
  Config clamped = q;
  c.space->enforceBounds(clamped);
  if (c.space->distance(clamped, q) > 1e-9) return Outcome::kOutOfLimits;
  return Outcome::kReached;
}

// Our configuration with the KDL joint values put in; revolute values brought within 2 pi of
// their limits when that is possible.
Config fromJoints(const Context& c, const Config& base, const KDL::JntArray& q) {
  Config out = base;
  for (std::size_t k = 0; k < c.variables.size(); ++k) {
    double v = q(static_cast<unsigned>(k));
    const double lo = c.qMin(static_cast<unsigned>(k)), hi = c.qMax(static_cast<unsigned>(k));
    while (v > hi && v - 2 * std::numbers::pi >= lo) v -= 2 * std::numbers::pi;
    while (v < lo && v + 2 * std::numbers::pi <= hi) v += 2 * std::numbers::pi;
    out[c.variables[k]] = v;
  }
  return out;
}

KDL::JntArray toJoints(const Context& c, const Config& q) {
  KDL::JntArray out(static_cast<unsigned>(c.variables.size()));
  for (std::size_t k = 0; k < c.variables.size(); ++k) out(static_cast<unsigned>(k)) = q[c.variables[k]];
  return out;
}

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// `once` solves from one start; with restarts it is called again from space samples of an Rng
// seeded as ours is, until it succeeds or the restarts are spent.
using Once = std::function<Outcome(const Config&, double&)>;

Solve withRestarts(const Context& c, const Problem& p, int restarts, const Once& once) {
  Solve s;
  Rng rng(p.restartSeed);
  const double t0 = now();
  double iterations = 0;
  auto run = [&](const Config& start) {
    const Outcome o = once(start, iterations);
    s.missedTolerance += o == Outcome::kMissedTolerance;
    s.outOfLimits += o == Outcome::kOutOfLimits;
    return o == Outcome::kReached;
  };
  s.ok = run(p.start);
  for (int i = 0; i < restarts && !s.ok; ++i) {
    s.ok = run(c.space->sample(rng));
    ++s.attempts;
  }
  s.seconds = now() - t0;
  s.iterations = iterations;
  return s;
}

void printRow(const std::string& name, const std::vector<Solve>& solves, double baselineMedian) {
  std::vector<double> t, it, tOk;
  double ok = 0, total = 0;
  int missed = 0, outOfLimits = 0;
  for (const Solve& s : solves) {
    missed += s.missedTolerance;
    outOfLimits += s.outOfLimits;
    t.push_back(s.seconds * 1e6);
    it.push_back(s.iterations);
    if (s.ok) tOk.push_back(s.seconds * 1e6);
    ok += s.ok;
    total += s.seconds;
  }
  const double median = quantile(t, 0.5);
  fmt::print("{:<44} {:>7.1f}% {:>9.1f} {:>9.1f} {:>9.1f} {:>7.2f} {:>9.1f} {:>8.0f} {:>11.1f} {:>6} {:>6}\n", name,
             100 * ok / static_cast<double>(solves.size()), quantile(t, 0.25), median, quantile(t, 0.75),
             baselineMedian / median, quantile(tOk, 0.5), quantile(it, 0.5), ok > 0 ? 1e6 * total / ok : 0.0,
             missed, outOfLimits);
}

}  // namespace
}  // namespace asymov::bench

int main(int argc, char** argv) {
  using namespace asymov;
  namespace geo = asymov::geometry;
  using bench::Solve;
  using motion::Config;
  std::string worldFile = std::string(ASYMOV_SOURCE_DIR) + "/examples/panda-table/world.yaml";
  std::string frameName = "gripper";
  int targets = 300;
  std::uint64_t seed = 1;
  CLI::App app{"motion/ik's damped least squares against Orocos KDL's solvers on the Panda's arm"};
  app.add_option("--world", worldFile, "world file");
  app.add_option("--targets", targets, "reachable targets")->check(CLI::PositiveNumber);
  app.add_option("--seed", seed, "first seed");
  app.add_option("--frame", frameName, "attachment frame");
  CLI11_PARSE(app, argc, argv);
  bench::Context c;
  c.world = io::loadWorld(worldFile);
  const geo::RobotId id = c.world->robotIds().front();
  c.robot = &c.world->robot(id);
  const std::optional<int> frame = c.robot->findFrame(frameName);
  if (!frame) {
    std::fprintf(stderr, "robot '%s' has no frame '%s'\n", c.robot->name().c_str(), frameName.c_str());
    return 2;
  }
  c.frame = *frame;
  c.space = motion::robotSpace(*c.world, geo::ComposedRobot(id));
  c.model = std::make_unique<motion::FrameKinematics>(*c.robot, c.frame);
  std::vector<std::pair<double, double>> limits;
  c.chain = bench::kdlChain(*c.robot, c.frame, c.variables, limits);
  const unsigned nj = c.chain.getNrOfJoints();
  c.qMin.resize(nj);
  c.qMax.resize(nj);
  for (unsigned k = 0; k < nj; ++k) {
    c.qMin(k) = limits[k].first;
    c.qMax(k) = limits[k].second;
  }

  // Problems, and the check that KDL's forward kinematics is ours.
  Rng rng(seed);
  std::vector<bench::Problem> problems;
  KDL::ChainFkSolverPos_recursive fk(c.chain);
  double fkError = 0;
  for (int i = 0; i < targets; ++i) {
    const Config goal = c.space->sample(rng);
    bench::Problem p{c.model->forward(goal), c.space->sample(rng), rng.next()};
    KDL::Frame f;
    fk.JntToCart(bench::toJoints(c, goal), f);
    fkError = std::max(fkError, motion::poseError(p.target, bench::fromKdl(f)).norm());
    problems.push_back(std::move(p));
  }
  fmt::print("{}: robot '{}', frame '{}', {} joints in the chain ({} coordinates), {} targets, seed {}\n", worldFile,
             c.robot->name(), frameName, nj, c.space->dimension(), targets, seed);
  fmt::print("KDL forward kinematics against ours: largest pose difference {:.2e}\n", fkError);
  if (fkError > 1e-9) {
    std::fprintf(stderr, "ik_bench: KDL's chain does not match the robot model\n");
    return 1;
  }

  const motion::IkOptions options;  // what GraspPlacementSampler uses
  auto ours = [&](const bench::Problem& p) {
    return [&c, &p, &options](const Config& start, double& iterations) {
      const motion::IkResult r = motion::solveIk(*c.model, *c.space, p.target, start, options);
      iterations += r.iterations;
      return bench::check(c, p.target, r.q, r.converged);
    };
  };
  KDL::ChainIkSolverPos_LMA lma(c.chain);  // KDL's defaults: eps 1e-5, 500 iterations
  Eigen::Matrix<double, 6, 1> weights;
  weights << 1, 1, 1, 0.1, 0.1, 0.1;
  KDL::ChainIkSolverPos_LMA lmaWeighted(c.chain, weights);
  bench::CountingFk countingFk(c.chain);
  KDL::ChainIkSolverVel_pinv pinv(c.chain);
  KDL::ChainIkSolverPos_NR_JL nrjl(c.chain, c.qMin, c.qMax, countingFk, pinv);  // 100 iterations, eps 1e-6
  auto kdlLma = [&](KDL::ChainIkSolverPos_LMA& solver, const bench::Problem& p) {
    return [&c, &p, &solver](const Config& start, double& iterations) {
      KDL::JntArray out(static_cast<unsigned>(c.variables.size()));
      const bool claimed = solver.CartToJnt(bench::toJoints(c, start), bench::toKdl(p.target), out) >= 0;
      iterations += solver.lastNrOfIter;
      return bench::check(c, p.target, bench::fromJoints(c, start, out), claimed);
    };
  };
  auto kdlNr = [&](const bench::Problem& p) {
    return [&c, &p, &nrjl, &countingFk](const Config& start, double& iterations) {
      KDL::JntArray out(static_cast<unsigned>(c.variables.size()));
      const long before = countingFk.calls;
      const bool claimed = nrjl.CartToJnt(bench::toJoints(c, start), bench::toKdl(p.target), out) >= 0;
      iterations += static_cast<double>(countingFk.calls - before);
      return bench::check(c, p.target, bench::fromJoints(c, start, out), claimed);
    };
  };

  std::vector<std::pair<std::string, std::vector<Solve>>> rows;
  for (const int restarts : {0, 3}) {
    const std::string suffix = restarts ? " + 3 restarts" : "";
    std::vector<Solve> a, b, w, n;
    for (const auto& p : problems) {
      a.push_back(bench::withRestarts(c, p, restarts, ours(p)));
      b.push_back(bench::withRestarts(c, p, restarts, kdlLma(lma, p)));
      w.push_back(bench::withRestarts(c, p, restarts, kdlLma(lmaWeighted, p)));
      n.push_back(bench::withRestarts(c, p, restarts, kdlNr(p)));
    }
    rows.emplace_back("ours: DLS (motion/ik)" + suffix, std::move(a));
    rows.emplace_back("KDL LMA (defaults)" + suffix, std::move(b));
    rows.emplace_back("KDL LMA (rotation weight 0.1)" + suffix, std::move(w));
    rows.emplace_back("KDL NR_JL (defaults)" + suffix, std::move(n));
  }
  fmt::print(
      "\ntimes in microseconds per call (each includes our check of the result: forward kinematics and bounds);\n"
      "'vs ours': our median / this median (same restarts); 'med. ok': median time of the successful calls;\n"
      "'iter.': median iterations per call (NR_JL: its forward-kinematics calls); 'per success': total time /\n"
      "successes; 'missed', 'limits': runs the solver called converged that miss the tolerances, that leave\n"
      "the joint limits\n");
  fmt::print("{:<44} {:>8} {:>9} {:>9} {:>9} {:>7} {:>9} {:>8} {:>11} {:>6} {:>6}\n", "solver", "success", "q1", "median",
             "q3", "vs ours", "med. ok", "iter.", "per success", "missed", "limits");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::vector<double> t;
    for (const Solve& s : rows[i / 4 * 4].second) t.push_back(s.seconds);
    bench::printRow(rows[i].first, rows[i].second, quantile(t, 0.5) * 1e6);
  }
  return 0;
}
