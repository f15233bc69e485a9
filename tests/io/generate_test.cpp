#include "io/generate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/links_loader.hpp"
#include "support/run_program.hpp"
#include "support/temp_dir.hpp"

namespace asymov::io {
namespace {

using asymov::testing::TempDir;

std::string example(const std::string& name) { return std::string(ASYMOV_SOURCE_DIR) + "/examples/forklifts/" + name; }

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "not found: " << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

// The bundled basic problems are exactly what their meta files generate.
TEST(Generate, BundledBasicProblemsAreUpToDate) {
  for (const char* name : {"problem1", "problem1-window-closed", "problem1-big-box-fixed", "problem1-unreachable"}) {
    SCOPED_TRACE(name);
    GeneratedProblem g = generateBasicProblem(example(std::string(name) + "-meta.yaml"));
    EXPECT_EQ(g.domain, readText(example("domain.pddl")));
    EXPECT_EQ(g.problem, readText(example(std::string(name) + ".pddl")));
    EXPECT_EQ(g.links, readText(example(std::string(name) + ".links.yaml")));
  }
}

std::string meta(const std::string& worldPath) {
  return "asymov_meta: 1\nname: copy\nworld: " + worldPath +
         "\ndomain: out/domain.pddl\nproblem: out/problem.pddl\nlinks: out/problem.links.yaml\n"
         "robots: [forklift-1, forklift-2]\nobjects:\n"
         "  - name: flat-box\n    goal: {region: {min: [-4.6, -3.0], max: [-3.4, -2.0]}, on: floor}\n"
         "  - name: big-box\n";
}

TEST(Generate, WrittenFilesLoadAndPlan) {
  TempDir dir;
  auto file = dir.write("meta.yaml", meta(example("world.yaml")));
  GeneratedProblem g = generateBasicProblem(file);
  writeGeneratedProblem(g);
  LinkedProblem p = loadLinkedProblem(dir.path() / "out/problem.links.yaml");
  EXPECT_NE(p.links.findPosition("flat-box-goal"), nullptr);
  EXPECT_EQ(p.links.compositions.size(), 4u);
  const testing::ProgramResult run = testing::runAsymov(
      {"plan", (dir.path() / "out/domain.pddl").string(), (dir.path() / "out/problem.pddl").string()});
  ASSERT_EQ(run.exitCode, 0) << run.output();
  const std::string plan = run.output();
  EXPECT_NE(plan.find("(place "), std::string::npos) << plan;
  EXPECT_NE(plan.find("flat-box-goal"), std::string::npos) << plan;
}

TEST(Generate, GoalConfigurationOfARobot) {
  TempDir dir;
  std::string text = meta(example("world.yaml"));
  text =
      replaced(text, "robots: [forklift-1, forklift-2]\n",
               "robots:\n  - forklift-1\n  - {name: forklift-2, goal: {configuration: {base: [5, -1, 0], lift: 0}}}\n");
  GeneratedProblem g = generateBasicProblem(dir.write("meta.yaml", text));
  EXPECT_NE(g.problem.find("(on forklift-2 forklift-2-goal)"), std::string::npos);
  EXPECT_NE(g.links.find("{name: forklift-2-goal, entity: forklift-2, road: transit, at: {configuration:"),
            std::string::npos)
      << g.links;
}

void expectError(const std::string& text, const std::string& marker, const std::string& message) {
  TempDir dir;
  auto file = dir.write("meta.yaml", text);
  try {
    generateBasicProblem(file);
    ADD_FAILURE() << "no error; expected " << message;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    if (!marker.empty()) {
      auto pos = text.find(marker);
      ASSERT_NE(pos, std::string::npos);
      int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
      EXPECT_EQ(e.where().line, line) << e.what();
    }
  }
}

TEST(Generate, UnknownRobot) {
  std::string text = meta(example("world.yaml"));
  text = replaced(text, "forklift-2]", "forklift-3]");
  expectError(text, "robots:", "no robot named 'forklift-3'");
}

TEST(Generate, ObjectIsNotARobot) {
  std::string text = meta(example("world.yaml"));
  text = replaced(text, "forklift-2]", "big-box]");
  expectError(text, "robots:", "no robot named 'big-box'");
}

TEST(Generate, GoalInCollisionIsReportedOnTheGeneratedLinks) {
  std::string text = meta(example("world.yaml"));
  text = replaced(text, "{region: {min: [-4.6, -3.0], max: [-3.4, -2.0]}, on: floor}", "{pose: {xyz: [-6.6, 0.6, 0]}}");
  expectError(text, "", "the pose is in collision");
}

TEST(Generate, NoGoal) {
  std::string text = meta(example("world.yaml"));
  text = replaced(text, "    goal: {region: {min: [-4.6, -3.0], max: [-3.4, -2.0]}, on: floor}\n", "");
  expectError(text, "", "no goal");
}

// A goal with several options (`any-of`): one goal position each, and their disjunction; an option
// whose region is empty (min above max) is left out with a note; the written files load.
TEST(Generate, AnyOfGoalIsADisjunction) {
  const std::string region = "{region: {min: [-4.6, -3.0], max: [-3.4, -2.0]}, on: floor}";
  std::string text = replaced(meta(example("world.yaml")), "goal: " + region,
                              "goal:\n      any-of:\n        - {name: left, at: " + region +
                                  "}\n        - {name: right, at: {on: floor}}\n"
                                  "        - {name: none, at: {region: {min: [1, 0], max: [0, 1]}}}");
  TempDir dir;
  GeneratedProblem g = generateBasicProblem(dir.write("meta.yaml", text));
  // The flat-box starts on the floor, which `right` names: its start is an option too.
  EXPECT_NE(g.problem.find("(or (on flat-box flat-box-start) (on flat-box flat-box-goal-left) (on flat-box "
                           "flat-box-goal-right))"),
            std::string::npos)
      << g.problem;
  EXPECT_NE(g.problem.find("(is-specific-pos flat-box-goal-right goal)"), std::string::npos) << g.problem;
  const int noneLine =
      1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(text.find("{name: none")), '\n'));
  EXPECT_NE(g.problem.find("; flat-box-goal-none left out: its region (meta.yaml:" + std::to_string(noneLine) +
                           ") is empty"),
            std::string::npos)
      << g.problem;
  EXPECT_EQ(g.problem.find("flat-box-goal-none -"), std::string::npos) << g.problem;
  EXPECT_NE(g.links.find("{name: flat-box-goal-left, entity: flat-box, road: placement, at: {region:"),
            std::string::npos)
      << g.links;
  writeGeneratedProblem(g);
  EXPECT_NO_THROW(loadLinkedProblem(dir.path() / "out/problem.links.yaml"));
  // One option left: a plain goal atom.
  const std::string one = replaced(text, "        - {name: right, at: {on: floor}}\n", "");
  g = generateBasicProblem(dir.write("meta.yaml", one));
  EXPECT_NE(g.problem.find("(:goal (and\n    (on flat-box flat-box-goal-left)))"), std::string::npos) << g.problem;
}

