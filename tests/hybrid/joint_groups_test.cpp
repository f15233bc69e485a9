// Joint groups of compositions and a robot holding two objects (docs/links-format.md, "Joint
// groups of a composition" and "Holding several objects"), on a small robot built for it: a
// planar base with a lifting pad on each side. The base roams with both pads up; a pad goes
// down to a box with the base still (`reach`), and holds it up while the base moves (`carry`).
// The robot carries box-a on its right and box-b on its left at once.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "hybrid/planner.hpp"
#include "io/generate.hpp"
#include "io/links_loader.hpp"
#include "support/temp_dir.hpp"
#include "task/validator.hpp"

namespace asymov::hybrid {
namespace {

namespace fs = std::filesystem;

const char* const kWorld = R"(asymov_world: 1
name: two-pads
workspace: {min: [-4, -2, 0], max: [4, 2, 2]}
static:
  - name: floor
    collides: false
    shapes: [{box: {size: [8, 4, 0.02]}, pose: {xyz: [0, 0, -0.01]}}]
  - name: post
    shapes: [{box: {size: [0.3, 0.3, 1.5]}, pose: {xyz: [0, 0, 0.75]}}]
robots:
  - name: carrier
    links:
      - name: chassis
        shapes: [{box: {size: [0.6, 0.4, 0.3]}, pose: {xyz: [0, 0, 0.25]}}]
      - name: right-hand
        shapes: [{box: {size: [0.2, 0.2, 0.05]}, pose: {xyz: [0, 0, 0.025]}}]
      - name: left-hand
        shapes: [{box: {size: [0.2, 0.2, 0.05]}, pose: {xyz: [0, 0, 0.025]}}]
    joints:
      - {name: base, type: planar, parent: world, child: chassis}
      - {name: right-lift, type: prismatic, parent: chassis, child: right-hand, origin: {xyz: [0, -0.45, 0]},
         axis: [0, 0, 1], limits: [0.2, 1.0]}
      - {name: left-lift, type: prismatic, parent: chassis, child: left-hand, origin: {xyz: [0, 0.45, 0]},
         axis: [0, 0, 1], limits: [0.2, 1.0]}
    groups: {base: [base], right: [right-lift], left: [left-lift]}
    moves: base
    frames:
      - {name: right-pad, link: right-hand}
      - {name: left-pad, link: left-hand}
    initial: {base: [-2.5, 0, 0], right-lift: 0.9, left-lift: 0.9}
objects:
  - name: box-a
    shapes: [{box: {size: [0.2, 0.2, 0.2]}, pose: {xyz: [0, 0, 0.1]}}]
    pose: {xyz: [-1.5, -1.2, 0.001]}
    grasps:
      - {name: right, frame: right-pad, pose: {xyz: [0, 0, -0.201]}}
      - {name: left, frame: left-pad, pose: {xyz: [0, 0, -0.201]}}
    placements: [{on: floor, offset: {xyz: [0, 0, 0.001]}}]
  - name: box-b
    shapes: [{box: {size: [0.2, 0.2, 0.2]}, pose: {xyz: [0, 0, 0.1]}}]
    pose: {xyz: [-1.5, 1.2, 0.001]}
    grasps:
      - {name: right, frame: right-pad, pose: {xyz: [0, 0, -0.201]}}
      - {name: left, frame: left-pad, pose: {xyz: [0, 0, -0.201]}}
    placements: [{on: floor, offset: {xyz: [0, 0, 0.001]}}]
)";

const char* const kProblem = R"((define (problem two-pads)
  (:domain asymov-basic)
  (:objects
    carrier carrier-a carrier-ab - robot
    box-a box-b - obj
    carrier-start carrier-at-a carrier-a-put carrier-a-carry carrier-a-at-b carrier-ab-put carrier-ab-carry
    a-start a-goal b-start b-goal - position)
  (:init
    (compose carrier box-a carrier-a)
    (compose carrier-a box-b carrier-ab)
    (belongs-to carrier-start carrier transit)
    (belongs-to carrier-at-a carrier grasp-placement)
    (belongs-to carrier-a-put carrier-a grasp-placement)
    (belongs-to carrier-a-carry carrier-a transfer)
    (belongs-to carrier-a-at-b carrier-a grasp-placement)
    (belongs-to carrier-ab-put carrier-ab grasp-placement)
    (belongs-to carrier-ab-carry carrier-ab transfer)
    (belongs-to a-start box-a placement)
    (belongs-to a-goal box-a placement)
    (belongs-to b-start box-b placement)
    (belongs-to b-goal box-b placement)
    (is-specific-pos carrier-start init)
    (is-specific-pos a-start init)
    (is-specific-pos b-start init)
    (path carrier-start carrier-at-a)
    (path carrier-at-a carrier-start)
    (path carrier-a-carry carrier-a-at-b)
    (path carrier-a-at-b carrier-a-carry)
    (path carrier-a-carry carrier-a-put)
    (path carrier-a-put carrier-a-carry)
    (path carrier-a-at-b carrier-a-put)
    (path carrier-ab-carry carrier-ab-put)
    (path carrier-ab-put carrier-ab-carry)
    (connection carrier-at-a carrier-a-carry)
    (connection a-start carrier-a-carry)
    (connection carrier-a-put carrier-at-a)
    (connection carrier-a-put a-goal)
    (connection carrier-a-at-b carrier-ab-carry)
    (connection b-start carrier-ab-carry)
    (connection carrier-ab-put carrier-a-at-b)
    (connection carrier-ab-put b-goal)
    (on carrier carrier-start)
    (on box-a a-start)
    (on box-b b-start))
  (:goal (and (on box-a a-goal) (on box-b b-goal))))
)";

