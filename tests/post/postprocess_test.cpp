#include "post/postprocess.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/rng.hpp"
#include "geometry/collision.hpp"
#include "io/world_loader.hpp"
#include "motion/config_space.hpp"
#include "motion/robot_adapter.hpp"
#include "solution_builder.hpp"

namespace asymov::post {
namespace {

namespace geo = asymov::geometry;
using hybrid::ActionKind;
using testing::Facts;
using testing::Q;
using testing::SolutionBuilder;
constexpr double kPi = std::numbers::pi;

std::shared_ptr<const geo::World> testWorld() {
  static auto world = io::loadWorld(std::string(ASYMOV_SOURCE_DIR) + "/tests/post/data/two-forklifts.yaml");
  return world;
}

// What every result must satisfy.
void expectSound(const Trajectories& t, std::size_t steps) {
  ASSERT_EQ(t.sequential.size(), steps);
  ASSERT_EQ(t.coordinated.size(), steps);
  EXPECT_LE(t.makespanCoordinated, t.makespanSequential + 1e-9);
  EXPECT_LE(t.pathLengthAfter, t.pathLengthBefore + 1e-9);
  EXPECT_TRUE(t.check.ok) << (t.check.collisions.empty() ? "" : t.check.collisions.front());
  EXPECT_GT(t.check.samples, 0u);
  EXPECT_EQ(t.check.configurations, t.check.samples * 2);  // two robots
  EXPECT_TRUE(t.notes.empty()) << t.notes.front();
}

const Track* trackOf(const Trajectories& t, geo::RobotId id) {
  for (const Track& track : t.tracks)
    if (track.thing == id) return &track;
  return nullptr;
}

Q interpolate(const Track& track, double time) {
  std::size_t b = 0;
  while (b < track.times.size() && track.times[b] <= time) ++b;
  if (b == 0) return track.configs.front();
  if (b == track.times.size()) return track.configs.back();
  const double f = (time - track.times[b - 1]) / (track.times[b] - track.times[b - 1]);
  Q q(track.configs[b].size());
  for (std::size_t k = 0; k < q.size(); ++k)
    q[k] = track.configs[b - 1][k] + f * (track.configs[b][k] - track.configs[b - 1][k]);
  return q;
}

bool overlap(const TimedStep& a, const TimedStep& b) { return a.start < b.end && b.start < a.end; }

// forklift-1 and forklift-2 drive along parallel lines far apart, with unrelated facts.
hybrid::Solution independentMotions() {
  SolutionBuilder b(testWorld());
  b.present("door", false);
  b.motion("forklift-1", {{-2, -3, 0, 0}}, {0}, {1}, {0});
  b.motion("forklift-2", {{2, 3, kPi, 0}}, {2}, {3}, {2});
  return b.done();
}

TEST(PostProcess, IndependentMotionsOverlapInTime) {
  const hybrid::Solution solution = independentMotions();
  const Trajectories t = postprocess(testWorld(), solution);
  expectSound(t, 2);
  // Each drives 4 m at 0.5 m/s: 8 s each, 16 s one after the other, 8 s together.
  EXPECT_NEAR(t.makespanSequential, 16.0, 1e-9);
  EXPECT_NEAR(t.sequential[1].start, 8.0, 1e-9);
  EXPECT_NEAR(t.makespanCoordinated, 8.0, 1e-9);
  EXPECT_LT(t.makespanCoordinated, t.makespanSequential);
  EXPECT_TRUE(overlap(t.coordinated[0], t.coordinated[1]));
  EXPECT_EQ(t.tracks.size(), 2u);  // both robots move; neither object does

  PostprocessOptions sequentialOnly;
  sequentialOnly.coordinate = false;
  const Trajectories s = postprocess(testWorld(), solution, sequentialOnly);
  EXPECT_NEAR(s.makespanCoordinated, 16.0, 1e-9);
  EXPECT_FALSE(overlap(s.coordinated[0], s.coordinated[1]));
}

// forklift-1 crosses the origin along y = 0 (A), forklift-2 along x = 0 (C), then forklift-1
// drives on far from x = 0 (B). Plan order A, C, B.
hybrid::Solution crossingMotions() {
  SolutionBuilder b(testWorld());
  b.present("door", false);
  b.place("forklift-1", {-4, 0, 0, 0}).place("forklift-2", {0, -3.5, kPi / 2, 0});
  b.motion("forklift-1", {{4, 0, 0, 0}}, {0}, {1}, {0});
  b.motion("forklift-2", {{0, 3.5, kPi / 2, 0}}, {2}, {3}, {2});
  b.motion("forklift-1", {{6, -3, 0, 0}}, {1}, {4}, {1});
  return b.done();
}

TEST(PostProcess, CrossingPathsAreNotOverlappedWhereTheyWouldCollide) {
  const hybrid::Solution solution = crossingMotions();
  const Trajectories t = postprocess(testWorld(), solution);
  expectSound(t, 3);
  const double a = 16.0, c = 14.0, b = std::sqrt(4.0 + 9.0) / 0.5;
  EXPECT_NEAR(t.makespanSequential, a + c + b, 1e-9);
  // C cannot start with A (they would meet near the origin): it starts once forklift-1 has
  // passed, before A ends (tried every 0.5 s); B follows A at once and overlaps C.
  EXPECT_GT(t.coordinated[1].start, 5.0);
  EXPECT_LT(t.coordinated[1].start, a);
  EXPECT_TRUE(overlap(t.coordinated[0], t.coordinated[1]));
  EXPECT_NEAR(t.coordinated[2].start, a, 1e-9);
  EXPECT_TRUE(overlap(t.coordinated[1], t.coordinated[2]));
  EXPECT_NEAR(t.makespanCoordinated, std::max(t.coordinated[1].start + c, a + b), 1e-9);
  EXPECT_LT(t.makespanCoordinated, a + c);

  // Trying only the ends of scheduled steps, C waits for the end of A.
  PostprocessOptions endsOnly;
  endsOnly.startStep = 0.0;
  const Trajectories e = postprocess(testWorld(), solution, endsOnly);
  expectSound(e, 3);
  EXPECT_NEAR(e.coordinated[1].start, a, 1e-9);
  EXPECT_NEAR(e.makespanCoordinated, a + c, 1e-9);

  // The schedule coordination refused, C with A from time 0, fails the fine check, naming both.
  Trajectories broken = t;
  broken.coordinated = {{0, 0.0, a}, {1, 0.0, c}, {2, a, a + b}};
  broken.tracks = makeTracks(*testWorld(), solution, broken.coordinated, t.check.timeStep);
  const FineCheck check = checkTrajectories(testWorld(), solution, broken, t.check.timeStep);
  EXPECT_FALSE(check.ok);
  ASSERT_FALSE(check.collisions.empty());
  EXPECT_LE(check.collisions.size(), 20u);
  const std::string& first = check.collisions.front();
  EXPECT_NE(first.find("robot vs robot"), std::string::npos) << first;
  EXPECT_NE(first.find("forklift-1"), std::string::npos) << first;
  EXPECT_NE(first.find("forklift-2"), std::string::npos) << first;
  EXPECT_EQ(first.rfind("t=", 0), 0u) << first;
  // They meet near the origin: forklift-1's tines reach x = -0.4 at 3.4 s, where forklift-2 is.
  const double when = std::stod(first.substr(2));
  EXPECT_GT(when, 2.0);
  EXPECT_LT(when, 10.0);
}

TEST(PostProcess, SymbolicOrderingIsRespected) {
  // forklift-1 presses a button (adds fact 10); forklift-2's motion needs it.
  auto build = [](bool needsButton) {
    SolutionBuilder b(testWorld());
    b.present("door", false);
    b.symbolic("(press-button forklift-1)", "forklift-1", {}, {10}, {});
    Facts pre{2};
    if (needsButton) pre.push_back(10);
    b.motion("forklift-2", {{2, 3, kPi, 0}}, pre, {3}, {2});
    // forklift-1's motion needs fact 5, which the last step deletes: that step waits for it.
    b.motion("forklift-1", {{-2, -3, 0, 0}}, {0, 5}, {1}, {0});
    b.symbolic("(close-gate)", "", {}, {}, {5});
    return b.done();
  };
  PostprocessOptions options;
  options.symbolicDuration = 2.0;
  const Trajectories t = postprocess(testWorld(), build(true), options);
  expectSound(t, 4);
  EXPECT_NEAR(t.coordinated[1].start, t.coordinated[0].end, 1e-9);  // after the button
  EXPECT_NEAR(t.coordinated[2].start, t.coordinated[0].end, 1e-9);  // same robot
  EXPECT_NEAR(t.coordinated[3].start, t.coordinated[2].end, 1e-9);  // deletes what step 2 needs
  EXPECT_TRUE(overlap(t.coordinated[1], t.coordinated[2]));

  // Without the precondition forklift-2 does not wait.
  const Trajectories free = postprocess(testWorld(), build(false), options);
  expectSound(free, 4);
  EXPECT_NEAR(free.coordinated[1].start, 0.0, 1e-9);
}

TEST(PostProcess, AMotionWaitsUntilADoorIsGone) {
  // The door stands 10 cm from forklift-2's tines; forklift-1 opens it (a symbolic step that
  // removes it as an obstacle) with no fact linking the two steps: only geometry orders them.
  SolutionBuilder b(testWorld());
  b.symbolic("(open-door forklift-1 door)", "forklift-1", {}, {20}, {}, "door");
  b.motion("forklift-2", {{2, 3, kPi, 0}}, {2}, {3}, {2});
  const hybrid::Solution solution = b.done();
  PostprocessOptions options;
  options.symbolicDuration = 3.0;
  const Trajectories t = postprocess(testWorld(), solution, options);
  expectSound(t, 2);
  EXPECT_NEAR(t.coordinated[1].start, 3.0, 1e-9);
  // The door is gone from the end of the step that opens it, to the end.
  ASSERT_EQ(t.absences.size(), 1u);
  EXPECT_EQ(t.absences[0].thing, *testWorld()->findRobot("door"));
  EXPECT_NEAR(t.absences[0].from, 3.0, 1e-9);
  EXPECT_EQ(t.absences[0].to, std::numeric_limits<double>::infinity());

  // forklift-2 closes the door again afterwards: no fact and no geometry orders the two door
  // steps, only the object they both change.
  SolutionBuilder c(testWorld());
  c.present("door", true);
  c.symbolic("(open-door forklift-1 door)", "forklift-1", {}, {20}, {}, "door");
  c.symbolic("(close-door forklift-2 door)", "forklift-2", {}, {21}, {}, "", "door");
  const Trajectories closed = postprocess(testWorld(), c.done(), options);
  expectSound(closed, 2);
  EXPECT_NEAR(closed.coordinated[1].start, 3.0, 1e-9);
  EXPECT_TRUE(closed.absences.empty());  // closed again the moment it is open: never gone
  // With a pause between them the door is gone for that pause.
  options.coordinate = false;
  SolutionBuilder d(testWorld());
  d.present("door", true);
  d.symbolic("(open-door forklift-1 door)", "forklift-1", {}, {20}, {}, "door");
  d.motion("forklift-2", {{2, 3, kPi, 0}}, {2}, {3}, {2});
  d.symbolic("(close-door forklift-2 door)", "forklift-2", {}, {21}, {}, "", "door");
  const Trajectories paused = postprocess(testWorld(), d.done(), options);
  ASSERT_EQ(paused.absences.size(), 1u);
  EXPECT_NEAR(paused.absences[0].from, paused.coordinated[0].end, 1e-9);
  EXPECT_NEAR(paused.absences[0].to, paused.coordinated[2].start, 1e-9);
  EXPECT_GT(paused.absences[0].to, paused.absences[0].from);
  options.coordinate = true;

  // Driving off at once goes through the door: the fine check says so.
  Trajectories broken = t;
  broken.coordinated = {{0, 0.0, 3.0}, {1, 0.0, 8.0}};
  broken.tracks = makeTracks(*testWorld(), solution, broken.coordinated, t.check.timeStep);
  const FineCheck check = checkTrajectories(testWorld(), solution, broken, t.check.timeStep);
  ASSERT_FALSE(check.ok);
  EXPECT_NE(check.collisions.front().find("door"), std::string::npos) << check.collisions.front();
  EXPECT_NE(check.collisions.front().find("forklift-2"), std::string::npos) << check.collisions.front();
}

// forklift-1 drives from (-4, 0) to (4, 0) around forklift-2 parked at the origin, by a zigzag.
hybrid::Solution detour() {
  SolutionBuilder b(testWorld());
  b.present("door", false);
  b.place("forklift-1", {-4, 0, 0, 0}).place("forklift-2", {0, 0, kPi / 2, 0});
  b.motion("forklift-1", {{-3, -1.5, 0, 0.5},
                          {-2.5, -2.0, 0.3, 0},
                          {-1.5, -3.5, 0, 0.2},
                          {-0.5, -2.8, -0.2, 0},
                          {0.5, -3.6, 0, 0.4},
                          {1.5, -2.9, 0.2, 0},
                          {3, -1.5, 0, 0},
                          {4, 0, 0, 0}});
  return b.done();
}

TEST(PostProcess, ShortcutNeverLengthensKeepsEndpointsAndAvoidsTheOtherRobots) {
  const hybrid::Solution solution = detour();
  const auto world = testWorld();
  const geo::ComposedRobot f1(*world->findRobot("forklift-1"));
  const auto space = motion::robotSpace(*world, f1);
  geo::CollisionChecker checker(world);
  geo::ObstacleSet others(*world);
  others.add(geo::ComposedRobot(*world->findRobot("forklift-2")), solution.steps[0].before.robots[1].config);
  // The straight way collides with forklift-2: a shortcut that ignored it would take it.
  EXPECT_TRUE(checker.collidesWithObstacles(f1, Q{0, 0, 0, 0}, others));

  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    PostprocessOptions options;
    options.seed = seed;
    const Trajectories t = postprocess(world, solution, options);
    expectSound(t, 1);
    const auto& before = solution.steps[0].path;
    const auto& after = t.paths[0];
    EXPECT_LT(t.pathLengthAfter, t.pathLengthBefore - 0.5) << "seed " << seed;
    ASSERT_GE(after.size(), 2u);
    EXPECT_EQ(after.front(), before.front());
    EXPECT_EQ(after.back(), before.back());
    // Densely, the shortcut path is free of forklift-2 and of the pillar.
    motion::Path path;
    for (const Q& q : after) path.append(Eigen::Map<const Eigen::VectorXd>(q.data(), 4));
    const motion::Path dense = path.densified(*space, 0.005);
    for (const motion::Config& q : dense.waypoints()) {
      const std::span<const double> v(q.data(), 4);
      EXPECT_FALSE(checker.collidesWithObstacles(f1, v, others)) << space->format(q);
      EXPECT_FALSE(checker.inCollision(f1, v)) << space->format(q);
    }
    // The sequential makespan follows the shortened length.
    EXPECT_NEAR(t.makespanSequential, t.pathLengthAfter / 0.5, 1e-9);
  }

