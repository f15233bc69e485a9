#include "io/world_grasp_fingers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "geometry/collision.hpp"
#include "geometry/composed_robot.hpp"
#include "io/world_loader.hpp"

namespace asymov::io {
namespace {

// A hand on a vertical slide with a revolute wrist and two prismatic fingers; it moves the
// slide and the wrist (`moves: body`), the fingers are held open at 2 cm (world units:
// centimetres and degrees). The cube's grasp gets `fingers` from the caller.
std::string world(const std::string& fingers, const std::string& moves = "body") {
  return R"(asymov_world: 1
units: {length: cm, angle: deg}
workspace: {min: [-200, -200, 0], max: [200, 200, 200]}
robots:
  - name: hand
    links:
      - {name: slide, shapes: [{box: {size: [4, 4, 1]}}]}
      - {name: palm, shapes: [{box: {size: [4, 4, 1]}}]}
      - {name: left, shapes: [{box: {size: [1, 1, 3]}}]}
      - {name: right, shapes: [{box: {size: [1, 1, 3]}}]}
    joints:
      - {name: lift, type: prismatic, parent: world, child: slide, axis: [0, 0, 1], limits: [0, 150]}
      - {name: wrist, type: revolute, parent: slide, child: palm, limits: [-90, 90]}
      - {name: finger, type: prismatic, parent: palm, child: left, axis: [0, 1, 0], limits: [0, 2]}
      - {name: finger2, type: prismatic, parent: palm, child: right, axis: [0, -1, 0], limits: [0, 2]}
    groups: {body: [lift, wrist], all: [lift, wrist, finger]}
    moves: )" +
         moves + R"(
    frames: [{name: grip, link: palm, touch_links: [left, right]}]
    initial: {lift: 100, finger: 2}
objects:
  - name: cube
    shapes: [{box: {size: [2, 2, 2]}, pose: {xyz: [0, 0, 1]}}]
    pose: {xyz: [50, 0, 0]}
    grasps:
      - name: top
        frame: grip
        pose: {xyz: [0, 0, -2], rpy: [180, 0, 0]}
        fingers: )" +
         fingers + "\n";
}

TEST(GraspFingers, ValuesInMetresPerGraspAndFamilyMember) {
  auto w = loadWorldFromString(world("{finger: 1}"), "w.yaml");
  const auto grasps = w->grasps(*w->findRobot("cube"));
  ASSERT_EQ(grasps.size(), 1u);
  ASSERT_EQ(grasps[0].fingers.size(), 1u);
  EXPECT_EQ(grasps[0].fingers[0].first, "finger");
  EXPECT_DOUBLE_EQ(grasps[0].fingers[0].second, 0.01);  // 1 cm

  // Two fingers, in the file's order; every member of a family has them.
  std::string text = world("{finger2: 0.5, finger: 1.5}");
  text += "        family: {axis: [0, 0, 1], angles: 4}\n";
  w = loadWorldFromString(text, "w.yaml");
  const auto members = w->grasps(*w->findRobot("cube"));
  ASSERT_EQ(members.size(), 4u);
  for (const auto& g : members) {
    ASSERT_EQ(g.fingers.size(), 2u) << g.name;
    EXPECT_EQ(g.fingers[0].first, "finger2");
    EXPECT_DOUBLE_EQ(g.fingers[0].second, 0.005);
    EXPECT_EQ(g.fingers[1].first, "finger");
    EXPECT_DOUBLE_EQ(g.fingers[1].second, 0.015);
  }
}

