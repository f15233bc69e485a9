// Our own instances in the TAMP benchmark's XML format (examples/tamp-benchmark/{hanoi4, clutter,
// non-monotonic}): each imports without a warning, with the objects, supports and grasps it was
// written with, into a world that loads with a collision-free initial state, and the world files
// beside them are what examples/tamp-benchmark/import.sh makes of them.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "geometry/collision.hpp"
#include "geometry/composed_robot.hpp"
#include "geometry/world.hpp"
#include "io/tamp_xml.hpp"
#include "io/world_loader.hpp"
#include "motion/grasp_sampler.hpp"
#include "motion/robot_adapter.hpp"
#include "support/run_program.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using asymov::io::TampDiagnostic;
using asymov::io::TampImport;
using asymov::io::TampImportOptions;
using asymov::testing::TempDir;

const std::string kSource = ASYMOV_SOURCE_DIR;
const fs::path kBench = kSource + "/examples/tamp-benchmark";
const fs::path kUrdf = kSource + "/examples/robots/pr2_description/urdf/pr2_simplified.urdf";
const fs::path kTemplate = kSource + "/examples/robots/pr2-world.yaml";

// As examples/tamp-benchmark/import.sh: the PR2 moves its right arm, with the torso for Hanoi.
TampImportOptions options(const std::string& moves = "right_arm") {
  TampImportOptions o;
  o.robotUrdf = kUrdf;
  o.robotTemplate = kTemplate;
  o.moves = moves;
  return o;
}

std::string all(const TampImport& in) {
  std::string out;
  for (const auto& d : in.diagnostics) out += d.str() + "\n";
  return out;
}

// What an instance must import as.
struct Expected {
  fs::path xml;  // below kBench
  fs::path dir;  // the folder of its world.yaml, below kBench
  std::size_t movable, statics, surfaces;
  std::size_t notes;                         // every diagnostic is a note (no warning)
  std::map<std::string, std::string> rests;  // object -> the body it starts on
  std::vector<std::string> meshBodies;       // rule 'mesh-model'
  std::string moves = "right_arm";           // --moves
};

void checkInstance(const Expected& e) {
  SCOPED_TRACE(e.xml.string());
  TempDir dir;
  asymov::io::TampCheck check;
  const TampImport in = asymov::io::importAndWriteTampXml(kBench / e.xml, dir.path(), options(e.moves), &check);
  for (const auto& d : in.diagnostics) EXPECT_EQ(d.kind, TampDiagnostic::Kind::kNote) << d.str();
  EXPECT_EQ(in.diagnostics.size(), e.notes) << all(in);
  EXPECT_TRUE(check.collisions.empty()) << check.collisions.front();

  auto world = asymov::io::loadWorld(dir.path() / "world.yaml");
  EXPECT_EQ(world->objectIds().size(), e.movable);
  EXPECT_EQ(world->staticBodies().size(), e.statics);
  EXPECT_EQ(world->surfaces().size(), e.surfaces);
  ASSERT_EQ(e.rests.size(), e.movable);
  for (const auto& [object, body] : e.rests) {
    const auto id = world->findRobot(object);
    ASSERT_TRUE(id) << object;
    // A side grasp family of 8 angles on each gripper, 12 cm above the object's base; one placement.
    ASSERT_EQ(world->grasps(*id).size(), 16u) << object;
    EXPECT_NEAR(world->grasps(*id)[0].frameToObject.translation().z(), -0.12, 1e-9) << object;
    EXPECT_EQ(world->placements(*id).size(), 1u) << object;
    // Its initial support: a movable object (initialSupport), else the static body of the surface.
    std::string on;
    for (const auto& [o, surface] : in.restsOn)
      if (o == object) on = surface.substr(0, surface.find('/'));
    EXPECT_EQ(on, body) << object;
    if (const auto under = world->initialSupport(*id))
      EXPECT_EQ(world->robot(*under).name(), body) << object;
    else
      EXPECT_FALSE(world->findRobot(body) && world->robot(*world->findRobot(body)).isObject()) << object;
  }

  // The committed world is the import's (meshes referenced, as import.sh writes it).
  TampImportOptions o = options(e.moves);
  o.copyMeshes = false;
  o.meshCollisionBodies = e.meshBodies;
  const TampImport bundled = asymov::io::importTampXml(kBench / e.xml, kBench / e.dir, o);
  EXPECT_EQ(bundled.worldYaml, asymov::testing::readFile(kBench / e.dir / "world.yaml"));
}