  PostprocessOptions none;
  none.shortcut = false;
  const Trajectories t = postprocess(world, solution, none);
  EXPECT_EQ(t.paths[0], solution.steps[0].path);
  EXPECT_DOUBLE_EQ(t.pathLengthAfter, t.pathLengthBefore);
}

TEST(PostProcess, SameSeedSameResult) {
  hybrid::Solution solution = detour();
  PostprocessOptions options;
  options.seed = 42;
  const Trajectories a = postprocess(testWorld(), solution, options);
  const Trajectories b = postprocess(testWorld(), solution, options);
  EXPECT_EQ(a.paths, b.paths);
  EXPECT_EQ(a.makespanCoordinated, b.makespanCoordinated);
  ASSERT_EQ(a.tracks.size(), b.tracks.size());
  for (std::size_t i = 0; i < a.tracks.size(); ++i) {
    EXPECT_EQ(a.tracks[i].times, b.tracks[i].times);
    EXPECT_EQ(a.tracks[i].configs, b.tracks[i].configs);
  }
  // Another seed draws other shortcuts (the zigzag leaves room for many).
  options.seed = 43;
  const Trajectories c = postprocess(testWorld(), solution, options);
  EXPECT_NE(a.paths, c.paths);
}

// forklift-1 takes the box where it stands, carries it while turning a quarter, puts it down and
// backs off with its forks lowered.
hybrid::Solution carryTheBox() {
  SolutionBuilder b(testWorld());
  b.present("door", false);
  // The box's frame is 1.35 m ahead of the base; lift 0.02 puts the tines' top at its bottom.
  b.place("forklift-1", {-3.35, -5, 0, 0.02});
  b.compose("forklift-1", "box");
  b.motion("forklift-1", {{-3.35, -5, 0, 0.3}, {0, 0, kPi / 2, 0.3}, {0, 1, kPi / 2, 0.02}});
  b.decompose("forklift-1");
  b.motion("forklift-1", {{0, 1, kPi / 2, 0}, {0, -1, kPi / 2, 0}});
  // Meanwhile forklift-2 drives on its own.
  b.motion("forklift-2", {{3, 3, kPi, 0}}, {2}, {3}, {2});
  return b.done();
}

TEST(PostProcess, CarriedObjectTrackFollowsTheForks) {
  const auto world = testWorld();
  const hybrid::Solution solution = carryTheBox();
  const Trajectories t = postprocess(world, solution);
  // The fine check passes: forks touching the pallet at the grasp count as the grasp, not a collision.
  expectSound(t, 5);
  EXPECT_LT(t.makespanCoordinated, t.makespanSequential);  // forklift-2 does not wait

  const geo::RobotId f1 = *world->findRobot("forklift-1"), boxId = *world->findRobot("box");
  const Track* robotTrack = trackOf(t, f1);
  const Track* boxTrack = trackOf(t, boxId);
  ASSERT_TRUE(robotTrack);
  ASSERT_TRUE(boxTrack);
  EXPECT_FALSE(trackOf(t, *world->findRobot("door")));  // it never moves
  const geo::Robot& robot = world->robot(f1);
  const geo::Robot& box = world->robot(boxId);
  const int fork = *robot.findFrame("fork");
  const Eigen::Isometry3d grasp = world->grasps(boxId)[0].frameToObject;
  const TimedStep& carry = t.coordinated[1];
  ASSERT_GT(carry.end - carry.start, 5.0);
  double worst = 0.0;
  for (double time = carry.start; time <= carry.end; time += 0.013) {
    const Eigen::Isometry3d expected = robot.framePose(fork, interpolate(*robotTrack, time)) * grasp;
    const Eigen::Isometry3d actual = box.linkPoses(interpolate(*boxTrack, time)).front();
    worst = std::max(worst, (expected.translation() - actual.translation()).norm());
    EXPECT_TRUE(expected.linear().isApprox(actual.linear(), 0.02)) << time;
  }
  EXPECT_LT(worst, 0.01);  // within the resolution
  EXPECT_GT(worst, 0.0);   // (the object track is interpolated, not read off the robot's)
  // Before: where it rested; after: where it was put down.
  const Eigen::Isometry3d start = box.linkPoses(interpolate(*boxTrack, 0.0)).front();
  EXPECT_TRUE(start.isApprox(solution.steps[0].objectPose, 1e-9));
  const Eigen::Isometry3d end = box.linkPoses(boxTrack->configs.back()).front();
  EXPECT_TRUE(end.isApprox(solution.steps[2].objectPose, 1e-9));
  EXPECT_NEAR(end.translation().y(), 1 + 1.35, 1e-9);
}

TEST(PostProcess, StepsOnTheSameObjectAreOrdered) {
  // forklift-1 puts the box down; forklift-2 then comes and takes it.
  SolutionBuilder b(testWorld());
  b.present("door", false);
  b.place("forklift-1", {-3.35, -5, 0, 0.02}).place("forklift-2", {4, -5, kPi, 0.0});
  b.compose("forklift-1", "box");
  b.motion("forklift-1", {{-3.35, -5, 0, 0.3}, {-1, -5, 0, 0.3}, {-1, -5, 0, 0.02}});
  b.decompose("forklift-1");
  b.motion("forklift-1", {{-1, -5, 0, 0}, {-4, -5, 0, 0}});
  // The box's frame is now at (0.35, -5); forklift-2 faces it from the other side.
  b.motion("forklift-2", {{1.7, -5, kPi, 0}, {1.7, -5, kPi, 0.02}});
  b.compose("forklift-2", "box", 1);
  const hybrid::Solution solution = b.done();
  const Trajectories t = postprocess(testWorld(), solution);
  expectSound(t, 6);
  EXPECT_GE(t.coordinated[5].start, t.coordinated[2].end - 1e-9);  // takes it after it is put down
  // forklift-2's approach ends where its forks slide under the box: it overlaps forklift-1's work
  // only as far as geometry allows, and the coordinated plan is still shorter.
  EXPECT_LT(t.makespanCoordinated, t.makespanSequential);
}

TEST(PostProcess, OnlyTheForksMayTouchALoadTheyApproach) {
  // forklift-1 slides its tines under the box and stops at the grasp: fine. Driving 0.3 m further
  // pushes its mast into the crate: still near the grasp, but the mast is not the forks.
  auto approach = [](double x) {
    SolutionBuilder b(testWorld());
    b.present("door", false);
    b.place("forklift-1", {-5.5, -5, 0, 0});
    b.motion("forklift-1", {{x, -5, 0, 0}});
    return b.done();
  };
  const Trajectories stops = postprocess(testWorld(), approach(-3.35));
  expectSound(stops, 1);
  const Trajectories pushes = postprocess(testWorld(), approach(-3.05));
  EXPECT_FALSE(pushes.check.ok);
  ASSERT_FALSE(pushes.check.collisions.empty());
  for (const std::string& c : pushes.check.collisions) {
    EXPECT_NE(c.find("box"), std::string::npos) << c;
    EXPECT_EQ(c.find("forks"), std::string::npos) << c;  // the tines under it are allowed
  }
  EXPECT_NE(pushes.check.collisions.front().find("forklift-1/mast"), std::string::npos)
      << pushes.check.collisions.front();
}

// The fine check takes the contact rule from the world, grasp by grasp: the tines pressing on the
// crate's bottom are allowed by the approach of grasp `on-forks` (the one forklift-1, facing +x,
// takes), not by that of `on-forks-turned`; without the first, the same trajectory collides.
TEST(PostProcess, TheFineCheckAppliesEachGraspsApproach) {
  std::ifstream in(std::string(ASYMOV_SOURCE_DIR) + "/tests/post/data/two-forklifts.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto variant = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) t.replace(at, from.size(), to);
    return io::loadWorldFromString(t, "variant.yaml");
  };
  auto slideIn = [](std::shared_ptr<const geo::World> world) {
    SolutionBuilder b(world);
    b.present("door", false);
    b.place("forklift-1", {-5.5, -5, 0, 0});
    b.motion("forklift-1", {{-3.35, -5, 0, 0}, {-3.35, -5, 0, 0.03}});  // the tines 1 cm into the crate's bottom
    const hybrid::Solution solution = b.done();
    return postprocess(world, solution);
  };
  const std::string first = "        pose: {xyz: [0, 0, -0.17]}\n        approach: {";
  ASSERT_NE(text.find(first), std::string::npos);
  EXPECT_TRUE(slideIn(testWorld()).check.ok);
  // Without the approach of `on-forks` (the turned grasp keeps its own): the forks touch the box.
  const auto without = variant(first, "        pose: {xyz: [0, 0, -0.17]}\n        # {");
  ASSERT_FALSE(without->grasps(*without->findRobot("box"))[0].approach.has_value());
  ASSERT_TRUE(without->grasps(*without->findRobot("box"))[1].approach.has_value());
  const Trajectories touching = slideIn(without);
  EXPECT_FALSE(touching.check.ok);
  ASSERT_FALSE(touching.check.collisions.empty());
  EXPECT_NE(touching.check.collisions.front().find("forklift-1/forks"), std::string::npos)
      << touching.check.collisions.front();
  // With it, but only the mast allowed to touch: the forks may not.
  const auto mast = variant("touch_links: [forks]", "touch_links: [mast]");
  EXPECT_FALSE(slideIn(mast).check.ok);
}

std::shared_ptr<const geo::World> forkliftExample() {
  static auto world = io::loadWorld(std::string(ASYMOV_SOURCE_DIR) + "/examples/forklifts/world.yaml");
  return world;
}

// examples/forklifts: forklift-2 has put the flat-box on the window sill (README, "The hand-over
// through the window"); it lets go, lowers its forks and backs off; forklift-1 slides its forks
// under the box from the other room, takes it, lifts it off the sill, backs off and puts it
// down on the floor. Their forks meet under the box if they overlap in time too much.
hybrid::Solution handOverThroughTheWindow() {
  SolutionBuilder b(forkliftExample());
  b.place("forklift-2", {1.6, -1.75, kPi, 0.901}).holding("forklift-2", "flat-box", 1);
  b.place("forklift-1", {-4, -1.75, 0, 0.86});
  b.decompose("forklift-2");
  b.symbolic("(report forklift-2)", "forklift-2");  // forklift-2 stays a while (4 s)
  b.motion("forklift-2", {{1.6, -1.75, kPi, 0.86}, {4, -1.75, kPi, 0.86}});
  b.motion("forklift-1", {{-1.6, -1.75, 0, 0.86}, {-1.6, -1.75, 0, 0.901}});
  b.compose("forklift-1", "flat-box", 0);
  b.motion("forklift-1", {{-1.6, -1.75, 0, 0.95}, {-4, -1.75, 0, 0.95}, {-4, -1.75, 0, 0}});
  b.decompose("forklift-1");
  return b.done();
}

TEST(PostProcess, HandOverThroughTheWindowOfTheForkliftExample) {
  const auto world = forkliftExample();
  const hybrid::Solution solution = handOverThroughTheWindow();
  // The box rests on the sill, 1 mm above it, where both forklifts' grasps hold it.
  EXPECT_NEAR(solution.steps[0].objectPose.translation().z(), 0.901, 1e-9);
  EXPECT_NEAR(solution.steps[0].objectPose.translation().x(), 0.0, 1e-9);

  PostprocessOptions options;
  options.symbolicDuration = 4.0;
  const Trajectories t = postprocess(world, solution, options);
  expectSound(t, 7);
  EXPECT_LT(t.makespanCoordinated, t.makespanSequential);
  // forklift-1 drives in while forklift-2 backs off (not from time 0: its tines would meet
  // forklift-2's, which span x -0.35 .. 0.85 under the box until forklift-2 leaves at 5 s).
  const TimedStep& leave = t.coordinated[2];
  const TimedStep& approach = t.coordinated[3];
  EXPECT_NEAR(leave.start, 5.0, 1e-9);
  EXPECT_GT(approach.start, 0.0);
  EXPECT_LT(approach.start, leave.end);
  EXPECT_GE(t.coordinated[4].start, t.coordinated[0].end);  // the same box: after it is let go
  const Track* f2 = trackOf(t, *world->findRobot("forklift-2"));
  const Track* f1 = trackOf(t, *world->findRobot("forklift-1"));
  ASSERT_TRUE(f1 && f2);
  const double arrival = approach.end;
  // When forklift-1 arrives (tine tips at x = -1.6 + 1.95), forklift-2's tips are beyond them.
  EXPECT_NEAR(interpolate(*f1, arrival)[0], -1.6, 1e-9);
  EXPECT_GT(interpolate(*f2, arrival)[0] - 1.95, -1.6 + 1.95);
}

TEST(PostProcess, ALongPlanOfTwoRobotsInterleaved) {
  // Twenty moves, alternating between forklift-1 (x in [-6, -2]) and forklift-2 (x in [2.5, 6]),
  // each robot's moves chained by facts; then forklift-1 leaves to the north and forklift-2
  // crosses the whole hall through where forklift-1 was.
  SolutionBuilder b(testWorld());
  b.present("door", false);
  b.place("forklift-1", {-6, -4, 0, 0}).place("forklift-2", {6, 2, kPi, 0});
  Rng rng(5);
  for (std::uint32_t k = 0; k < 10; ++k) {
    b.motion("forklift-1", {{rng.uniform(-6, -2), rng.uniform(-4, 2), 0, rng.uniform(0, 0.5)}}, {2 * k}, {2 * k + 2},
             {2 * k});
    b.motion("forklift-2", {{rng.uniform(2.5, 6), rng.uniform(-4, 2), kPi, 0}}, {2 * k + 1}, {2 * k + 3}, {2 * k + 1});
  }
  b.motion("forklift-1", {{-4, 3.5, 0, 0}});
  b.motion("forklift-2", {{6, -1, kPi, 0}, {-7.5, -1, kPi, 0}});
  const hybrid::Solution solution = b.done();
  const Trajectories t = postprocess(testWorld(), solution);
  expectSound(t, 22);
  // The twenty moves run two at a time; the crossing waits until forklift-1 is out of its way.
  EXPECT_LT(t.makespanCoordinated, 0.8 * t.makespanSequential);
  EXPECT_LT(t.coordinated[21].start, t.coordinated[20].end);
}

void expectSameTrajectories(const Trajectories& a, const Trajectories& b) {
  auto same = [](const std::vector<TimedStep>& x, const std::vector<TimedStep>& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i].step != y[i].step || x[i].start != y[i].start || x[i].end != y[i].end) return false;
    return true;
  };
  EXPECT_TRUE(same(a.sequential, b.sequential));
  EXPECT_TRUE(same(a.coordinated, b.coordinated));
  EXPECT_EQ(a.makespanSequential, b.makespanSequential);
  EXPECT_EQ(a.makespanCoordinated, b.makespanCoordinated);
  EXPECT_EQ(a.paths, b.paths);
  ASSERT_EQ(a.tracks.size(), b.tracks.size());
  for (std::size_t i = 0; i < a.tracks.size(); ++i) {
    EXPECT_EQ(a.tracks[i].thing, b.tracks[i].thing);
    EXPECT_EQ(a.tracks[i].times, b.tracks[i].times);
    EXPECT_EQ(a.tracks[i].configs, b.tracks[i].configs);
  }
  EXPECT_EQ(a.check.timeStep, b.check.timeStep);
  EXPECT_EQ(a.check.samples, b.check.samples);
  EXPECT_EQ(a.check.collisions, b.check.collisions);
  EXPECT_EQ(a.notes, b.notes);
}

