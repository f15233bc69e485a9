// Roadmaps kept across problems (hybrid/kept_roadmaps.hpp, geometric_model_kept.cpp): the file
// gives back what was written, a model started from it holds the same roadmaps and plans from
// them, the same seed and file give the same plan, and a file of another world, of another
// version or broken is refused with a clear error.
#include "hybrid/kept_roadmaps.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>

#include "core/error.hpp"
#include "forklift_problems.hpp"
#include "hybrid/planner.hpp"
#include "support/temp_dir.hpp"

namespace asymov::hybrid {
namespace {

using examples::example;
using examples::sharedProblem1;

PlannerOptions optionsWith(std::uint64_t seed, std::shared_ptr<const KeptRoadmaps> kept = nullptr) {
  PlannerOptions o;
  o.seed = seed;
  o.timeLimit = 30.0;
  o.geometry.kept = std::move(kept);
  return o;
}

// What problem 1 learns on seed 1, kept (one solve for the whole file).
const KeptRoadmaps& learntOnProblem1() {
  static const KeptRoadmaps kept = [] {
    HybridPlanner planner(sharedProblem1(), optionsWith(1));
    EXPECT_EQ(planner.solve().status, PlannerStatus::kSolved);
    return planner.model().kept();
  }();
  return kept;
}

void expectSameVerdicts(const motion::KnownVerdicts& a, const motion::KnownVerdicts& b) {
  EXPECT_EQ(a.freeNodes, b.freeNodes);
  EXPECT_EQ(a.blockedNodes, b.blockedNodes);
  EXPECT_EQ(a.freeEdges, b.freeEdges);
  EXPECT_EQ(a.blockedEdges, b.blockedEdges);
}

// `b` starts with everything of `a` (a model started from `a` adds the problem's own nodes).
void expectStartsWith(const KeptRoadmaps& b, const KeptRoadmaps& a) {
  EXPECT_EQ(a.fingerprint, b.fingerprint);
  ASSERT_EQ(a.roadmaps.size(), b.roadmaps.size());
  for (std::size_t u = 0; u < a.roadmaps.size(); ++u) {
    const KeptRoadmap &ra = a.roadmaps[u], &rb = b.roadmaps[u];
    SCOPED_TRACE(ra.name);
    EXPECT_EQ(ra.name, rb.name);
    EXPECT_EQ(ra.dimension, rb.dimension);
    ASSERT_GE(rb.nodes.size(), ra.nodes.size());
    ASSERT_GE(rb.edges.size(), ra.edges.size());
    for (std::size_t n = 0; n < ra.nodes.size(); ++n) {
      EXPECT_EQ(ra.nodes[n], rb.nodes[n]) << "node " << n;  // bit for bit
      EXPECT_EQ(ra.roles[n], rb.roles[n]);
    }
    for (std::size_t e = 0; e < ra.edges.size(); ++e) {
      EXPECT_EQ(ra.edges[e].a, rb.edges[e].a);
      EXPECT_EQ(ra.edges[e].b, rb.edges[e].b);
      EXPECT_EQ(ra.edges[e].cost, rb.edges[e].cost);
    }
    ASSERT_EQ(ra.verdicts.size(), rb.verdicts.size());
    for (std::size_t v = 0; v < ra.verdicts.size(); ++v) {
      EXPECT_EQ(ra.verdicts[v].key, rb.verdicts[v].key);
      expectSameVerdicts(ra.verdicts[v].verdicts, rb.verdicts[v].verdicts);
    }
    EXPECT_EQ(ra.certified, rb.certified);
    EXPECT_EQ(ra.condemned, rb.condemned);
  }
  ASSERT_GE(b.placements.size(), a.placements.size());
  for (std::size_t p = 0; p < a.placements.size(); ++p) {
    EXPECT_EQ(a.placements[p].objectIndex, b.placements[p].objectIndex);
    EXPECT_EQ(a.placements[p].surface, b.placements[p].surface);
    EXPECT_EQ(a.placements[p].pose, b.placements[p].pose);
  }
  ASSERT_GE(b.grasps.size(), a.grasps.size());
  for (std::size_t g = 0; g < a.grasps.size(); ++g) {
    EXPECT_EQ(a.grasps[g].placement, b.grasps[g].placement);
    EXPECT_EQ(a.grasps[g].transitUnit, b.grasps[g].transitUnit);
    EXPECT_EQ(a.grasps[g].transitNode, b.grasps[g].transitNode);
    EXPECT_EQ(a.grasps[g].transferUnit, b.grasps[g].transferUnit);
    EXPECT_EQ(a.grasps[g].transferNode, b.grasps[g].transferNode);
  }
}

TEST(KeptRoadmaps, WhatProblemOneLearntIsKept) {
  const KeptRoadmaps& k = learntOnProblem1();
  ASSERT_EQ(k.roadmaps.size(), 8u);  // two transit, six transfer roadmaps
  std::size_t verdicts = 0, edges = 0;
  for (const KeptRoadmap& r : k.roadmaps) {
    edges += r.edges.size();
    for (const KeptVerdicts& v : r.verdicts) verdicts += v.verdicts.freeEdges.size() + v.verdicts.blockedEdges.size();
  }
  EXPECT_GT(edges, 100u);
  EXPECT_GT(verdicts, 0u);
  EXPECT_GT(k.placements.size(), 0u);  // sampled by learning on the floor or the sill
  EXPECT_GT(k.grasps.size(), 0u);
  EXPECT_FALSE(k.roadmaps[0].certified.empty());  // the plan's edges, proven free
}

TEST(KeptRoadmaps, ARoundTripThroughTheFileGivesTheSameRoadmaps) {
  testing::TempDir dir;
  const auto file = dir.path() / "roadmaps.json";
  writeKeptRoadmaps(file, learntOnProblem1());
  const KeptRoadmaps back = readKeptRoadmaps(file);
  EXPECT_EQ(back.source, file.string());
  EXPECT_EQ(back.world, "forklifts");
  EXPECT_EQ(back.roadmaps.size(), learntOnProblem1().roadmaps.size());
  EXPECT_EQ(back.placements.size(), learntOnProblem1().placements.size());
  EXPECT_EQ(back.grasps.size(), learntOnProblem1().grasps.size());
  expectStartsWith(back, learntOnProblem1());
  // Written again, byte for byte the same file.
  writeKeptRoadmaps(dir.path() / "again.json", back);
  EXPECT_EQ(testing::readFile(file), testing::readFile(dir.path() / "again.json"));
}

TEST(KeptRoadmaps, AModelStartedFromThemHoldsThemAndPlansFromThem) {
  auto kept = std::make_shared<const KeptRoadmaps>(learntOnProblem1());
  HybridPlanner planner(sharedProblem1(), optionsWith(2, kept));
  expectStartsWith(planner.model().kept(), *kept);
  // The kept grasp records are the model's again, on the same nodes.
  const GeometricModel& m = planner.model();
  for (const KeptGrasp& g : kept->grasps) {
    bool found = false;
    for (const GraspRecord& r : m.grasps())
      found = found || (r.transitUnit == g.transitUnit && r.transitNode.value() == g.transitNode &&
                        r.transferUnit == g.transferUnit && r.transferNode.value() == g.transferNode);
    EXPECT_TRUE(found) << "grasp record at placement " << g.placement;
  }
  const PlannerResult r = planner.solve();
  EXPECT_EQ(r.status, PlannerStatus::kSolved);  // every motion certified free of the static world
  ASSERT_TRUE(r.solution);
  EXPECT_TRUE(r.stats.planCertified);
}

TEST(KeptRoadmaps, TheSameSeedAndFileGiveTheSamePlan) {
  auto kept = std::make_shared<const KeptRoadmaps>(learntOnProblem1());
  HybridPlanner a(sharedProblem1(), optionsWith(5, kept)), b(sharedProblem1(), optionsWith(5, kept));
  const PlannerResult ra = a.solve(StopCondition::stepLimit(5000)), rb = b.solve(StopCondition::stepLimit(5000));
  EXPECT_EQ(ra.plan, rb.plan);
  EXPECT_EQ(ra.stats.steps, rb.stats.steps);
  EXPECT_EQ(ra.stats.collisionChecks, rb.stats.collisionChecks);
  // clear() starts from the file again, not from what the search added.
  a.clear();
  EXPECT_EQ(a.solve(StopCondition::stepLimit(5000)).plan, ra.plan);
}

// The world of problem 1 with the table 0.2 m further east: the links file points to it.
std::shared_ptr<const HybridProblem> problemWithTheTableMoved(const testing::TempDir& dir) {
  std::string world = testing::readFile(example("world.yaml"));
  const std::string table = "pose: {xyz: [-6.6, 0.6, 0]}";
  EXPECT_NE(world.find(table), std::string::npos);
  world.replace(world.find(table), table.size(), "pose: {xyz: [-6.4, 0.6, 0]}");
  dir.write("world.yaml", world);
  std::string links = testing::readFile(example("problem1.links.yaml"));
  for (const std::string name : {"domain.pddl", "problem1.pddl"}) {
    const std::string line = ": " + name;
    links.replace(links.find(line), line.size(), ": " + example(name));
  }
  return HybridProblem::share(HybridProblem::load(dir.write("problem1.links.yaml", links)));
}

TEST(KeptRoadmaps, RoadmapsOfAnotherWorldAreRefusedSayingWhatDiffers) {
  testing::TempDir dir;
  const auto file = dir.path() / "roadmaps.json";
  writeKeptRoadmaps(file, learntOnProblem1());
  auto kept = std::make_shared<const KeptRoadmaps>(readKeptRoadmaps(file));
  try {
    HybridPlanner planner(problemWithTheTableMoved(dir), optionsWith(1, kept));
    FAIL() << "kept roadmaps of another world were taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.exitCode(), ExitCode::kRoadmapsMismatch);
    EXPECT_EQ(e.where().file, file.string());
    EXPECT_NE(std::string(e.what()).find("the static world differs"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("robots"), std::string::npos) << e.what();
  }
  // Options that change what a verdict means: refused too.
  PlannerOptions coarse = optionsWith(1, kept);
  coarse.geometry.resolution = 0.04;
  try {
    HybridPlanner planner(sharedProblem1(), coarse);
    FAIL() << "kept roadmaps of another resolution were taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.exitCode(), ExitCode::kRoadmapsMismatch);
    EXPECT_NE(std::string(e.what()).find("--resolution"), std::string::npos) << e.what();
  }
}

// readKeptRoadmaps on `text`: the InputError it throws.
InputError readError(const std::string& text) {
  testing::TempDir dir;
  try {
    readKeptRoadmaps(dir.write("bad.json", text));
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
    return e;
  }
  ADD_FAILURE() << "read without error: " << text.substr(0, 200);
  return InputError({}, "");
}

TEST(KeptRoadmaps, ABrokenFileIsAClearErrorNeverACrash) {
  testing::TempDir dir;
  const auto file = dir.path() / "roadmaps.json";
  writeKeptRoadmaps(file, learntOnProblem1());
  const std::string good = testing::readFile(file);
  // Truncated anywhere: a JSON error with its place.
  for (std::size_t cut : {std::size_t{0}, std::size_t{1}, good.size() / 3, good.size() / 2, good.size() - 3}) {
    const InputError e = readError(good.substr(0, cut));
    EXPECT_EQ(e.exitCode(), ExitCode::kInputError) << cut;
  }
  auto edited = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  const InputError type = readError(edited("\"dimension\":4", "\"dimension\":\"4\""));
  EXPECT_NE(std::string(type.what()).find("dimension"), std::string::npos) << type.what();
  const InputError range = readError(edited("\"edges\":[", "\"edges\":[99999,0,1.0,"));
  EXPECT_NE(std::string(range.what()).find("out of range"), std::string::npos) << range.what();
  EXPECT_EQ(readError("[1, 2]").exitCode(), ExitCode::kInputError);
  EXPECT_EQ(readError(edited("\"roles\":\"s", "\"roles\":\"x")).exitCode(), ExitCode::kInputError);
  // Another format version: unsupported, saying which this asymov reads.
  const InputError version = readError(edited("\"asymov_roadmaps\":1", "\"asymov_roadmaps\":2"));
  EXPECT_EQ(version.exitCode(), ExitCode::kUnsupported);
  EXPECT_NE(std::string(version.what()).find("version 2; this asymov reads version 1"), std::string::npos);
}

}  // namespace
}  // namespace asymov::hybrid