TEST(TampXmlInstances, Hanoi4) {
  // Notes: six single points (rule 'point'), the robot's URDF, the fixed base, --moves, rule 'mesh-model'.
  checkInstance({"hanoi4/hanoi_xml/hanoi4.xml",
                 "hanoi4",
                 4,
                 4,
                 7,
                 10,
                 {{"disc1", "disc2"}, {"disc2", "disc3"}, {"disc3", "disc4"}, {"disc4", "peg1"}},
                 {"disc1", "disc2", "disc3", "disc4", "peg1"},
                 "torso-right_arm"});
}

TEST(TampXmlInstances, Clutter) {
  std::map<std::string, std::string> rests{{"stick_blue1", "table1"}};
  for (int i = 1; i <= 14; ++i) rests["stick_red" + std::to_string(i)] = "table1";
  // Notes: the robot's URDF, the fixed base and --moves; nothing else.
  checkInstance({"clutter/clutter_xml/clutter.xml", "clutter", 15, 2, 2, 3, rests, {}});
}

TEST(TampXmlInstances, NonMonotonic) {
  std::map<std::string, std::string> rests;
  for (int i = 1; i <= 3; ++i) {
    const std::string n = std::to_string(i);
    rests["stick_green" + n] = "table";
    rests["stick_red" + n] = "target_red" + n;
    rests["stick_blue" + n] = "target_blue" + n;
  }
  // Notes: nine single-point targets (rule 'point'), the robot's URDF, the fixed base and --moves.
  checkInstance({"non-monotonic/nonmono_xml/nonmono.xml", "non-monotonic", 9, 14, 10, 12, rests, {}});
}

// The world of examples/tamp-benchmark/DIR with the PR2 moving `group` only (instead of what
// import.sh writes).
std::shared_ptr<const asymov::geometry::World> withGroup(const std::string& dir, const std::string& group) {
  static std::map<std::string, std::shared_ptr<const asymov::geometry::World>> loaded;  // loaded once
  auto& world = loaded[dir + " " + group];
  if (world) return world;
  std::string text = asymov::testing::readFile(kBench / dir / "world.yaml");
  const std::string moves = "    moves: ";
  const auto at = text.find(moves);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, text.find('\n', at) - at, moves + group);
  world = asymov::io::loadWorldFromString(text, dir + "/world.yaml", kBench / dir);
  return world;
}