TEST(PostProcess, WithoutLimitsNothingChanges) {
  PostprocessOptions options;
  options.symbolicDuration = 4.0;
  PostprocessOptions none = options;
  int asked = 0;
  none.limits = [&](geo::RobotId) -> std::optional<VariableLimits> {
    ++asked;
    return std::nullopt;
  };
  const hybrid::Solution handOver = handOverThroughTheWindow();
  expectSameTrajectories(postprocess(forkliftExample(), handOver, options),
                         postprocess(forkliftExample(), handOver, none));
  EXPECT_EQ(asked, 2);  // once per robot that moves
  const hybrid::Solution carry = carryTheBox();
  expectSameTrajectories(postprocess(testWorld(), carry, options), postprocess(testWorld(), carry, none));
}

// The largest ratio of a finite difference of `track` over [from, to] to its limit (first
// differences to the velocity limits, second divided differences to the acceleration limits);
// keyframes repeated at the same time are taken once.
std::pair<double, double> limitRatios(const Track& track, double from, double to, const VariableLimits& limits) {
  std::vector<double> times;
  std::vector<Q> configs;
  for (std::size_t k = 0; k < track.times.size(); ++k) {
    if (track.times[k] < from || track.times[k] > to) continue;
    if (!times.empty() && track.times[k] == times.back()) continue;
    times.push_back(track.times[k]);
    configs.push_back(track.configs[k]);
  }
  double velocity = 0.0, acceleration = 0.0;
  auto v = [&](std::size_t k, std::size_t i) {
    return (configs[k + 1][i] - configs[k][i]) / (times[k + 1] - times[k]);
  };
  for (std::size_t k = 0; k + 1 < times.size(); ++k)
    for (std::size_t i = 0; i < limits.velocity.size(); ++i) {
      velocity = std::max(velocity, std::abs(v(k, i)) / limits.velocity[i]);
      if (k + 2 < times.size())
        acceleration = std::max(
            acceleration, std::abs(2.0 * (v(k + 1, i) - v(k, i)) / (times[k + 2] - times[k])) / limits.acceleration[i]);
    }
  return {velocity, acceleration};
}