TEST(Generate, AnyOfErrors) {
  const std::string region = "{region: {min: [-4.6, -3.0], max: [-3.4, -2.0]}, on: floor}";
  const std::string base = meta(example("world.yaml"));
  expectError(replaced(base, "goal: " + region, "goal: {any-of: [{name: a, at: {region: {min: [1, 0], max: [0, 1]}}}]}"),
              "goal: {any-of", "every option of any-of is an empty region");
  expectError(replaced(base, "goal: " + region, "goal: {any-of: [{name: a, at: any}, {name: a, at: any}]}"),
              "goal: {any-of", "duplicate goal option 'a'");
  expectError(replaced(base, "goal: " + region, "goal: {any-of: []}"), "goal: {any-of", "at least one option");
}

TEST(Generate, UnknownKey) {
  std::string text = meta(example("world.yaml")) + "extra: 1\n";
  expectError(text, "extra:", "extra");
}

}  // namespace
}  // namespace asymov::io

namespace asymov::io {
namespace {

// Objects that rest on objects (examples/panda-stack, block-c starting on block-a) get the
// stacking domain: what each object position rests on, which objects are clear at first, and
// out of the way on the static world only.
TEST(Generate, StackingProblemsSayWhatRestsOnWhat) {
  const GeneratedProblem g =
      generateBasicProblem(std::string(ASYMOV_SOURCE_DIR) + "/examples/panda-stack/meta.yaml");
  EXPECT_NE(g.domain.find("(define (domain asymov-stack)"), std::string::npos);
  EXPECT_NE(g.domain.find("(:action pick-from"), std::string::npos);
  EXPECT_NE(g.problem.find("(:domain asymov-stack)"), std::string::npos);
  auto has = [&](const std::string& fact) { return g.problem.find(fact) != std::string::npos; };
  EXPECT_TRUE(has("(under block-c-start block-a)"));
  EXPECT_TRUE(has("(under block-b-goal block-a)"));
  EXPECT_TRUE(has("(under block-c-goal block-b)"));
  EXPECT_TRUE(has("(on-static block-a-start)"));
  EXPECT_TRUE(has("(on-static block-a-goal)"));
  EXPECT_TRUE(has("(on-static block-c-aside)"));
  EXPECT_TRUE(has("(clear block-b)"));
  EXPECT_TRUE(has("(clear block-c)"));
  EXPECT_FALSE(has("(clear block-a)"));  // block-c rests on it
  EXPECT_NE(g.links.find("{name: block-c-aside, entity: block-c, road: placement, at: {on: [table/top]}}"),
            std::string::npos);
  EXPECT_EQ(g.domain, stackDomainText());
  EXPECT_EQ(g.domain.find("may-rest-on"), std::string::npos);  // no never-on: no rule
  // Without stacking, the basic domain as before.
  const GeneratedProblem basic =
      generateBasicProblem(std::string(ASYMOV_SOURCE_DIR) + "/examples/panda-table/meta.yaml");
  EXPECT_EQ(basic.domain, basicDomainText());
  EXPECT_EQ(basic.problem.find("(clear"), std::string::npos);
}

// `never-on` (Hanoi's rule) and `aside`: place-on needs (may-rest-on o u), stated for every pair
// but the forbidden; `aside` replaces the default out-of-the-way position, `false` drops it.
TEST(Generate, NeverOnAndAside) {
  const std::string stack = std::string(ASYMOV_SOURCE_DIR) + "/examples/panda-stack/";
  std::string text = readText(stack + "meta.yaml");
  text = replaced(text, "world: world.yaml", "world: " + stack + "world.yaml");
  text = replaced(text, "    goal: {on: block-a}\n", "    goal: {on: block-a}\n    never-on: [block-c]\n    aside: false\n");
  text = replaced(text, "    goal: {on: block-b}\n",
                  "    goal: {on: block-b}\n    aside: {region: {min: [0.3, -0.3], max: [0.4, -0.2]}, on: table}\n");
  TempDir dir;
  const GeneratedProblem g = generateBasicProblem(dir.write("meta.yaml", text));
  EXPECT_NE(g.domain.find("(may-rest-on ?o ?u - obj)"), std::string::npos);
  EXPECT_NE(g.domain.find("(under ?po ?u) (clear ?u) (may-rest-on ?o ?u)"), std::string::npos);
  auto has = [&](const std::string& fact) { return g.problem.find(fact) != std::string::npos; };
  EXPECT_TRUE(has("(may-rest-on block-b block-a)"));
  EXPECT_TRUE(has("(may-rest-on block-c block-b)"));
  EXPECT_TRUE(has("(may-rest-on block-a block-c)"));
  EXPECT_FALSE(has("(may-rest-on block-b block-c)"));  // never-on
  EXPECT_FALSE(has("block-b-aside"));                   // aside: false
  EXPECT_NE(g.links.find("{name: block-c-aside, entity: block-c, road: placement, at: {region: {min: [0.3, -0.3], "
                         "max: [0.4, -0.2]}, on: table}}"),
            std::string::npos)
      << g.links;
  // Errors, at their line.
  const std::string good = replaced(text, "    never-on: [block-c]\n", "");
  expectError(replaced(good, "    aside: false\n", "    never-on: [block-z]\n"), "never-on: [block-z]",
              "never-on: 'block-z' is not an object of this meta file");
  expectError(replaced(good, "    aside: false\n", "    never-on: [block-b]\n"), "never-on: [block-b]",
              "never-on: 'block-b' names itself");
  expectError(replaced(good, "    aside: false\n", "    aside: 3\n"), "aside: 3", "aside: an `at` map");
}

}  // namespace
}  // namespace asymov::io