// How many IK solutions of the PR2 holding `object` at `pose` (every grasp its moving arm can
// use, `tries` seeded restarts each; each group of `groups` in turn, the rest at its initial
// values) are free of itself, the static world and the objects at their initial poses or those
// of `moved` (but `object` and those in `absent`), checked as the search checks (convex hulls).
int freeHolds(const std::string& dir, const std::string& object, const Eigen::Isometry3d& pose,
              const std::set<std::string>& absent, int tries = 4,
              const std::vector<std::string>& groups = {"right_arm", "left_arm"},
              const std::map<std::string, Eigen::Isometry3d>& moved = {}) {
  namespace geo = asymov::geometry;
  int free = 0;
  for (const std::string& group : groups) {
    const auto world = withGroup(dir, group);
    const geo::RobotId pr2 = *world->findRobot("pr2"), held = *world->findRobot(object);
    auto space = asymov::motion::robotSpace(*world, geo::ComposedRobot(pr2));
    asymov::motion::GraspPlacementSampler sampler(world, pr2, held, space);
    geo::ObstacleSet others(*world);
    for (geo::RobotId id : world->objectIds())
      if (id != held && !absent.count(world->robot(id).name())) {
        const auto m = moved.find(world->robot(id).name());
        others.addObject(id, m != moved.end() ? m->second
                                               : world->robot(id).basePose(world->initialConfiguration(id)));
      }
    geo::CollisionChecker checker(world, geo::CollisionDetail::kSearch);
    for (int grasp : sampler.grasps()) {
      const geo::ComposedRobot holding = geo::ComposedRobot(pr2).withGrasp(*world, held, grasp);
      for (int k = 0; k < tries; ++k) {
        asymov::Rng rng(static_cast<std::uint64_t>(1000 * grasp + k + 1));
        const auto q = sampler.configFor(pose, grasp, rng);
        if (q && !checker.inCollision(holding, std::span<const double>(q->data(), static_cast<std::size_t>(q->size())),
                                      others))
          ++free;
      }
    }
  }
  return free;
}

Eigen::Isometry3d initialPose(const std::string& dir, const std::string& object) {
  const auto world = asymov::io::loadWorld(kBench / dir / "world.yaml");
  const auto id = *world->findRobot(object);
  return world->robot(id).basePose(world->initialConfiguration(id));
}

// The layouts do what they are for: the PR2 cannot hold the target where it stands while what is
// in front of it is there, and can once that is gone.
TEST(TampXmlInstances, WhatIsInTheWayIsInTheWay) {
  // non-monotonic: stick_green2 where it starts, behind stick_red2; where it must go, on
  // target_green2 behind stick_blue2 (10 cm behind target_blue2, at the same height).
  const Eigen::Isometry3d start = initialPose("non-monotonic", "stick_green2");
  Eigen::Isometry3d goal = initialPose("non-monotonic", "stick_blue2");
  goal.translation().x() += 0.1;
  EXPECT_EQ(freeHolds("non-monotonic", "stick_green2", start, {}), 0);
  EXPECT_GT(freeHolds("non-monotonic", "stick_green2", start, {"stick_red2"}), 0);
  EXPECT_EQ(freeHolds("non-monotonic", "stick_green2", goal, {}), 0);
  EXPECT_GT(freeHolds("non-monotonic", "stick_green2", goal, {"stick_blue2"}), 0);
  // clutter: the blue stick in the middle of the grid cannot be held while the red sticks are
  // there, and can without them. (Few IK solutions are free even then: at 57 cm from the robot
  // most put the elbow into the table; the front row alone gone is not enough for these seeds.)
  const Eigen::Isometry3d blue = initialPose("clutter", "stick_blue1");
  std::set<std::string> reds;
  for (int i = 1; i <= 14; ++i) reds.insert("stick_red" + std::to_string(i));
  EXPECT_EQ(freeHolds("clutter", "stick_blue1", blue, {}), 0);
  EXPECT_GT(freeHolds("clutter", "stick_blue1", blue, reds), 0);
}

// Why hanoi3 has no solution with this PR2 (examples/tamp-benchmark/README.md): the middle peg,
// 10 cm behind the two others and at the edge of the reach, is reached between them, and with a
// disc on each of them the gripper (its palm 10 cm wide, its half-open fingers 14 cm) does not
// pass between their stems (12 cm apart) at the height of a disc at the bottom of the middle peg.
// Every solution of the 3-disc tower holds such a step. Disc2 at the bottom of peg2 with disc3 on
// peg1 and disc1 on peg3 (the optimal order's second move): no free hold, either arm with the
// torso, any yaw; with peg3 empty, some.
TEST(TampXmlInstances, Hanoi3sMiddlePegIsOutOfReachBetweenTwoHeldPegs) {
  auto at = [](double x, double y, double yaw) {
    return Eigen::Isometry3d(Eigen::Translation3d(x, y, 0.1) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  };
  const std::vector<std::string> arms = {"torso-right_arm", "torso-left_arm"};
  const std::map<std::string, Eigen::Isometry3d> disc1OnPeg3 = {{"disc1", at(0.75, -0.075, 0)}};
  int between = 0, beside = 0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Isometry3d middle = at(0.85, 0, k * 3.14159265358979 / 16);  // the 8 grasps turn by pi/4
    between += freeHolds("hanoi3", "disc2", middle, {}, 5, arms, disc1OnPeg3);
    beside += freeHolds("hanoi3", "disc2", middle, {"disc1"}, 5, arms);
  }
  EXPECT_EQ(between, 0);
  EXPECT_GT(beside, 0);
}