TEST(PostProcess, ARobotWithLimitsMovesAsItsTimeParameterisationSays) {
  const auto world = testWorld();
  const hybrid::Solution solution = carryTheBox();
  const geo::RobotId f1 = *world->findRobot("forklift-1");
  const geo::Robot& robot = world->robot(f1);
  const VariableLimits limits =
      variableLimits(robot, {{"base", {0.4, 0.5}}, {"base.yaw", {0.3, 0.6}}, {"lift", {0.1, 0.2}}});
  PostprocessOptions options;
  options.limits = [&](geo::RobotId id) -> std::optional<VariableLimits> {
    if (id == f1) return limits;
    return std::nullopt;
  };
  const Trajectories t = postprocess(world, solution, options);
  expectSound(t, 5);
  const Trajectories plain = postprocess(world, solution);
  EXPECT_EQ(t.paths, plain.paths);  // the same shortcuts
  const Track* track = trackOf(t, f1);
  ASSERT_TRUE(track);
  for (std::size_t i : {1u, 3u}) {  // forklift-1's motions
    SCOPED_TRACE(i);
    const TimedStep& step = t.coordinated[i];
    const TimedPath timed = timeParameterize(robot.variables(), t.paths[i], limits);
    EXPECT_NEAR(step.end - step.start, timed.duration(), 1e-9);
    const auto [velocity, acceleration] = limitRatios(*track, step.start, step.end, limits);
    EXPECT_LE(velocity, 1.0 + 1e-6);
    EXPECT_LE(acceleration, 1.0 + 1e-6);
    EXPECT_GT(velocity, 0.9);  // it goes as fast as it may
    // Every waypoint is on the track, at the time the parameterisation says.
    for (std::size_t k = 0; k < t.paths[i].size(); ++k) {
      const Q q = interpolate(*track, step.start + timed.times[timed.waypoints[k]]);
      for (std::size_t v = 0; v < q.size(); ++v)
        EXPECT_NEAR(motion::wrapAngle(q[v] - t.paths[i][k][v]), 0.0, 1e-9) << k << " " << v;
    }
  }
  // forklift-2 has no limits: its motion lasts as long as before.
  EXPECT_DOUBLE_EQ(t.coordinated[4].end - t.coordinated[4].start,
                   plain.coordinated[4].end - plain.coordinated[4].start);
  // The fine check splits each keyframe interval of forklift-1's track as its displacement
  // needs (points moving at most `resolution` between two samples): at least as many samples
  // as the robot alone needs by its displacement factors (its loads only add to them).
  const std::vector<double> factors = motion::displacementFactors(*world, geo::ComposedRobot(f1));
  const Track* f1Track = nullptr;
  for (const Track& track : t.tracks)
    if (track.thing == f1) f1Track = &track;
  ASSERT_NE(f1Track, nullptr);
  double needed = 0.0;
  for (std::size_t k = 1; k < f1Track->times.size(); ++k) {
    double moved = 0.0;
    for (std::size_t v = 0; v < factors.size(); ++v)
      moved += factors[v] * std::abs(f1Track->configs[k][v] - f1Track->configs[k - 1][v]);
    needed += std::ceil(moved / options.resolution);
  }
  EXPECT_GT(needed, 100.0);
  EXPECT_GE(static_cast<double>(t.check.samples), needed);
  EXPECT_GT(t.check.resolution, 0.0);
}

