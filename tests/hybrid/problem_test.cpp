#include "hybrid/problem.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "core/error.hpp"
#include "forklift_problems.hpp"
#include "hybrid/planner.hpp"

namespace asymov::hybrid {
namespace {

using examples::example;
using examples::sharedProblem1;

TEST(HybridProblem, MapsEntitiesPositionsAndOnFacts) {
  const auto& sp = sharedProblem1();
  const HybridProblem& p = *sp;
  EXPECT_EQ(p.entities.size(), 8u);  // 2 forklifts, 2 boxes, 4 compositions
  EXPECT_EQ(p.positions.size(), 20u);
  const EntityId box = p.entityNamed("flat-box");
  const PositionId start = p.positionNamed("flat-box-start");
  ASSERT_TRUE(box.valid());
  ASSERT_TRUE(start.valid());
  bool found = false;
  for (int f = 0; f < p.task.numFacts(); ++f)
    if (p.task.factName(task::FactId(f)) == "(on flat-box flat-box-start)") {
      EXPECT_EQ(p.onFacts[static_cast<std::size_t>(f)], std::make_pair(box, start));
      found = true;
    }
  EXPECT_TRUE(found);
  const EntityId f2 = p.entityNamed("forklift-2");
  EXPECT_EQ(p.compositionOf(f2, box), p.entityNamed("forklift-2-with-flat-box"));
  for (const ActionGeometry& a : p.actions) EXPECT_NE(a.kind, ActionKind::kSymbolic);  // goto, pick, place only
}

TEST(HybridProblem, ProblemTwoHasTheDoorAsAnEffect) {
  auto sp = HybridProblem::share(HybridProblem::load(example("problem2.links.yaml")));
  const HybridProblem& p = *sp;
  ASSERT_EQ(p.effects.size(), 1u);
  EXPECT_TRUE(p.effects[0].fact.has_value());
  EXPECT_EQ(p.effects[0].object, p.world().findRobot("door-1"));
  GeometricModel model(sp, {});
  task::FactSet init(p.task, p.task.initialFacts());
  GeoState g = model.initialState(init);
  const int door = model.objectIndex(*p.world().findRobot("door-1"));
  EXPECT_FALSE(g.absent[static_cast<std::size_t>(door)]);  // closed: an obstacle
  init.insert(*p.effects[0].fact);
  model.applyEffects(g, init.view());
  EXPECT_TRUE(g.absent[static_cast<std::size_t>(door)]);
}

TEST(HybridProblem, AStaticBodyAsEffectObstacleIsUnsupported) {
  const auto dir = std::filesystem::temp_directory_path() / "asymov_hybrid_static_effect";
  std::filesystem::create_directories(dir);
  std::ifstream in(example("problem2.links.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto replace = [&](const std::string& a, const std::string& b) { text.replace(text.find(a), a.size(), b); };
  replace("world: world-door.yaml", "world: " + example("world-door.yaml"));
  replace("domain: domain-door.pddl", "domain: " + example("domain-door.pddl"));
  replace("problem: problem2.pddl", "problem: " + example("problem2.pddl"));
  replace("obstacle: door-1", "obstacle: window-sill");
  const auto file = dir / "static.links.yaml";
  std::ofstream(file) << text;
  try {
    HybridProblem::load(file);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(e.unsupported());
    EXPECT_NE(std::string(e.what()).find("static.links.yaml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("window-sill"), std::string::npos) << e.what();
  }
}

// An object that starts inside the static world is an input error at its line of the world file.
TEST(HybridProblem, AnObjectStartingInAWallIsReportedAtItsLine) {
  const auto dir = std::filesystem::temp_directory_path() / "asymov_hybrid_object_in_wall";
  std::filesystem::create_directories(dir);
  auto read = [](const std::string& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  std::string world = read(example("world.yaml"));
  const std::string passage = "pose: {xyz: [0, 2.25, 0]}";
  ASSERT_NE(world.find(passage), std::string::npos);
  world.replace(world.find(passage), passage.size(), "pose: {xyz: [0, 0, 0]}");  // inside the wall
  const std::string defined = "  - name: big-box";
  const int line = 1 + static_cast<int>(std::count(
                           world.begin(), world.begin() + static_cast<std::ptrdiff_t>(world.find(defined)), '\n'));
  std::ofstream(dir / "world.yaml") << world;
  std::string links = read(example("problem1.links.yaml"));
  auto replace = [&](const std::string& a, const std::string& b) { links.replace(links.find(a), a.size(), b); };
  replace("domain: domain.pddl", "domain: " + example("domain.pddl"));
  replace("problem: problem1.pddl", "problem: " + example("problem1.pddl"));
  const auto file = dir / "p.links.yaml";
  std::ofstream(file) << links;
  try {
    auto sp = HybridProblem::share(HybridProblem::load(file));
    GeometricModel model(sp, {});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("world.yaml:" + std::to_string(line) + ":"), std::string::npos) << what;
    EXPECT_NE(what.find("'big-box' collides with the static world"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace asymov::hybrid