// blocksworld C's block b, on the blue tray at the PR2's left: its left arm holds it from above
// without touching itself, which the convex hulls that the search checks refused for every IK
// solution before the PR2 template disabled the pairs whose hulls overlap where their meshes do
// not (the torso and an upper arm, an upper arm and its forearm, a forearm and its fingers).
TEST(TampXmlInstances, TheLeftArmHoldsBlockBFromAbove) {
  EXPECT_GT(freeHolds("blocksworld-C", "block_b", initialPose("blocksworld-C", "block_b"), {}), 0);
}

// The benchmark's published non-monotonic problem lists static targets and walls among the
// <attachments> of its static tables: a note (a static body stays where it is), not the warning
// that its pose rests on no support surface (rest is looked for on movable objects only).
TEST(TampXmlInstances, AStaticBodyListedAsAttachedIsANote) {
  TempDir dir;
  dir.write("p_meshes/slab.obj", "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\nv 0 0 0.1\n"
                                 "f 1 2 3\nf 1 3 4\nf 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n");
  dir.write("p_meshes/plate.obj", "v -0.03 -0.03 0\nv 0.03 -0.03 0\nv 0 0.03 0\nv 0 0 0.002\n"
                                  "f 1 2 3\nf 1 2 4\nf 2 3 4\nf 3 1 4\n");
  const fs::path file = dir.write("p_xml/p.xml",
                                  "<problem><objects>\n"
                                  "<obj><name>plate</name><geom>plate.obj</geom>\n"
                                  "<pose>1 0 0 0.2 0 1 0 0 0 0 1 0.1</pose><moveable>false</moveable></obj>\n"
                                  "<obj><name>box</name><geom>plate.obj</geom>\n"
                                  "<pose>1 0 0 -0.2 0 1 0 0 0 0 1 0.101</pose><moveable>true</moveable>\n"
                                  "<sop><template>1 0 0 0 1 0 0 0 1</template><axis>0 0 1</axis>"
                                  "<distance>0</distance></sop></obj>\n"
                                  "<obj><name>table</name><geom>slab.obj</geom>\n"
                                  "<pose>1 0 0 0 0 1 0 0 0 0 1 0</pose><moveable>false</moveable>\n"
                                  "<sssp><xmin>-0.4</xmin><xmax>0.4</xmax><ymin>-0.4</ymin><ymax>0.4</ymax>"
                                  "<zmin>0.1</zmin><zmax>0.1</zmax></sssp>\n"
                                  "<attachments>\n<name>plate</name>\n<name>box</name>\n</attachments></obj>\n"
                                  "</objects></problem>\n");
  const TampImport in = asymov::io::importTampXml(file, dir.path() / "out", options());
  const TampDiagnostic* plate = nullptr;
  for (const auto& d : in.diagnostics) {
    if (d.line == 11) plate = &d;
    EXPECT_NE(d.line, 12) << d.str();  // box: listed and resting on the table, nothing to say
  }
  ASSERT_NE(plate, nullptr) << all(in);
  EXPECT_EQ(plate->kind, TampDiagnostic::Kind::kNote);
  EXPECT_NE(plate->message.find("'plate' is static, it stays where it is"), std::string::npos) << plate->str();
}

}  // namespace