TEST(PostProcess, LimitsThatBoundNothingAreAnError) {
  PostprocessOptions options;
  options.limits = [](geo::RobotId) -> std::optional<VariableLimits> {
    return VariableLimits{{0, 0, 0, 1.0}, {0, 0, 0, 1.0}};  // the lift only
  };
  try {
    postprocess(testWorld(), independentMotions(), options);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("step 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'base.x'"), std::string::npos) << e.what();
  }
}

// A gantry hand (x, then a lift down) with two fingers that the search keeps open at 3 cm
// (`moves: gantry`), above a table with a 2 cm block; the grasp closes them to 0.9 cm, 1 mm into
// the block's sides (a firm grip). `touch` is the attachment frame's touch links.
std::shared_ptr<const geo::World> gripperWorld(const std::string& touch = "[left, right]") {
  const std::string text = R"(asymov_world: 1
workspace: {min: [-2, -2, 0], max: [2, 2, 2]}
static:
  - name: table
    shapes: [{box: {size: [2, 0.5, 0.04]}, pose: {xyz: [0, 0, 0.28]}}]
robots:
  - name: hand
    links:
      - {name: carriage}
      - {name: palm, shapes: [{box: {size: [0.04, 0.1, 0.02]}, pose: {xyz: [0, 0, 0.01]}}]}
      - {name: left, shapes: [{box: {size: [0.01, 0.01, 0.05]}, pose: {xyz: [0, 0.005, -0.025]}}]}
      - {name: right, shapes: [{box: {size: [0.01, 0.01, 0.05]}, pose: {xyz: [0, -0.005, -0.025]}}]}
    joints:
      - {name: x, type: prismatic, parent: world, child: carriage, origin: {xyz: [0, 0, 1]}, axis: [1, 0, 0], limits: [-1, 1]}
      - {name: lift, type: prismatic, parent: carriage, child: palm, axis: [0, 0, 1], limits: [-0.7, 0]}
      - {name: left, type: prismatic, parent: palm, child: left, axis: [0, 1, 0], limits: [0, 0.03]}
      - {name: right, type: prismatic, parent: palm, child: right, axis: [0, -1, 0], limits: [0, 0.03]}
    allowed_collisions: [[palm, left], [palm, right]]
    groups: {gantry: [x, lift]}
    moves: gantry
    frames: [{name: grip, link: palm, pose: {xyz: [0, 0, -0.04]}, touch_links: TOUCH}]
    initial: {x: -0.5, lift: -0.3, left: 0.03, right: 0.03}
objects:
  - name: block
    shapes: [{box: {size: [0.02, 0.02, 0.06]}, pose: {xyz: [0, 0, 0.03]}}]
    pose: {xyz: [0.2, 0, 0.301]}
    grasps:
      - {name: pinch, frame: grip, pose: {xyz: [0, 0, -0.03]}, fingers: {left: 0.009, right: 0.009}}
    placements: [{on: table, offset: {xyz: [0, 0, 0.001]}}]
)";
  std::string t = text;
  t.replace(t.find("TOUCH"), 5, touch);
  return io::loadWorldFromString(t, "gripper.yaml");
}