// The links file, with `compositions` replaced when given.
std::string linksText(const std::string& compositions = "") {
  const std::string standard = R"(compositions:
  - {name: carrier-a, robot: carrier, object: box-a, grasps: [right], reach: right, carry: {right-lift: 0.9}}
  - {name: carrier-ab, robot: carrier-a, object: box-b, reach: left, carry: {left-lift: 0.8}}
)";
  return std::string(R"(asymov_links: 1
world: world.yaml
domain: domain.pddl
problem: problem.pddl
)") + (compositions.empty() ? standard : compositions) +
         R"(positions:
  - {name: carrier-start, entity: carrier, road: transit, at: initial}
  - {name: carrier-at-a, entity: carrier, road: grasp-placement, at: {grasp-placement: box-a}}
  - {name: carrier-a-put, entity: carrier-a, road: grasp-placement, at: {grasp-placement: box-a}}
  - {name: carrier-a-carry, entity: carrier-a, road: transfer, at: any}
  - {name: carrier-a-at-b, entity: carrier-a, road: grasp-placement, at: {grasp-placement: box-b}}
  - {name: carrier-ab-put, entity: carrier-ab, road: grasp-placement, at: {grasp-placement: box-b}}
  - {name: carrier-ab-carry, entity: carrier-ab, road: transfer, at: any}
  - {name: a-start, entity: box-a, road: placement, at: initial}
  - {name: a-goal, entity: box-a, road: placement, at: {region: {min: [2.0, -1.4], max: [2.6, -1.0]}, on: floor}}
  - {name: b-start, entity: box-b, road: placement, at: initial}
  - {name: b-goal, entity: box-b, road: placement, at: {region: {min: [2.0, 1.0], max: [2.6, 1.4]}, on: floor}}
)";
}

fs::path writeProblem(const testing::TempDir& dir, const std::string& links) {
  dir.write("world.yaml", kWorld);
  dir.write("domain.pddl", io::basicDomainText());
  dir.write("problem.pddl", kProblem);
  return dir.write("problem.links.yaml", links);
}

std::vector<task::PlanStep> planSteps(const PlannerResult& r) {
  std::string text;
  for (const auto& line : r.plan) text += line + "\n";
  return task::parsePlan(text, "plan");
}