TEST(GraspFingers, ErrorsNameTheFileAndLine) {
  // `where` is the text the error's line holds (the first line containing it from `fingers:`).
  auto expect = [](const std::string& text, const std::string& where, const std::string& what) {
    try {
      loadWorldFromString(text, "w.yaml");
      ADD_FAILURE() << "expected an error: " << what;
    } catch (const InputError& e) {
      const auto at = text.find(where, text.find("fingers:"));
      ASSERT_NE(at, std::string::npos) << where;
      EXPECT_EQ(e.where().file, "w.yaml");
      EXPECT_EQ(e.where().line, 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n')) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("w.yaml:"), std::string::npos) << e.what();
    }
  };
  expect(world("{thumb: 1}"), "fingers:", "robot 'hand', which can use this grasp, has no joint 'thumb'");
  expect(world("{wrist: 10}"), "fingers:", "joint 'wrist' is in the group 'body' that robot 'hand' moves");
  expect(world("{finger: 1}", "all"), "fingers:", "joint 'finger' is in the group 'all'");
  expect(world("{finger: 3}"), "fingers:", "the value 3 of 'finger' is outside its limits [0, 2]");
  expect(world("{finger: -0.5}"), "fingers:", "outside its limits");
  expect(world("{finger: 1, finger: 2}"), "fingers:", "duplicate key 'finger'");
  expect(world("[finger, 1]"), "fingers:", "expected a map from joint names to values");
  expect(world("{}"), "fingers:", "an empty map");
  expect(world("{finger: open}"), "fingers:", "finger");

  // Over several lines: the error is at the joint's own line.
  std::string text = world("\n          finger: 1\n          thumb: 1");
  expect(text, "thumb", "has no joint 'thumb'");
  text = world("\n          finger: 9");
  expect(text, "finger: 9", "outside its limits");
}

TEST(GraspFingers, MimicAndFixedJointsAreNotFingers) {
  // A robot from a URDF: the Panda, whose panda_finger_joint2 mimics panda_finger_joint1.
  const std::string text = R"(asymov_world: 1
workspace: {min: [-1.5, -1.5, 0], max: [1.5, 1.5, 1.5]}
robots:
  - name: panda
    urdf: )" + std::string(ASYMOV_SOURCE_DIR) +
                           R"(/examples/robots/franka_description/robots/panda_arm_hand.urdf
    package_path: [)" + std::string(ASYMOV_SOURCE_DIR) +
                           R"(/examples/robots]
    groups: {arm: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]}
    moves: arm
    frames: [{name: gripper, link: panda_hand, pose: {xyz: [0, 0, 0.1034]}}]
    initial: {panda_joint4: -2.356, panda_finger_joint1: 0.04}
objects:
  - name: block
    shapes: [{box: {size: [0.03, 0.03, 0.08]}, pose: {xyz: [0, 0, 0.04]}}]
    pose: {xyz: [0.5, 0, 0.3]}
    grasps:
      - {frame: gripper, pose: {xyz: [0, 0, 0.065]}, fingers: FINGERS}
)";
  auto with = [&](const std::string& fingers) {
    std::string t = text;
    t.replace(t.find("FINGERS"), 7, fingers);
    return t;
  };
  auto w = loadWorldFromString(with("{panda_finger_joint1: 0.015}"), "panda.yaml");
  EXPECT_DOUBLE_EQ(w->grasps(*w->findRobot("block"))[0].fingers.at(0).second, 0.015);
  for (const auto& [fingers, what] :
       {std::pair<std::string, std::string>{"{panda_finger_joint2: 0.015}",
                                            "mimics 'panda_finger_joint1' and follows it"},
        {"{panda_hand_joint: 0}", "is fixed; fingers are prismatic or revolute joints"}}) {
    try {
      loadWorldFromString(with(fingers), "panda.yaml");
      ADD_FAILURE() << "expected an error for " << fingers;
    } catch (const InputError& e) {
      const std::string t = with(fingers);
      EXPECT_EQ(e.where().line, 1 + std::count(t.begin(), t.begin() + static_cast<long>(t.find("fingers:")), '\n'))
          << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace asymov::io

namespace asymov::io {
namespace {

// The composed robot holds the fingers where its grasp says, in every collision check: a post
// that the closed left finger (1 cm) reaches and the open one (2 cm) does not is hit only by the
// hand holding the cube.
TEST(GraspFingers, TheComposedRobotChecksTheFingersClosed) {
  const std::string text = world("{finger: 1}") + R"(static:
  - name: post
    shapes: [{box: {size: [0.4, 0.4, 0.4]}, pose: {xyz: [0, 0.8, 98.8]}}]
)";
  auto w = loadWorldFromString(text, "w.yaml");
  const geometry::RobotId hand = *w->findRobot("hand"), cube = *w->findRobot("cube");
  const geometry::ComposedRobot alone(hand);
  const geometry::ComposedRobot holding = alone.withGrasp(*w, cube, 0);
  const geometry::Robot& r = w->robot(hand);
  const int finger = r.firstVariable(*r.findJoint("finger"));
  ASSERT_EQ(holding.attachments().size(), 1u);
  EXPECT_EQ(holding.attachments()[0].holderValues, (std::vector<std::pair<int, double>>{{finger, 0.01}}));
  const std::vector<double> q = w->initialConfiguration(hand);  // fingers open: 0.02
  std::vector<double> held;
  holding.holderConfiguration(q, held);
  EXPECT_DOUBLE_EQ(held[static_cast<std::size_t>(finger)], 0.01);
  geometry::CollisionChecker checker(w);
  EXPECT_FALSE(checker.collidesWithStatic(alone, q));
  EXPECT_TRUE(checker.collidesWithStatic(holding, q));
}

}  // namespace
}  // namespace asymov::io