// The hand comes down over the block (its palm 1 cm above it), takes it, carries it 0.5 m to the
// left, puts it down and goes up: steps 0-1 motions, 2 the pick, 3-4 motions, 5 the place, 6 a
// motion. Configurations: x, lift, left, right (the fingers open, as the search has them).
hybrid::Solution pickAndPlaceWithFingers(std::shared_ptr<const geo::World> world) {
  SolutionBuilder b(std::move(world));
  b.motion("hand", {{0.2, -0.3, 0.03, 0.03}});
  b.motion("hand", {{0.2, -0.629, 0.03, 0.03}});
  b.compose("hand", "block");
  b.motion("hand", {{0.2, -0.3, 0.03, 0.03}});
  b.motion("hand", {{-0.3, -0.3, 0.03, 0.03}, {-0.3, -0.629, 0.03, 0.03}});
  b.decompose("hand");
  b.motion("hand", {{-0.3, -0.3, 0.03, 0.03}});
  return b.done();
}

TEST(PostProcess, TheFingersCloseAtThePickAndOpenAtThePlace) {
  const auto world = gripperWorld();
  const geo::RobotId hand = *world->findRobot("hand");
  PostprocessOptions options;
  options.shortcut = false;
  const Trajectories t = postprocess(world, pickAndPlaceWithFingers(world), options);
  EXPECT_TRUE(t.check.ok) << (t.check.collisions.empty() ? "" : t.check.collisions.front());
  EXPECT_TRUE(t.notes.empty()) << t.notes.front();

  // Two gripper steps: the pick closes both fingers, the place opens them.
  ASSERT_EQ(t.grippers.size(), 2u);
  EXPECT_EQ(t.grippers[0].step, 2u);
  EXPECT_TRUE(t.grippers[0].close);
  EXPECT_EQ(t.grippers[0].variables, (std::vector<int>{2, 3}));
  EXPECT_EQ(t.grippers[0].from, (Q{0.03, 0.03}));
  EXPECT_EQ(t.grippers[0].to, (Q{0.009, 0.009}));
  EXPECT_EQ(t.grippers[1].step, 5u);
  EXPECT_FALSE(t.grippers[1].close);
  EXPECT_EQ(t.grippers[1].from, (Q{0.009, 0.009}));
  EXPECT_EQ(t.grippers[1].to, (Q{0.03, 0.03}));

  // Without limits each lasts graspDuration; the fingers move linearly in time over it, while
  // the gantry stays where it took the block.
  const Track* track = trackOf(t, hand);
  ASSERT_TRUE(track);
  const TimedStep& pick = t.coordinated[2];
  const TimedStep& place = t.coordinated[5];
  EXPECT_DOUBLE_EQ(pick.end - pick.start, options.graspDuration);
  EXPECT_DOUBLE_EQ(place.end - place.start, options.graspDuration);
  auto expectAt = [&](double time, Q expected, const char* what) {
    const Q q = interpolate(*track, time);
    ASSERT_EQ(q.size(), 4u);
    for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(q[k], expected[k], 1e-9) << what << " value " << k;
  };
  expectAt(t.coordinated[1].start + 0.5 * (t.coordinated[1].end - t.coordinated[1].start), {0.2, -0.4645, 0.03, 0.03},
           "coming down, open");
  expectAt(pick.start, {0.2, -0.629, 0.03, 0.03}, "at the pick's start, open");
  expectAt(0.5 * (pick.start + pick.end), {0.2, -0.629, 0.0195, 0.0195}, "half closed");
  expectAt(pick.end, {0.2, -0.629, 0.009, 0.009}, "closed");
  expectAt(t.coordinated[3].end, {0.2, -0.3, 0.009, 0.009}, "carrying, closed");
  expectAt(place.start, {-0.3, -0.629, 0.009, 0.009}, "at the place's start, closed");
  expectAt(0.5 * (place.start + place.end), {-0.3, -0.629, 0.0195, 0.0195}, "half open");
  expectAt(place.end, {-0.3, -0.629, 0.03, 0.03}, "open");
  expectAt(t.coordinated[6].end, {-0.3, -0.3, 0.03, 0.03}, "leaving, open");
  // Every keyframe between the pick's end and the place's start holds the block closed.
  for (std::size_t k = 0; k < track->times.size(); ++k)
    if (track->times[k] > pick.end && track->times[k] < place.start) {
      EXPECT_EQ(track->configs[k][2], 0.009) << track->times[k];
      EXPECT_EQ(track->configs[k][3], 0.009) << track->times[k];
    }
}