TEST(JointGroups, ACompositionOfACompositionHoldsBothLoadsWithItsGroupsAtTheirValues) {
  testing::TempDir dir;
  auto sp = HybridProblem::share(HybridProblem::load(writeProblem(dir, linksText())));
  const HybridProblem& p = *sp;
  const EntityInfo& ab = p.entity(p.entityNamed("carrier-ab"));
  EXPECT_EQ(ab.inner, p.entityNamed("carrier-a"));
  EXPECT_EQ(p.entity(p.entityNamed("carrier-a")).inner, p.entityNamed("carrier"));
  // box-b's grasps: not `right`, whose frame holds box-a already.
  ASSERT_EQ(ab.grasps.size(), 1u);
  EXPECT_EQ(p.world().grasps(ab.load)[static_cast<std::size_t>(ab.grasps[0])].name, "left");

  GeometricOptions go;
  GeometricModel model(sp, go);
  const std::vector<int> units = model.unitsOf(p.entityNamed("carrier-ab"));
  ASSERT_EQ(units.size(), 1u);
  const Unit& u = model.unit(units[0]);
  EXPECT_EQ(u.name, "carrier-ab/transfer/right+left");
  EXPECT_EQ(u.robot.attachments().size(), 2u);
  EXPECT_EQ(model.unit(u.inner).name, "carrier-a/transfer/right");
  // The transit roadmap holds both pads at their initial values, carrier-a its right pad at 0.9
  // (carry) and the left at 0.9 (initial), carrier-ab the left at 0.8 (carry).
  const geometry::Robot& robot = p.world().robot(u.robot.robot());
  const int right = robot.firstVariable(*robot.findJoint("right-lift"));
  const int left = robot.firstVariable(*robot.findJoint("left-lift"));
  auto heldValue = [&](const Unit& un, int v) {
    for (const auto& [k, value] : un.held)
      if (k == v) return value;
    return -1.0;
  };
  const Unit& transit = model.unit(model.transitUnit(0));
  EXPECT_DOUBLE_EQ(heldValue(transit, right), 0.9);
  EXPECT_DOUBLE_EQ(heldValue(transit, left), 0.9);
  EXPECT_DOUBLE_EQ(heldValue(model.unit(u.inner), left), 0.9);
  EXPECT_DOUBLE_EQ(heldValue(u, left), 0.8);
  EXPECT_DOUBLE_EQ(heldValue(u, right), 0.9);
  // The roadmap's own nodes keep the pads where they are held; the grasp nodes (box-b's start:
  // the left pad down on it) are approach nodes, joined to the roadmap only by the left pad's
  // way back up.
  for (int k = 0; k < 20; ++k) model.learn(model.roadmapLearning(units[0]).front());
  std::size_t roaming = 0, grasping = 0;
  for (std::size_t n = 0; n < u.roadmap->nodeCount(); ++n) {
    const motion::NodeId id(static_cast<std::int32_t>(n));
    const motion::Config& q = u.roadmap->config(id);
    EXPECT_DOUBLE_EQ(q[right], 0.9);
    if (u.roadmap->node(id).role == motion::NodeRole::kApproach) {
      ++grasping;
      EXPECT_LT(q[left], 0.8);
      continue;
    }
    ++roaming;
    EXPECT_DOUBLE_EQ(q[left], 0.8);
  }
  EXPECT_GE(roaming, 2u);  // an open room needs few guards
  EXPECT_GE(grasping, 1u);
}

