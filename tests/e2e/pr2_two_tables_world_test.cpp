// The geometry of examples/pr2-two-tables (geometry.md there): the PR2's tucked arms, which are also
// the carry configuration of each arm, are free of the robot and of the static world, alone and
// holding a box in each gripper by any grasp of their families, under both the search's check
// (the links' convex hulls) and the fine check (the meshes); the tucked base drives straight
// through the doorway, and not beside it; at a base pose before table-1 the right arm reaches
// box-a by inverse kinematics, backs off along the grasp's approach, and the joint-space
// straight line from the tuck to that pre-grasp is free; the six link pairs the world adds to
// the disabled ones (each upper arm and its forearm, each forearm and its finger links) touch
// nowhere in the joint range.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <regex>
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
#include "support/run_program.hpp"
#include "support/temp_dir.hpp"

namespace asymov {
namespace {

namespace geo = asymov::geometry;
using motion::Config;

const std::string kWorld = std::string(ASYMOV_SOURCE_DIR) + "/examples/pr2-two-tables/world.yaml";

struct Pr2World {
  Pr2World() : world(io::loadWorld(kWorld)) {
    pr2 = *world->findRobot("pr2");
    boxA = *world->findRobot("box-a");
    boxB = *world->findRobot("box-b");
    tuck = world->initialConfiguration(pr2);
  }
  int variable(const std::string& name) const {
    const auto vars = world->robot(pr2).variables();
    for (std::size_t i = 0; i < vars.size(); ++i)
      if (vars[i].name == name) return static_cast<int>(i);
    ADD_FAILURE() << "no variable " << name;
    return 0;
  }
  int grasp(geo::RobotId object, const std::string& name) const {
    const auto grasps = world->grasps(object);
    for (std::size_t i = 0; i < grasps.size(); ++i)
      if (grasps[i].name == name) return static_cast<int>(i);
    ADD_FAILURE() << "no grasp " << name;
    return 0;
  }
  std::vector<double> at(double x, double y, double theta) const {
    std::vector<double> q = tuck;
    q[static_cast<std::size_t>(variable("x"))] = x;
    q[static_cast<std::size_t>(variable("y"))] = y;
    q[static_cast<std::size_t>(variable("theta"))] = theta;
    return q;
  }
  std::shared_ptr<const geo::World> world;
  geo::RobotId pr2, boxA, boxB;
  std::vector<double> tuck;
};

// Free of itself and of the static world for both checks; the collisions, if any, for the message.
std::string collisions(const Pr2World& w, const geo::ComposedRobot& robot, const std::vector<double>& q) {
  std::string out;
  for (geo::CollisionDetail detail : {geo::CollisionDetail::kSearch, geo::CollisionDetail::kFine}) {
    geo::CollisionChecker checker(w.world, detail);
    geo::CollisionReport report;
    if (checker.inCollision(robot, q, &report))
      for (const std::string& line : report.describe(*w.world))
        out += std::string(detail == geo::CollisionDetail::kSearch ? "search: " : "fine: ") + line + "\n";
  }
  return out;
}

TEST(Pr2TwoTablesWorld, CheckFindsNoCollisionInTheInitialState) {
  const testing::ProgramResult run = testing::runAsymov({"check", kWorld});
  EXPECT_EQ(run.exitCode, 0) << run.output();
  EXPECT_NE(run.output().find("initial state: no collision"), std::string::npos) << run.output();
  EXPECT_NE(run.output().find("object box-a: free base, 1 shape, 8 grasps, 1 placement"), std::string::npos)
      << run.output();
}

// Tuck = carry: each arm holding a box by each of the four members of its family (the right arm
// box-a, the left arm box-b), both at once, every box within 0.35 m of the base's centre line
// (the base is 0.668 m wide) and above the tables (0.70 m).
TEST(Pr2TwoTablesWorld, TuckAndCarryAreFree) {
  const Pr2World w;
  EXPECT_EQ(collisions(w, geo::ComposedRobot(w.pr2), w.tuck), "");
  geo::CollisionChecker checker(w.world, geo::CollisionDetail::kSearch);
  const double baseY = w.tuck[static_cast<std::size_t>(w.variable("y"))];
  for (int k = 0; k < 4; ++k) {
    const std::string member = "-side-" + std::to_string(k);
    const auto right = geo::ComposedRobot(w.pr2).withGrasp(*w.world, w.boxA, w.grasp(w.boxA, "right" + member));
    const auto left = geo::ComposedRobot(w.pr2).withGrasp(*w.world, w.boxB, w.grasp(w.boxB, "left" + member));
    const auto both = right.withGrasp(*w.world, w.boxB, w.grasp(w.boxB, "left" + member));
    EXPECT_EQ(collisions(w, right, w.tuck), "") << member;
    EXPECT_EQ(collisions(w, left, w.tuck), "") << member;
    EXPECT_EQ(collisions(w, both, w.tuck), "") << member;
    const auto linkPoses = w.world->robot(w.pr2).linkPoses(w.tuck);
    for (std::size_t a = 0; a < both.attachments().size(); ++a) {
      const Eigen::Vector3d p = both.loadPose(*w.world, a, linkPoses).translation();
      EXPECT_LT(std::abs(p.y() - baseY), 0.35 - 0.025) << member;
      EXPECT_GT(p.z(), 0.9) << member;
    }
    const Eigen::AlignedBox3d bounds = checker.bounds(both, w.tuck);
    EXPECT_LT(bounds.max().y() - baseY, 0.345) << member;
    EXPECT_GT(bounds.min().y() - baseY, -0.345) << member;
  }
}

// The base's straight line from the west room to the east one through the doorway (the wall at
// x = 0, the opening at |y| < 0.6): free at 1 cm steps, tucked, and tucked holding both boxes,
// on the doorway's axis and 0.2 m off it; 0.45 m off it the robot meets the wall.
TEST(Pr2TwoTablesWorld, TheTuckedBasePassesTheDoorway) {
  const Pr2World w;
  const auto both = geo::ComposedRobot(w.pr2)
                        .withGrasp(*w.world, w.boxA, w.grasp(w.boxA, "right-side-2"))
                        .withGrasp(*w.world, w.boxB, w.grasp(w.boxB, "left-side-2"));
  for (geo::CollisionDetail detail : {geo::CollisionDetail::kSearch, geo::CollisionDetail::kFine}) {
    geo::CollisionChecker checker(w.world, detail);
    for (const geo::ComposedRobot& robot : {geo::ComposedRobot(w.pr2), both}) {
      for (double y : {0.0, 0.2, -0.2}) {
        int colliding = 0;
        for (int i = 0; i <= 200; ++i) colliding += checker.inCollision(robot, w.at(-1.0 + 0.01 * i, y, 0.0));
        EXPECT_EQ(colliding, 0) << robot.describe(*w.world) << " y " << y;
      }
      int colliding = 0;
      for (int i = 0; i <= 200; ++i) colliding += checker.inCollision(robot, w.at(-1.0 + 0.01 * i, 0.45, 0.0));
      EXPECT_GT(colliding, 0) << robot.describe(*w.world);
    }
  }
}

// Before table-1, at the base pose (-0.85, -0.8, pi), the right gripper takes box-a by the
// member that faces it (right-side-2: the gripper points along -x, away from the robot), backs off
// 0.1 m along the grasp's approach (a straight line followed by inverse kinematics, free), and
// the joint-space straight line from the tuck to that pre-grasp is free (the search's check, the
// other box resting where it starts, box-a touched only as its approach allows).
TEST(Pr2TwoTablesWorld, TheRightArmReachesBoxAFromTheTuck) {
  const Pr2World w;
  const std::vector<double> start = w.at(-0.85, -0.8, std::numbers::pi);
  const geo::ComposedRobot robot(w.pr2);
  // The space of the right arm alone: every other value pinned where it is.
  const auto full = motion::robotSpace(*w.world, robot);
  std::vector<motion::JointSpec> joints;
  const auto vars = w.world->robot(w.pr2).variables();
  for (int i = 0; i < full->dimension(); ++i) {
    const std::string& name = vars[static_cast<std::size_t>(i)].name;
    const double v = start[static_cast<std::size_t>(i)], weight = full->coordinateWeight(i);
    if (name.rfind("r_", 0) != 0 || name.find("gripper") != std::string::npos)
      joints.push_back(motion::JointSpec::real(name, v, v, weight));
    else if (full->isAngle(i))
      joints.push_back(motion::JointSpec::angle(name, weight));
    else
      joints.push_back(motion::JointSpec::real(name, vars[static_cast<std::size_t>(i)].lower,
                                               vars[static_cast<std::size_t>(i)].upper, weight));
  }
  const motion::ConfigurationSpace space(joints);
  const int g = w.grasp(w.boxA, "right-side-2");
  const geo::Grasp& grasp = w.world->grasps(w.boxA)[static_cast<std::size_t>(g)];
  const motion::FrameKinematics model(w.world->robot(w.pr2), *w.world->robot(w.pr2).findFrame("r_gripper"));
  const auto boxPose = [&](geo::RobotId id) {
    const geo::Robot& b = w.world->robot(id);
    return b.linkPoses(w.world->initialConfiguration(id))[static_cast<std::size_t>(
        b.joints()[static_cast<std::size_t>(b.baseJoint())].child)];
  };
  const motion::Pose target = boxPose(w.boxA) * grasp.frameToObject.inverse();
  const Config q0 = Eigen::Map<const Eigen::VectorXd>(start.data(), static_cast<Eigen::Index>(start.size()));

  motion::RobotChecker self(w.world, robot);
  motion::BodyObstacle restingA(self.collisionChecker(), robot, w.boxA, boxPose(w.boxA));
  motion::BodyObstacle restingB(self.collisionChecker(), robot, w.boxB, boxPose(w.boxB));
  struct All final : motion::ValidityChecker {
    std::vector<motion::ValidityChecker*> parts;
    bool isValid(const Config& q) override {
      for (auto* p : parts)
        if (!p->isValid(q)) return false;
      return true;
    }
  } valid;
  valid.parts = {&self, &restingA, &restingB};
  motion::MotionValidator validator(space, valid, 0.01);

  Rng rng(1);
  std::optional<Config> pre;
  int runs = 0;
  for (; runs < 10 && !pre; ++runs) {
    const motion::IkResult ik = motion::solveIk(model, space, target, runs == 0 ? q0 : space.sample(rng));
    if (!ik.converged || !valid.isValid(ik.q)) continue;
    const Eigen::Vector3d back = target.linear() * grasp.approach->direction * grasp.approach->distance;
    const motion::StraightLine line = motion::followStraightLine(model, space, ik.q, back);
    if (!line.ok()) continue;
    bool free = true;
    for (std::size_t k = 1; k < line.waypoints.size() && free; ++k)
      free = valid.isValid(line.waypoints[k]) && validator.checkMotion(line.waypoints[k - 1], line.waypoints[k]);
    if (free) pre = line.waypoints.back();
  }
  ASSERT_TRUE(pre) << "no free grasp with a free approach in " << runs << " IK runs";
  EXPECT_TRUE(validator.checkMotion(q0, *pre)) << "the straight line from the tuck to the pre-grasp collides";
}

// The six pairs the world disables beyond pr2-world.yaml's: with them checked (a copy of the world
// without those lines), their meshes touch nowhere on a grid of the joints between them, while
// their hulls do. Each upper arm and its forearm: elbow flex over its range by forearm roll over a
// whole turn (the hulls overlap past about -1.8 rad of elbow flex; the tuck has -1.862). Each
// forearm and its two finger links: wrist flex over its range by wrist roll over a whole turn by
// the fingers closed, holding a box and open (the hulls overlap past about -1.77 rad of wrist flex
// with the fingers open; the tuck has -1.831).
TEST(Pr2TwoTablesWorld, TheDisabledArmPairsNeverTouchAsMeshes) {
  std::string text = testing::readFile(kWorld);
  ASSERT_FALSE(text.empty());
  const std::string urdf = std::string(ASYMOV_SOURCE_DIR) + "/examples/robots/pr2_description/urdf/pr2_simplified.urdf";
  text = std::regex_replace(text, std::regex("urdf: \\.\\./robots/pr2_description/urdf/pr2_simplified\\.urdf"),
                            "urdf: " + urdf);
  struct Pair {
    std::string a, b;
    std::vector<std::string> joints;  // the grid's joints, in its nesting order
  };
  std::vector<Pair> pairs;
  for (const std::string s : {"r", "l"}) {
    pairs.push_back({s + "_upper_arm_link", s + "_forearm_link", {s + "_elbow_flex_joint", s + "_forearm_roll_joint"}});
    for (const char* finger : {"_gripper_l_finger_link", "_gripper_r_finger_link"})
      pairs.push_back({s + "_forearm_link", s + finger,
                       {s + "_wrist_flex_joint", s + "_wrist_roll_joint", s + "_gripper_l_finger_joint"}});
  }
  for (const Pair& p : pairs) {
    const std::string line = "      - [" + p.a + ", " + p.b + "]\n";
    const auto at = text.find(line);
    ASSERT_NE(at, std::string::npos) << line;
    text.erase(at, line.size());
  }
  const testing::TempDir dir;
  const auto world = io::loadWorld(dir.write("world.yaml", text).string());
  const geo::RobotId pr2 = *world->findRobot("pr2");
  const geo::Robot& robot = world->robot(pr2);
  geo::CollisionChecker fine(world, geo::CollisionDetail::kFine), search(world, geo::CollisionDetail::kSearch);
  for (const Pair& p : pairs) {
    const int a = *robot.findLink(p.a), b = *robot.findLink(p.b);
    // Per joint: its variable and the values of the grid (a continuous joint: 12 over a turn).
    std::vector<std::pair<int, std::vector<double>>> axes;
    for (const std::string& joint : p.joints) {
      int index = -1;
      for (std::size_t i = 0; i < robot.variables().size(); ++i)
        if (robot.variables()[i].name == joint) index = static_cast<int>(i);
      ASSERT_GE(index, 0) << joint;
      const geo::Variable& v = robot.variables()[static_cast<std::size_t>(index)];
      std::vector<double> values;
      if (joint.find("finger") != std::string::npos)
        values = {0.0, 0.28, v.upper};
      else if (v.kind == geo::VariableKind::kWrappingAngle)
        for (int k = 0; k < 12; ++k) values.push_back(-std::numbers::pi + k * std::numbers::pi / 6);
      else
        for (int k = 0; k <= 24; ++k) values.push_back(v.lower + (v.upper - v.lower) * k / 24.0);
      axes.emplace_back(index, values);
    }
    std::vector<double> q = world->initialConfiguration(pr2);
    int meshTouches = 0, hullTouches = 0, configurations = 0;
    const auto touches = [&](geo::CollisionChecker& checker) {
      geo::CollisionReport report;
      checker.selfCollides(geo::ComposedRobot(pr2), q, &report);
      for (const geo::CollisionPair& pair : report.pairs)
        if ((pair.a.link == a && pair.b.link == b) || (pair.a.link == b && pair.b.link == a)) return true;
      return false;
    };
    std::vector<std::size_t> at(axes.size(), 0);
    while (true) {
      for (std::size_t k = 0; k < axes.size(); ++k) q[static_cast<std::size_t>(axes[k].first)] = axes[k].second[at[k]];
      ++configurations;
      meshTouches += touches(fine);
      hullTouches += touches(search);
      std::size_t k = 0;
      while (k < axes.size() && ++at[k] == axes[k].second.size()) at[k++] = 0;
      if (k == axes.size()) break;
    }
    EXPECT_EQ(meshTouches, 0) << p.a << " -- " << p.b << " of " << configurations;
    EXPECT_GT(hullTouches, 0) << p.a << " -- " << p.b << " of " << configurations;
  }
}

}  // namespace
}  // namespace asymov