TEST(PostProcess, AGripperStepIsTimedByTheFingersLimits) {
  const auto world = gripperWorld();
  const geo::RobotId hand = *world->findRobot("hand");
  PostprocessOptions options;
  options.shortcut = false;
  // 0.05 m/s for the fingers (velocity only: they start and stop at once): 0.021 m in 0.42 s.
  const VariableLimits limits = variableLimits(world->robot(hand), {{"x", {0.5, 1.0}}, {"lift", {0.5, 1.0}},
                                                                     {"left", {0.05, 0.0}}, {"right", {0.05, 0.0}}});
  options.limits = [&](geo::RobotId) -> std::optional<VariableLimits> { return limits; };
  const Trajectories t = postprocess(world, pickAndPlaceWithFingers(world), options);
  EXPECT_TRUE(t.check.ok) << (t.check.collisions.empty() ? "" : t.check.collisions.front());
  for (std::size_t i : {2u, 5u}) {
    SCOPED_TRACE(i);
    EXPECT_NEAR(t.coordinated[i].end - t.coordinated[i].start, 0.42, 1e-9);
    const auto [velocity, acceleration] = limitRatios(*trackOf(t, hand), t.coordinated[i].start,
                                                      t.coordinated[i].end, {{0.5, 0.5, 0.05, 0.05}, {1e9, 1e9, 1e9, 1e9}});
    EXPECT_NEAR(velocity, 1.0, 1e-6);  // as fast as the fingers may
  }
  // A composition without fingers lasts graspDuration, limits or not, and is no gripper step.
  PostprocessOptions forklifts;
  forklifts.limits = [](geo::RobotId) -> std::optional<VariableLimits> {
    return VariableLimits{{0.4, 0.4, 0.3, 0.1}, {0.5, 0.5, 0.6, 0.2}};
  };
  const Trajectories carry = postprocess(testWorld(), carryTheBox(), forklifts);
  EXPECT_DOUBLE_EQ(carry.coordinated[0].end - carry.coordinated[0].start, forklifts.graspDuration);
  EXPECT_TRUE(carry.grippers.empty());
}

