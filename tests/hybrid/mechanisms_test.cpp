// The hybrid planner's mechanisms, each on a small problem built so that it must act: plan
// reduction merging a detour, adaptation moving a robot that blocks a place, and the hybrid
// heuristic learning what a blocked place needs first (docs/hybrid.md). The problems are in
// hall_problems.hpp; actions are applied by hand, by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "forklift_problems.hpp"
#include "hall_problems.hpp"
#include "hybrid/planner.hpp"
#include "io/generate.hpp"
#include "support/temp_dir.hpp"
#include "task/validator.hpp"

namespace asymov::hybrid {
namespace {

using examples::evaluationOf;
using examples::operatorNamed;
using Status = HybridPlanner::Evaluation::Status;

const std::string kGotoBoxA = "(goto forklift-1 forklift-1-start forklift-1-at-box-a grasp-placement)";
const std::vector<std::string> kForklift1CarriesBoxA = {
    kGotoBoxA,
    "(pick forklift-1 box-a forklift-1-with-box-a forklift-1-at-box-a box-a-start forklift-1-with-box-a-carry)",
    "(goto forklift-1-with-box-a forklift-1-with-box-a-carry forklift-1-with-box-a-put grasp-placement)"};
const std::string kPlaceBoxAAtGoal =
    "(place forklift-1 box-a forklift-1-with-box-a forklift-1-with-box-a-put forklift-1-at-box-a box-a-goal)";

PlannerOptions handDriven(std::uint64_t seed) {
  PlannerOptions o;
  o.seed = seed;
  o.learning = false;
  o.staticLearning = 60;
  return o;
}

// Applies `names` in order from the initial state; the states reached, the initial one first.
std::vector<std::size_t> applyAll(HybridPlanner& planner, const HybridProblem& p,
                                  const std::vector<std::string>& names) {
  planner.start();
  std::vector<std::size_t> states{0};
  for (const std::string& name : names) {
    const auto op = operatorNamed(p, name);
    auto next = planner.apply(states.back(), op);
    EXPECT_TRUE(next.has_value()) << name << ": " << evaluationOf(planner, states.back(), op).why;
    if (!next) break;
    states.push_back(*next);
  }
  return states;
}

// Grows the grasp∩placement nodes of `composition` at object position `position` until one exists.
void learnPlacesAt(HybridPlanner& planner, const HybridProblem& p, const std::string& composition,
                   const std::string& position) {
  GeometricModel& model = planner.model();
  const PositionId po = p.positionNamed(position);
  auto some = [&] {
    for (int u : model.unitsOf(p.entityNamed(composition)))
      for (int g : model.unit(u).graspNodes)
        if (model.placementSatisfies(model.grasps()[static_cast<std::size_t>(g)].placement, po)) return true;
    return false;
  };
  const std::vector<LearningUnitId> units = model.learningFor(p.entityNamed(composition), po);
  ASSERT_FALSE(units.empty());
  for (int i = 0; i < 2000 && !some(); ++i) model.learn(units[static_cast<std::size_t>(i) % units.size()]);
  ASSERT_TRUE(some()) << "no node of " << composition << " leaves the object at " << position;
}

// forklift-1 drives to box-b first, then to box-a, and carries box-a to its goal. Dropping either
// of the first two motions alone leaves the other inapplicable (the second starts at box-b), so
// elimination alone keeps the detour; the reduction merges them into one motion to box-a.
TEST(HybridMechanisms, PlanReductionMergesADetourThroughAPlaceNothingNeeds) {
  // The block at box-a's +x side leaves one way to take it, from -x: every replay takes box-a
  // with the same grasp (a replay does not adapt, docs/hybrid.md).
  const auto sp = hall::problem({"detour", {-1.0, 2.5}, {2.5, -1.5}, {3.0, 1.5}, {4.0, 2.5}, {0.1, 1.9}, {0.9, 3.1}});
  const HybridProblem& p = *sp;
  const std::vector<std::string> plan = {"(goto forklift-1 forklift-1-start forklift-1-at-box-b grasp-placement)",
                                         "(goto forklift-1 forklift-1-at-box-b forklift-1-at-box-a grasp-placement)",
                                         kForklift1CarriesBoxA[1], kForklift1CarriesBoxA[2], kPlaceBoxAAtGoal};
  for (std::uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE(seed);
    PlannerOptions o = handDriven(seed);
    o.pruneNeedless = false;  // the search leaves such a detour out; a plan can still hold one
    HybridPlanner planner(sp, o);
    planner.start();
    learnPlacesAt(planner, p, "forklift-1-with-box-a", "box-a-goal");
    const std::vector<std::size_t> states = applyAll(planner, p, plan);
    ASSERT_EQ(states.size(), plan.size() + 1);
    ASSERT_TRUE(planner.isGoal(states.back()));
    const Solution reduced = planner.reducedSolutionOf(states.back());
    std::vector<std::string> labels;
    for (const auto& step : reduced.steps) labels.push_back(step.label);
    std::vector<std::string> expected(plan.begin() + 1, plan.end());
    expected[0] = kGotoBoxA;
    EXPECT_EQ(labels, expected);
    std::string text;
    for (const auto& l : labels) text += l + "\n";
    auto v = task::validatePlan(*p.linked.domain, *p.linked.problem, task::parsePlan(text, "plan"));
    EXPECT_TRUE(v.valid) << v.reason;
  }
}

// A motion right after the same robot's motion, and a place back at the start pose an object was
// just taken from, are left out of a state's actions (PlannerOptions::pruneNeedless); another
// robot's actions stay, and so does the first motion's parent's own direct motion.
TEST(HybridMechanisms, NeedlessActionsAreLeftOut) {
  const auto sp = hall::problem({"needless", {-1.0, 2.5}, {2.5, -1.5}, {3.0, 1.5}, {4.0, 2.5}, {0.1, 1.9}, {0.9, 3.1}});
  const HybridProblem& p = *sp;
  const std::string toB = "(goto forklift-1 forklift-1-start forklift-1-at-box-b grasp-placement)";
  const std::string onToA = "(goto forklift-1 forklift-1-at-box-b forklift-1-at-box-a grasp-placement)";
  const std::string back = "(goto forklift-1 forklift-1-at-box-b forklift-1-start transit)";
  const std::string placeBack =
      "(place forklift-1 box-a forklift-1-with-box-a forklift-1-with-box-a-put forklift-1-at-box-a box-a-start)";
  auto names = [&](HybridPlanner& planner, std::size_t s) {
    std::vector<std::string> out;
    for (const auto& [op, e] : planner.evaluate(s)) out.push_back(p.task.operatorName(op));
    return out;
  };
  auto has = [](const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  };
  for (bool prune : {true, false}) {
    SCOPED_TRACE(prune);
    PlannerOptions o = handDriven(1);
    o.pruneNeedless = prune;
    HybridPlanner planner(sp, o);
    const std::vector<std::size_t> atB = applyAll(planner, p, {toB});
    ASSERT_EQ(atB.size(), 2u);
    ASSERT_TRUE(has(names(planner, 0), kGotoBoxA));  // the direct motion the chain would repeat
    const auto fromB = names(planner, atB[1]);
    EXPECT_EQ(has(fromB, onToA), !prune);
    EXPECT_EQ(has(fromB, back), !prune);
    EXPECT_TRUE(std::any_of(fromB.begin(), fromB.end(), [](const std::string& n) {
      return n.starts_with("(goto forklift-2 ");
    }));  // the other robot's motions stay
    learnPlacesAt(planner, p, "forklift-1-with-box-a", "box-a-aside");
    const std::vector<std::size_t> held = applyAll(planner, p, kForklift1CarriesBoxA);
    ASSERT_EQ(held.size(), 4u);
    const auto holding = names(planner, held[3]);
    EXPECT_EQ(has(holding, placeBack), !prune);
    EXPECT_TRUE(std::any_of(holding.begin(), holding.end(), [](const std::string& n) {
      return n.starts_with("(place forklift-1 box-a ") && n.ends_with(" box-a-aside)");
    }));  // leaving it elsewhere stays
  }
}

// forklift-2 drives to box-b and takes the nearest of its two grasp nodes, the one on box-a's
// goal side: its chassis then covers box-a's whole goal region. forklift-1 carries box-a there:
// without adaptation the place is blocked by forklift-2; with it, the planner re-instantiates
// forklift-2's position (its other node, on the far side of box-b), replays what followed, and
// the place goes through with the same sequence of actions.
TEST(HybridMechanisms, AdaptationMovesTheRobotThatBlocksAPlace) {
  // box-b at x 2.5: forklift-2 grasping it from -x has its base at x 1.15 (chassis x 0.55 ..
  // 1.75, y -0.4 .. 0.4); box-a anywhere in x 0.9 .. 1.4, y -0.2 .. 0.2 overlaps that chassis.
  const auto sp = hall::problem({"adapt", {-1.0, 2.5}, {2.5, 0.0}, {0.9, -0.2}, {1.4, 0.2}});
  const HybridProblem& p = *sp;
  std::vector<std::string> prefix = {"(goto forklift-2 forklift-2-start forklift-2-at-box-b grasp-placement)"};
  prefix.insert(prefix.end(), kForklift1CarriesBoxA.begin(), kForklift1CarriesBoxA.end());
  const auto place = operatorNamed(p, kPlaceBoxAAtGoal);
  for (std::uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE(seed);
    PlannerOptions fixedOptions = handDriven(seed);
    fixedOptions.adaptBlockers = false;
    HybridPlanner with(sp, handDriven(seed)), without(sp, fixedOptions);
    for (HybridPlanner* planner : {&with, &without}) {
      planner->start();
      learnPlacesAt(*planner, p, "forklift-1-with-box-a", "box-a-goal");
    }
    const std::vector<std::size_t> a = applyAll(with, p, prefix), b = applyAll(without, p, prefix);
    ASSERT_EQ(a.size(), prefix.size() + 1);
    ASSERT_EQ(b.size(), prefix.size() + 1);
    ASSERT_TRUE(with.geoState(a.back()) == without.geoState(b.back()));
    const int forklift2 = with.model().robotIndex(*p.world().findRobot("forklift-2"));
    const auto blocked = evaluationOf(without, b.back(), place);
    ASSERT_EQ(blocked.status, Status::kBlocked) << blocked.why;
    ASSERT_FALSE(blocked.blockingRobots.empty());
    for (int r : blocked.blockingRobots) EXPECT_EQ(r, forklift2) << blocked.why;
    EXPECT_TRUE(blocked.blockingObjects.empty()) << blocked.why;
    EXPECT_EQ(without.stats().adaptations, 0u);
    const auto adapted = evaluationOf(with, a.back(), place);
    ASSERT_EQ(adapted.status, Status::kApplicable) << adapted.why;
    EXPECT_EQ(with.stats().adaptations, 1u);
    const auto placed = with.apply(a.back(), place);
    ASSERT_TRUE(placed.has_value());
    EXPECT_TRUE(with.isGoal(*placed));
    // forklift-2 stands elsewhere; the actions that led there are the same.
    EXPECT_FALSE(with.geoState(*placed).robots[static_cast<std::size_t>(forklift2)] ==
                 without.geoState(b.back()).robots[static_cast<std::size_t>(forklift2)]);
    const Solution sol = with.solutionOf(*placed);
    ASSERT_EQ(sol.steps.size(), prefix.size() + 1);
    for (std::size_t i = 0; i < prefix.size(); ++i) EXPECT_EQ(sol.steps[i].label, prefix[i]);
  }
}

// box-b rests in the middle of box-a's goal region, so the place of box-a there is blocked by
// box-b, which a pick could take away. The hybrid heuristic learns that this place needs box-b
// moved first: the states before it, where box-b still rests there, are valued higher from then
// on (their relaxed plans must now move box-b too). The symbolic heuristic, which has no geometry,
// learns nothing.
TEST(HybridMechanisms, ABlockedPlaceTeachesTheHeuristicWhatItNeedsFirst) {
  const auto sp = hall::problem({"requirement", {-1.0, 2.5}, {1.15, 0.0}, {0.9, -0.2}, {1.4, 0.2}});
  const HybridProblem& p = *sp;
  const auto place = operatorNamed(p, kPlaceBoxAAtGoal);
  for (std::uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE(seed);
    PlannerOptions symbolicOptions = handDriven(seed);
    symbolicOptions.heuristic = HeuristicMode::kSymbolic;
    HybridPlanner hybrid(sp, handDriven(seed)), plain(sp, symbolicOptions);
    for (HybridPlanner* planner : {&hybrid, &plain}) {
      planner->start();
      learnPlacesAt(*planner, p, "forklift-1-with-box-a", "box-a-goal");
    }
    const std::vector<std::size_t> a = applyAll(hybrid, p, kForklift1CarriesBoxA);
    const std::vector<std::size_t> b = applyAll(plain, p, kForklift1CarriesBoxA);
    ASSERT_EQ(a.size(), kForklift1CarriesBoxA.size() + 1);
    ASSERT_EQ(b.size(), kForklift1CarriesBoxA.size() + 1);
    std::vector<int> before, plainBefore;
    for (std::size_t s : a) before.push_back(hybrid.heuristicOf(s));
    for (std::size_t s : b) plainBefore.push_back(plain.heuristicOf(s));
    const int boxB = hybrid.model().objectIndex(*p.world().findRobot("box-b"));
    const auto blocked = evaluationOf(hybrid, a.back(), place);
    ASSERT_EQ(blocked.status, Status::kBlocked) << blocked.why;
    ASSERT_FALSE(blocked.blockingObjects.empty());
    for (int k : blocked.blockingObjects) EXPECT_EQ(k, boxB) << blocked.why;
    // In the initial state forklift-2 may carry box-a as well (a relaxed plan as long, through
    // another place action): its value does not go down. Once forklift-1 has gone for box-a,
    // every state is valued higher.
    EXPECT_GE(hybrid.heuristicOf(a[0]), before[0]);
    for (std::size_t i = 1; i < a.size(); ++i) EXPECT_GT(hybrid.heuristicOf(a[i]), before[i]) << "state " << i;
    // The symbolic heuristic leaves out, in the state where it was found, the action found
    // blocked; the states before keep their values.
    EXPECT_EQ(evaluationOf(plain, b.back(), place).status, Status::kBlocked);
    for (std::size_t i = 0; i + 1 < b.size(); ++i) EXPECT_EQ(plain.heuristicOf(b[i]), plainBefore[i]) << "state " << i;
  }
}

// The gantry's carriage runs in x -4.2 .. 4.2: a goal region at x 4.3 .. 4.4 of the floor has
// no grasp∩placement node, and the explanation of the failed search says so.
TEST(HybridMechanisms, APlaceNoRobotCanReachIsExplained) {
  const std::filesystem::path dir = std::filesystem::path(testing::tempDir()) / "out-of-reach";
  testing::writeFile(dir / "meta.yaml", "asymov_meta: 1\nname: out-of-reach\nworld: " + std::string(ASYMOV_SOURCE_DIR) +
                                            "/examples/gantry-2d/world.yaml\ndomain: domain.pddl\nproblem: "
                                            "problem.pddl\nlinks: problem.links.yaml\nrobots: [gantry]\nobjects:\n"
                                            "  - name: block-a\n    goal: {region: {min: [4.3, -0.01], max: [4.4, "
                                            "0.01]}, on: floor}\n  - name: block-b\n");
  const io::GeneratedProblem generated = io::generateBasicProblem(dir / "meta.yaml");
  io::writeGeneratedProblem(generated);
  const auto sp = HybridProblem::share(HybridProblem::load(generated.linksFile));
  PlannerOptions o;
  o.stepLimit = 300;
  const PlannerResult r = HybridPlanner(sp, o).solve();
  ASSERT_EQ(r.status, PlannerStatus::kLimit);
  const auto said = std::find_if(r.explanation.begin(), r.explanation.end(), [](const std::string& line) {
    return line.find("no node of grasp-placement gantry-with-block-a at block-a-goal") != std::string::npos;
  });
  EXPECT_NE(said, r.explanation.end()) << ::testing::PrintToString(r.explanation);
  // A position where nodes were found is not said to have none.
  for (const std::string& line : r.explanation)
    if (line.rfind("no node of", 0) == 0) {
      EXPECT_EQ(line.find("block-a-start"), std::string::npos) << line;
    }
}

}  // namespace
}  // namespace asymov::hybrid
