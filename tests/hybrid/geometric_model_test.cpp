#include "hybrid/geometric_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "forklift_problems.hpp"
#include "hall_problems.hpp"
#include "hybrid/geometric_answers.hpp"
#include "hybrid/planner.hpp"
#include "motion/cartesian_path.hpp"
#include "support/temp_dir.hpp"

namespace asymov::hybrid {
namespace {

using examples::example;
using examples::sharedProblem1;

// An edge that cannot be proven free of the static world (one through the middle wall, put in
// the roadmap by hand) is condemned: validation holds it blocked. A free one is certified.
TEST(GeometricModel, AnEdgeNotCertifiedFreeIsCondemned) {
  const auto& sp = sharedProblem1();
  const HybridProblem& p = *sp;
  GeometricModel model(sp, {});
  task::FactSet init(p.task, p.task.initialFacts());
  const GeoState g = model.initialState(init);
  const int u = model.transitUnit(0);
  Unit& un = model.unit(u);
  auto node = [&](double x, double y) {
    motion::Config q = model.config(u, un.initialNode);
    q[0] = x;
    q[1] = y;
    return un.roadmap->addNode(q);
  };
  // Either side of the middle wall (x in [-0.1, 0.1], y in [-1.0, 1.5]; the tines reach 1.9 m
  // ahead of the base), and a free pair.
  const motion::NodeId west = node(-3.0, 0.5), east = node(3.0, 0.5), west2 = node(-3.0, -0.5);
  un.roadmap->addEdge(west, east);
  un.roadmap->addEdge(west, west2);
  const std::array<motion::NodeId, 1> toWest2{west2};
  EXPECT_TRUE(model.certifyStatic(MotionPath{u, {west, west2}, 1.0}));
  EXPECT_FALSE(model.certifyStatic(MotionPath{u, {west, east}, 6.0}));
  // Validation sees the verdict, whatever it found before.
  EXPECT_EQ(un.lazy->knownEdge(un.roadmap->findEdge(west, east), un.staticFine.key), false);
  EXPECT_NE(un.lazy->knownEdge(un.roadmap->findEdge(west, west2), un.staticFine.key), false);
  EXPECT_TRUE(model.findPath(u, west, toWest2, g).path);
}

TEST(GeometricModel, GraspsOfTheInitialPlacementsAndTheirPositions) {
  const auto& sp = sharedProblem1();
  const HybridProblem& p = *sp;
  GeometricModel model(sp, {});
  task::FactSet init(p.task, p.task.initialFacts());
  GeoState g = model.initialState(init);
  const int box = model.objectIndex(*p.world().findRobot("flat-box"));
  const int placement = g.objects[static_cast<std::size_t>(box)].placement;
  ASSERT_GE(placement, 0);
  const PlacementRecord& rec = model.placements()[static_cast<std::size_t>(placement)];
  EXPECT_NEAR(rec.pose.translation().x(), 3.0, 1e-9);
  // Both forklifts can take it by either end where it starts.
  EXPECT_EQ(rec.grasps.size(), 4u);
  const PositionId at = p.positionNamed("forklift-2-at-flat-box");
  for (int gi : rec.grasps) {
    const GraspRecord& gr = model.grasps()[static_cast<std::size_t>(gi)];
    EXPECT_TRUE(model.nodeSatisfies(
        gr.transitUnit, gr.transitNode,
        p.positionNamed(gr.robotIndex == 0 ? "forklift-1-at-flat-box" : "forklift-2-at-flat-box"), g));
    EXPECT_EQ(model.placements()[static_cast<std::size_t>(gr.placement)].object, rec.object);
  }
  // A grasp position of a robot is where the object rests now: not once it rests elsewhere.
  const GraspRecord& any = model.grasps()[static_cast<std::size_t>(rec.grasps.back())];
  GeoState moved = g;
  moved.objects[static_cast<std::size_t>(box)].placement = model.placements().size() > 2 ? 1 : -1;
  moved.objects[static_cast<std::size_t>(box)].placement = -1;
  moved.objects[static_cast<std::size_t>(box)].holder = 0;
  EXPECT_FALSE(model.nodeSatisfies(any.transitUnit, any.transitNode, at, moved));
  // The initial position is the initial node only.
  const PositionId start = p.positionNamed("forklift-2-start");
  const Unit& t2 = model.unit(model.transitUnit(1));
  EXPECT_TRUE(model.nodeSatisfies(model.transitUnit(1), t2.initialNode, start, g));
  EXPECT_FALSE(model.nodeSatisfies(model.transitUnit(1), any.transitNode, start, g));
}

// The grasp nodes of the forklifts (alone) whose roadmap joins them to an approach node: the
// same configuration with the base 1.3 m back along the fork frame's -x axis.
int graspNodesWithAnApproach(const std::shared_ptr<const HybridProblem>& sp) {
  const HybridProblem& p = *sp;
  GeometricModel model(sp, {});
  task::FactSet init(p.task, p.task.initialFacts());
  model.initialState(init);
  int count = 0;
  for (const GraspRecord& gr : model.grasps()) {
    const Unit& T = model.unit(gr.transitUnit);
    const motion::Config& q = T.roadmap->config(gr.transitNode);
    const geometry::Robot& robot = p.world().robot(T.robot.robot());
    const std::vector<double> v(q.data(), q.data() + q.size());
    const Eigen::Vector3d x = robot.framePose(*robot.findFrame("fork"), v).linear().col(0);
    const Eigen::Vector2d back = q.head<2>() - 1.3 * x.head<2>().normalized();
    for (const motion::Neighbor& n : T.roadmap->neighbors(gr.transitNode)) {
      const motion::Config& b = T.roadmap->config(n.node);
      if ((b.head<2>() - back).norm() < 1e-9 && b.tail(2) == q.tail(2)) {
        ++count;
        break;
      }
    }
  }
  return count;
}

// Approach nodes come from the world's grasps: problem1's world declares them, and without its
// `approach:` lines (the default: no approach) no grasp node gets one.
TEST(GeometricModel, ApproachNodesAreTheGraspsDeclaredApproaches) {
  EXPECT_GE(graspNodesWithAnApproach(sharedProblem1()), 4);  // both forklifts, both ends of the flat-box
  const auto dir = std::filesystem::temp_directory_path() / "asymov_hybrid_no_approach";
  std::filesystem::create_directories(dir);
  auto read = [](const std::string& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  std::string world = read(example("world.yaml"));
  int removed = 0;
  for (std::size_t at; (at = world.find("        approach: {")) != std::string::npos; ++removed)
    world.erase(at, world.find('\n', at) + 1 - at);
  ASSERT_EQ(removed, 3);
  std::ofstream(dir / "world.yaml") << world;
  std::string links = read(example("problem1.links.yaml"));
  auto replace = [&](const std::string& a, const std::string& b) { links.replace(links.find(a), a.size(), b); };
  replace("domain: domain.pddl", "domain: " + example("domain.pddl"));
  replace("problem: problem1.pddl", "problem: " + example("problem1.pddl"));
  std::ofstream(dir / "problem1.links.yaml") << links;
  const auto none = HybridProblem::share(HybridProblem::load(dir / "problem1.links.yaml"));
  for (geometry::RobotId object : none->world().objectIds())
    for (const geometry::Grasp& g : none->world().grasps(object)) EXPECT_FALSE(g.approach.has_value());
  EXPECT_EQ(graspNodesWithAnApproach(none), 0);
}

// examples/panda-table in a temporary directory of this test process (beside a link to
// ../robots), with `extraStatic` (world-file lines) added to its static bodies.
std::shared_ptr<const HybridProblem> pandaTable(const std::string& name, const std::string& extraStatic) {
  namespace fs = std::filesystem;
  const fs::path example = fs::path(ASYMOV_SOURCE_DIR) / "examples";
  const fs::path dir = fs::path(testing::tempDir()) / name / "panda-table";
  fs::create_directories(dir);
  for (const char* f : {"domain.pddl", "problem.pddl", "problem.links.yaml", "world.yaml"})
    fs::copy_file(example / "panda-table" / f, dir / f, fs::copy_options::overwrite_existing);
  if (!fs::is_symlink(dir.parent_path() / "robots"))
    fs::create_directory_symlink(example / "robots", dir.parent_path() / "robots");
  std::ifstream in(dir / "world.yaml");
  std::string world((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = world.find("static:\n");
  EXPECT_NE(at, std::string::npos);
  world.insert(at + 8, extraStatic);
  std::ofstream(dir / "world.yaml") << world;
  return HybridProblem::share(HybridProblem::load(dir / "problem.links.yaml"));
}

// The Panda's grasps of the block declare an approach 0.08 m up (docs/world-format.md): every
// grasp node, in the Panda's transit roadmap and in its transfer roadmap with the block, is an
// approach node with one edge, on a chain of approach nodes that ends at a node 0.08 m straight
// above, the gripper within 1 mm of the vertical line and 0.005 rad of its orientation all along
// the chain's edges.
TEST(GeometricModel, AnArmReachesItsGraspNodesAlongTheStraightApproach) {
  const auto sp = pandaTable("asymov_hybrid_panda_approach", "");
  GeometricModel model(sp, {});
  const geometry::World& w = sp->world();
  const geometry::RobotId panda = *w.findRobot("panda"), block = *w.findRobot("block");
  ASSERT_FALSE(model.grasps().empty());
  for (const GraspRecord& gr : model.grasps()) {
    const motion::FrameKinematics kinematics(w.robot(panda), *w.graspFrame(panda, block, gr.grasp));
    for (const auto& [u, grasp] :
         {std::pair{gr.transitUnit, gr.transitNode}, std::pair{gr.transferUnit, gr.transferNode}}) {
      SCOPED_TRACE(model.unit(u).name);
      const motion::Roadmap& map = *model.unit(u).roadmap;
      std::vector<motion::Config> way{map.config(grasp)};
      motion::NodeId n = grasp, previous;
      while (map.node(n).role == motion::NodeRole::kApproach) {
        const auto next = map.neighbors(n);
        ASSERT_EQ(next.size(), previous.valid() ? 2u : 1u);  // the way only
        previous = std::exchange(n, next[0].node == previous ? next[1].node : next[0].node);
        way.push_back(map.config(n));
      }
      EXPECT_EQ(map.node(n).role, motion::NodeRole::kSpecific);  // joined to the roadmap
      ASSERT_GE(way.size(), 2u);
      const motion::Pose start = kinematics.forward(way.front()), end = kinematics.forward(way.back());
      const Eigen::Vector3d up = start.linear() * Eigen::Vector3d(0, 0, -1);
      EXPECT_GT(up.z(), 0.999);
      EXPECT_LT((end.translation() - start.translation() - 0.08 * up).norm(), 2e-4);
      for (std::size_t k = 1; k < way.size(); ++k)
        for (int s = 0; s <= 100; ++s) {
          const motion::LineDeviation d =
              motion::deviationFromLine(kinematics, map.space().interpolate(way[k - 1], way[k], s / 100.0),
                                        start.translation(), up, start.linear());
          EXPECT_LT(d.distance, 1.1e-3);
          EXPECT_LT(d.angle, 0.0051);
        }
    }
  }
}

// A static bar 0.03 m above the end of the hand (0.09-0.11 m from the gripper's axis), clear of
// the Panda holding the block by grasp `top` (its fingers apart along the world's y axis), is in
// the way of the hand rising: that grasp gets no node where the block starts, while
// `top-turned` (the hand turned 90 degrees, clear of the bar) still does.
TEST(GeometricModel, ABlockedApproachGivesNoGraspNode) {
  const auto free = pandaTable("asymov_hybrid_panda_free", "");
  const auto blocked = pandaTable("asymov_hybrid_panda_blocked", R"(  - name: bar
    shapes: [{box: {size: [0.04, 0.02, 0.02]}, pose: {xyz: [0.55, -0.40, 0.495]}}]
)");
  GeometricModel open(free, {}), closed(blocked, {});
  auto count = [](const GeometricModel& m, int grasp) {
    return std::count_if(m.grasps().begin(), m.grasps().end(), [&](const GraspRecord& g) { return g.grasp == grasp; });
  };
  ASSERT_GT(count(open, 0), 0);
  EXPECT_EQ(count(closed, 0), 0);
  EXPECT_GT(count(closed, 1), 0);
  // The grasps themselves are clear of the bar: their way up is not.
  for (const GraspRecord& g : open.grasps())
    if (g.grasp == 0) {
      EXPECT_TRUE(closed.unit(g.transitUnit).validator->isValid(open.config(g.transitUnit, g.transitNode)));
    }
}

// The motion question's answer names what blocks: a target node where the other forklift stands
// is taken by it (its name for the explanation, its index for adaptation), and no path is given.
TEST(GeometricModel, AMotionToWhereAnotherRobotStandsIsBlockedByIt) {
  const auto& sp = sharedProblem1();
  const HybridProblem& p = *sp;
  GeometricModel model(sp, {});
  task::FactSet init(p.task, p.task.initialFacts());
  const GeoState g = model.initialState(init);
  const int u = model.transitUnit(0);
  Unit& un = model.unit(u);
  const motion::Config other = model.config(model.transitUnit(1), model.unit(model.transitUnit(1)).initialNode);
  const motion::NodeId taken = un.roadmap->addNode(other);
  const std::array<motion::NodeId, 1> targets{taken};
  const MotionAnswer answer = model.findPath(u, un.initialNode, targets, g);
  EXPECT_FALSE(answer.path);
  ASSERT_EQ(answer.blockers.robots, std::vector<int>{1});
  EXPECT_TRUE(answer.blockers.objects.empty());
  ASSERT_EQ(answer.blockers.names.size(), 1u);
  EXPECT_NE(answer.blockers.names[0].find("forklift-2"), std::string::npos) << answer.blockers.names[0];
}

// The four questions of the search, asked of a hall with two crates: a motion is answered with
// its path and the state after it, a pick and a place with the state after them, or what makes
// them impossible.
TEST(GeometricModel, AnswersTheQuestionsOfTheSearchAboutOneAction) {
  const auto sp = hall::problem({"answers", {-1.0, 2.5}, {2.5, -1.5}, {3.0, 1.5}, {4.0, 2.5}});
  const HybridProblem& p = *sp;
  GeometricModel model(sp, {});
  task::FactSet init(p.task, p.task.initialFacts());
  const GeoState g = model.initialState(init);
  const int r = model.robotIndex(*p.world().findRobot("forklift-1"));
  const int boxA = model.objectIndex(*p.world().findRobot("box-a"));
  const PositionId atBoxA = p.positionNamed("forklift-1-at-box-a");
  // (In the open hall the grasp nodes of box-a see the initial node; learn until they are joined.)
  for (int i = 0; i < 200 && model
                                 .accessible(g.robots[static_cast<std::size_t>(r)].unit,
                                             g.robots[static_cast<std::size_t>(r)].node, atBoxA, g)
                                 .empty();
       ++i)
    for (LearningUnitId l : model.roadmapLearning(model.transitUnit(r))) model.learn(l);
  const ActionAnswer moved = moveTo(model, g, r, atBoxA);
  ASSERT_TRUE(moved.free());
  ASSERT_TRUE(moved.path);
  EXPECT_EQ(moved.path->nodes.front(), g.robots[static_cast<std::size_t>(r)].node);
  const RobotAt there = moved.next.robots[static_cast<std::size_t>(r)];
  EXPECT_EQ(there.node, moved.path->nodes.back());
  EXPECT_TRUE(model.nodeSatisfies(there.unit, there.node, atBoxA, moved.next));
  GeoState expected = g;
  expected.robots[static_cast<std::size_t>(r)] = there;
  EXPECT_TRUE(moved.next == expected);  // nothing else moved

  // The pick: only from a grasp node, only into its own composition's roadmap.
  EXPECT_EQ(take(model, g, r, boxA, p.entityNamed("forklift-1-with-box-a")).verdict, ActionAnswer::Verdict::kMisplaced);
  EXPECT_EQ(take(model, moved.next, r, boxA, p.entityNamed("forklift-1-with-box-b")).verdict,
            ActionAnswer::Verdict::kMismatch);
  const ActionAnswer taken = take(model, moved.next, r, boxA, p.entityNamed("forklift-1-with-box-a"));
  ASSERT_TRUE(taken.free());
  const ObjectAt held = taken.next.objects[static_cast<std::size_t>(boxA)];
  EXPECT_EQ(held.holder, r);
  EXPECT_EQ(held.placement, -1);
  EXPECT_EQ(held.grasp, taken.grasp);
  EXPECT_EQ(taken.placement, g.objects[static_cast<std::size_t>(boxA)].placement);
  EXPECT_EQ(model.unit(taken.next.robots[static_cast<std::size_t>(r)].unit).entity,
            p.entityNamed("forklift-1-with-box-a"));

  // The place: where the node's placement satisfies the position, back where it was taken; not
  // at the goal, which that node does not reach.
  EXPECT_EQ(leave(model, taken.next, r, boxA, p.positionNamed("box-a-goal")).verdict,
            ActionAnswer::Verdict::kMisplaced);
  const ActionAnswer left = leave(model, taken.next, r, boxA, p.positionNamed("box-a-start"));
  ASSERT_TRUE(left.free());
  EXPECT_TRUE(left.next == moved.next);  // the robot back in its transit roadmap, the crate where it was
  EXPECT_EQ(left.placement, taken.placement);

  // A place on the other crate is blocked: box-b moved (in the state) to where box-a would rest.
  GeoState crowded = taken.next;
  const int boxB = model.objectIndex(*p.world().findRobot("box-b"));
  crowded.objects[static_cast<std::size_t>(boxB)].placement = taken.placement;
  EXPECT_EQ(leave(model, crowded, r, boxA, p.positionNamed("box-a-start")).verdict, ActionAnswer::Verdict::kBlocked);
}

// Stacking (examples/panda-stack: block-c starts on block-a): the constraint lists. An object
// with something on it cannot be taken; a placement on an object holds only while that object
// rests there; learning samples placements on an object where it rests in the state.
TEST(GeometricModel, WhatRestsOnAnObjectMustBeTakenFirst) {
  const auto sp = HybridProblem::share(
      HybridProblem::load(std::string(ASYMOV_SOURCE_DIR) + "/examples/panda-stack/problem.links.yaml"));
  const HybridProblem& p = *sp;
  GeometricOptions o;
  o.seed = 3;
  GeometricModel model(sp, o);
  const geometry::World& w = model.world();
  const int a = model.objectIndex(*w.findRobot("block-a")), b = model.objectIndex(*w.findRobot("block-b")),
            c = model.objectIndex(*w.findRobot("block-c"));
  task::FactSet init(p.task, p.task.initialFacts());
  const GeoState g = model.initialState(init);
  const int pa = g.objects[static_cast<std::size_t>(a)].placement;
  const int pc = g.objects[static_cast<std::size_t>(c)].placement;
  // c starts on a; a and b on the table.
  EXPECT_EQ(model.placements()[static_cast<std::size_t>(pc)].support, pa);
  EXPECT_EQ(model.placements()[static_cast<std::size_t>(pa)].support, -1);
  EXPECT_EQ(model.placements()[static_cast<std::size_t>(g.objects[static_cast<std::size_t>(b)].placement)].support, -1);
  EXPECT_EQ(model.restingOn(pa, g), c);
  EXPECT_EQ(model.restingOn(pc, g), -1);
  EXPECT_TRUE(model.supported(pc, g));
  // With a held, c's placement has nothing under it.
  GeoState held = g;
  held.objects[static_cast<std::size_t>(a)] = {-1, 0, 0};
  EXPECT_FALSE(model.supported(pc, held));

  // The Panda at a grasp node of a where it starts: taking a is refused, naming c.
  auto graspOf = [&](int placement) -> const GraspRecord* {
    for (const GraspRecord& gr : model.grasps())
      if (gr.placement == placement) return &gr;
    return nullptr;
  };
  auto composition = [&](const std::string& name) { return p.entityNamed(name); };
  const GraspRecord* ga = graspOf(pa);
  const GraspRecord* gc = graspOf(pc);
  ASSERT_TRUE(ga && gc) << "IK found no grasp of the initial placements";
  GeoState atA = g;
  atA.robots[0] = {ga->transitUnit, ga->transitNode};
  const ActionAnswer refused = take(model, atA, 0, a, composition("panda-with-block-a"));
  EXPECT_EQ(refused.verdict, ActionAnswer::Verdict::kSupporting);
  EXPECT_EQ(refused.object, c);
  // c can be taken; once it is held, a can.
  GeoState atC = g;
  atC.robots[0] = {gc->transitUnit, gc->transitNode};
  const ActionAnswer tookC = take(model, atC, 0, c, composition("panda-with-block-c"));
  ASSERT_EQ(tookC.verdict, ActionAnswer::Verdict::kFree);
  EXPECT_EQ(model.restingOn(pa, tookC.next), -1);

  // Learning from the state where a rests and c is held samples c's placements on b's top (its
  // goal), each supported by b's placement where it rests.
  const PositionId cGoal = p.positionNamed("block-c-goal");
  const int pb = g.objects[static_cast<std::size_t>(b)].placement;
  bool onB = false;
  for (LearningUnitId l : model.learningFor(composition("panda-with-block-c"), cGoal)) {
    if (model.learningUnit(l).kind != LearningUnit::Kind::kGraspPlacement) continue;
    for (int i = 0; i < 60; ++i) model.learn(l, &tookC.next);
  }
  for (const PlacementRecord& rec : model.placements()) {
    if (rec.objectIndex != c || rec.support < 0) continue;
    const PlacementRecord& under = model.placements()[static_cast<std::size_t>(rec.support)];
    EXPECT_TRUE(under.objectIndex == a || under.objectIndex == b);
    // Centred on the 1 cm square of the top, 1 mm above it.
    const Eigen::Vector3d d = under.pose.inverse() * rec.pose.translation();
    EXPECT_LE(std::abs(d.x()), 0.005 + 1e-9);
    EXPECT_LE(std::abs(d.y()), 0.005 + 1e-9);
    EXPECT_NEAR(d.z(), 0.051, 1e-6);
    onB = onB || rec.support == pb;
  }
  EXPECT_TRUE(onB) << "no placement of block-c sampled on block-b in 60 learning actions";

  // Holding c at a grasp node whose placement is on b: it can be left there while b rests where
  // the placement needs it, not once b is gone.
  const GraspRecord* onTop = nullptr;
  for (const GraspRecord& gr : model.grasps()) {
    const PlacementRecord& rec = model.placements()[static_cast<std::size_t>(gr.placement)];
    if (rec.objectIndex == c && rec.support == pb) onTop = &gr;
  }
  ASSERT_NE(onTop, nullptr);
  GeoState carrying = tookC.next;
  carrying.robots[0] = {onTop->transferUnit, onTop->transferNode};
  EXPECT_TRUE(model.nodeSatisfies(onTop->transferUnit, onTop->transferNode, p.positionNamed("panda-with-block-c-put"),
                                  carrying));
  EXPECT_EQ(leave(model, carrying, 0, c, cGoal).verdict, ActionAnswer::Verdict::kFree);
  GeoState gone = carrying;
  gone.absent[static_cast<std::size_t>(b)] = true;
  EXPECT_FALSE(model.nodeSatisfies(onTop->transferUnit, onTop->transferNode, p.positionNamed("panda-with-block-c-put"),
                                   gone));
  EXPECT_EQ(leave(model, gone, 0, c, cGoal).verdict, ActionAnswer::Verdict::kMisplaced);
}

TEST(Blockers, AddKeepsEachNameOnceAndEveryIndex) {
  Blockers a{{"door-1"}, {0}, {}, false};
  a.add(Blockers{{"door-1", "forklift-2"}, {0}, {1}, true});
  EXPECT_EQ(a.names, (std::vector<std::string>{"door-1", "forklift-2"}));
  EXPECT_EQ(a.objects, (std::vector<int>{0, 0}));
  EXPECT_EQ(a.robots, std::vector<int>{1});
  EXPECT_TRUE(a.searchLimited);
}

// examples/clutter/n01 in a temporary directory (beside a link to examples/robots), with
// clutter-01 (beside red's +x face) at table x `x` instead of where it stands.
std::shared_ptr<const HybridProblem> clutterN01(const std::string& name, const std::string& x) {
  namespace fs = std::filesystem;
  const fs::path example = fs::path(ASYMOV_SOURCE_DIR) / "examples";
  const fs::path dir = fs::path(testing::tempDir()) / name / "clutter" / "n01";
  fs::create_directories(dir);
  for (const char* f : {"domain.pddl", "problem.pddl", "clutter-n01.links.yaml", "world.yaml"})
    fs::copy_file(example / "clutter" / "n01" / f, dir / f, fs::copy_options::overwrite_existing);
  const fs::path robots = fs::path(testing::tempDir()) / name / "robots";
  if (!fs::is_symlink(robots)) fs::create_directory_symlink(example / "robots", robots);
  std::ifstream in(dir / "world.yaml");
  std::string world((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "pose: {xyz: [-0.0899, -0.2682";
  const std::size_t at = world.find(from);
  EXPECT_NE(at, std::string::npos);
  world.replace(at, from.size(), "pose: {xyz: [" + x + ", -0.2682");
  std::ofstream(dir / "world.yaml") << world;
  return HybridProblem::share(HybridProblem::load(dir / "clutter-n01.links.yaml"));
}

// A place lets go: the robot takes its transit roadmap's configuration at the grasp node (the
// Panda's fingers open from 0.015 to 0.04), which must be clear of the other objects as well as
// the object left where it is. Here clutter-01 stands 3 cm from red's +x face, where a finger of
// red's grasp along x opens and a closed one does not reach.
TEST(GeometricModel, APlaceIsBlockedWhereTheOpeningGripperHitsANeighbour) {
  const auto sp = clutterN01("asymov_hybrid_opening_gripper", "-0.08");
  const HybridProblem& p = *sp;
  GeometricModel model(sp, {});
  const GeoState g = model.initialState(task::FactSet(p.task, p.task.initialFacts()));
  const int red = model.objectIndex(*p.world().findRobot("red"));
  const int neighbour = model.objectIndex(*p.world().findRobot("clutter-01"));
  const PositionId start = p.positionNamed("red-start");
  int tested = 0;
  for (const GraspRecord& gr : model.grasps()) {
    if (gr.placement != g.objects[static_cast<std::size_t>(red)].placement) continue;
    GeoState carrying = g;
    carrying.robots[0] = {gr.transferUnit, gr.transferNode};
    carrying.objects[static_cast<std::size_t>(red)] = {-1, 0, gr.grasp};
    if (!model.configurationFree(gr.transferUnit, gr.transferNode, carrying)) continue;  // closed: clear
    if (model.configurationFree(gr.transitUnit, gr.transitNode, g)) continue;             // open: in clutter-01
    ++tested;
    EXPECT_EQ(leave(model, carrying, 0, red, start).verdict, ActionAnswer::Verdict::kBlocked);
    GeoState gone = carrying;
    gone.absent[static_cast<std::size_t>(neighbour)] = true;
    EXPECT_EQ(leave(model, gone, 0, red, start).verdict, ActionAnswer::Verdict::kFree);
  }
  EXPECT_EQ(tested, 1) << "one grasp of red (along x) has open fingers alone in clutter-01";
}

}  // namespace
}  // namespace asymov::hybrid