TEST(PostProcess, TheFineCheckChecksTheClosedFingers) {
  // The same plan where the frame has no touch links: the closed fingers, 1 mm into the held
  // block, collide with it, from the pick until the place (and only the closed fingers do: the
  // open ones are 2 cm clear).
  const auto world = gripperWorld("[]");
  PostprocessOptions options;
  options.shortcut = false;
  options.coordinate = false;
  const Trajectories t = postprocess(world, pickAndPlaceWithFingers(world), options);
  EXPECT_FALSE(t.check.ok);
  ASSERT_FALSE(t.check.collisions.empty());
  for (const std::string& c : t.check.collisions) {
    EXPECT_NE(c.find("block"), std::string::npos) << c;
    EXPECT_TRUE(c.find("left") != std::string::npos || c.find("right") != std::string::npos) << c;
  }
  // The first collision is during the pick, once the fingers have closed the 1 cm gap.
  const double first = std::stod(t.check.collisions.front().substr(2));
  EXPECT_GT(first, t.sequential[2].start + 0.9 * options.graspDuration);
  EXPECT_LE(first, t.sequential[2].end + 0.01);  // the message rounds to 0.01 s
}

TEST(PostProcess, RejectsASolutionThatDoesNotFitTheWorld) {
  hybrid::Solution solution = independentMotions();
  hybrid::Solution shortPath = solution;
  shortPath.steps[0].path.resize(1);
  EXPECT_THROW(postprocess(testWorld(), shortPath), std::invalid_argument);
  hybrid::Solution missingRobot = solution;
  missingRobot.steps[1].before.robots.pop_back();
  EXPECT_THROW(postprocess(testWorld(), missingRobot), std::invalid_argument);
  hybrid::Solution elsewhere = solution;
  elsewhere.steps[1].path.front() = {5, 3, kPi, 0};  // not where forklift-2 is
  EXPECT_THROW(postprocess(testWorld(), elsewhere), std::invalid_argument);
  PostprocessOptions stopped;
  stopped.speed = 0.0;
  EXPECT_THROW(postprocess(testWorld(), solution, stopped), std::invalid_argument);
  const Trajectories t = postprocess(testWorld(), solution);
  EXPECT_THROW(checkTrajectories(testWorld(), solution, t, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace asymov::post