TEST(JointGroups, TheRobotCarriesTwoBoxesAtOnceMovingOneGroupAtATime) {
  testing::TempDir dir;
  auto sp = HybridProblem::share(HybridProblem::load(writeProblem(dir, linksText())));
  const HybridProblem& p = *sp;
  PlannerOptions o;
  o.seed = 1;
  o.timeLimit = 60;
  PlannerResult r = HybridPlanner(sp, o).solve();
  ASSERT_EQ(r.status, PlannerResult::Status::kSolved) << (r.explanation.empty() ? "" : r.explanation[0]);
  auto v = task::validatePlan(*p.linked.domain, *p.linked.problem, planSteps(r));
  EXPECT_TRUE(v.valid) << v.reason;
  // Both boxes are held together at some point: box-b is taken by carrier-a.
  bool bothHeld = false;
  for (const auto& line : r.plan) bothHeld = bothHeld || line.rfind("(pick carrier-a box-b carrier-ab", 0) == 0;
  EXPECT_TRUE(bothHeld);
  ASSERT_TRUE(r.solution.has_value());
  const geometry::Robot& robot = p.world().robot(*p.world().findRobot("carrier"));
  const int right = robot.firstVariable(*robot.findJoint("right-lift"));
  const int left = robot.firstVariable(*robot.findJoint("left-lift"));
  const int base = robot.firstVariable(robot.baseJoint());
  // Along every motion, each segment moves the base or the pads, never both: the base roams
  // with the pads held, a pad reaches with the base still.
  int reaches = 0;
  for (const auto& step : r.solution->steps) {
    if (step.kind != ActionKind::kMotion) continue;
    for (std::size_t k = 1; k < step.path.size(); ++k) {
      const auto& a = step.path[k - 1];
      const auto& b = step.path[k];
      const bool baseMoves = std::abs(a[base] - b[base]) + std::abs(a[base + 1] - b[base + 1]) +
                                 std::abs(a[base + 2] - b[base + 2]) > 1e-9;
      const bool padsMove = std::abs(a[right] - b[right]) + std::abs(a[left] - b[left]) > 1e-9;
      EXPECT_FALSE(baseMoves && padsMove) << step.label << " segment " << k;
      reaches += padsMove;
    }
  }
  EXPECT_GE(reaches, 4);  // down and up for each take and each leave, at least
  // Both boxes end in their goal regions.
  for (const auto& ob : r.solution->final.objects) {
    EXPECT_FALSE(ob.held);
    const double y = ob.pose.translation().y();
    EXPECT_GE(ob.pose.translation().x(), 2.0 - 1e-6);
    EXPECT_LE(ob.pose.translation().x(), 2.6 + 1e-6);
    EXPECT_GE(std::abs(y), 1.0 - 1e-6);
  }
  PlannerResult again = HybridPlanner(sp, o).solve();
  EXPECT_EQ(again.plan, r.plan);
}

// Every error names the links file and the line of the composition.
void expectLinksError(const std::string& compositions, const std::string& what, int line) {
  testing::TempDir dir;
  const fs::path file = writeProblem(dir, linksText(compositions));
  try {
    (void)io::loadLinkedProblem(file);
    ADD_FAILURE() << "no error for: " << compositions;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
    EXPECT_NE(msg.find("problem.links.yaml:" + std::to_string(line) + ":"), std::string::npos) << msg;
  }
}

TEST(JointGroups, BadCompositionsAreErrorsWithTheirLine) {
  expectLinksError(R"(compositions:
  - {name: carrier-a, robot: carrier, object: box-a, grasps: [right], reach: arm}
  - {name: carrier-ab, robot: carrier-a, object: box-b}
)",
                   "robot 'carrier' has no joint group 'arm'", 6);
  expectLinksError(R"(compositions:
  - {name: carrier-a, robot: carrier, object: box-a, grasps: [right], reach: right, carry: {left-lift: 0.5}}
  - {name: carrier-ab, robot: carrier-a, object: box-b}
)",
                   "carry names 'left-lift', which is not a joint of group 'right'", 6);
  expectLinksError(R"(compositions:
  - {name: carrier-a, robot: carrier, object: box-a, grasps: [right], reach: right, carry: {right-lift: 1.5}}
  - {name: carrier-ab, robot: carrier-a, object: box-b}
)",
                   "carry value 1.5 of joint 'right-lift' is outside its limits", 6);
  expectLinksError(R"(compositions:
  - {name: carrier-a, robot: carrier, object: box-a, grasps: [right], carry: {right-lift: 0.5}}
  - {name: carrier-ab, robot: carrier-a, object: box-b}
)",
                   "`carry` goes with `reach`", 6);
  expectLinksError(R"(compositions:
  - {name: carrier-a, robot: carrier, object: box-a, grasps: [right]}
  - {name: carrier-ab, robot: carrier-a, object: box-b, grasps: [right]}
)",
                   "grasp 'right' uses the attachment frame 'right-pad', which holds a load of 'carrier-a' already", 7);
  expectLinksError(R"(compositions:
  - {name: carrier-a, robot: carrier-ab, object: box-a}
  - {name: carrier-ab, robot: carrier-a, object: box-b}
)",
                   "is built on itself", 6);
}

}  // namespace
}  // namespace asymov::hybrid
