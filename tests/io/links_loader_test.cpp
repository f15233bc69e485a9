#include "io/links_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "pddl/parser.hpp"
#include "support/temp_dir.hpp"

namespace asymov::io {
namespace {

using asymov::testing::TempDir;

std::string example(const std::string& name) { return std::string(ASYMOV_SOURCE_DIR) + "/examples/forklifts/" + name; }

int lineOf(const std::string& text, const std::string& marker) {
  auto pos = text.find(marker);
  EXPECT_NE(pos, std::string::npos) << "marker not found: " << marker;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "not found: " << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

// A small consistent problem on the example world: forklift-1 brings the flat-box to a region.
const char* kDomain = R"((define (domain tiny)
  (:requirements :strips :typing)
  (:types robot position road-type pos-type door - object obj - robot)
  (:constants transit transfer grasp-placement placement - road-type init goal - pos-type)
  (:predicates (compose ?r - robot ?o - obj ?c - robot)
               (belongs-to ?p - position ?r - robot ?t - road-type)
               (is-specific-pos ?p - position ?t - pos-type)
               (path ?a ?b - position) (connection ?a ?b - position)
               (on ?r - robot ?p - position) (door-open ?d - door))
  (:action goto :parameters (?r - robot ?a ?b - position)
    :precondition (and (on ?r ?a) (path ?a ?b)) :effect (and (not (on ?r ?a)) (on ?r ?b))))
)";

const char* kProblem = R"((define (problem tiny-1) (:domain tiny)
  (:objects forklift-1 f1-box - robot flat-box - obj door-1 - door
            f1-start f1-at-box f1-box-carry box-start box-goal - position)
  (:init (compose forklift-1 flat-box f1-box)
         (belongs-to f1-start forklift-1 transit)
         (belongs-to f1-at-box forklift-1 grasp-placement)
         (belongs-to f1-box-carry f1-box transfer)
         (belongs-to box-start flat-box placement)
         (belongs-to box-goal flat-box placement)
         (is-specific-pos f1-start init) (is-specific-pos box-start init)
         (on forklift-1 f1-start) (on flat-box box-start))
  (:goal (on flat-box box-goal)))
)";

const char* kLinks = R"(asymov_links: 1
world: WORLD
domain: tiny-domain.pddl
problem: tiny-problem.pddl
entities:
  forklift-1: forklift-1
compositions:
  - {name: f1-box, robot: forklift-1, object: flat-box, grasps: [end-a]}
positions:
  - {name: f1-start, entity: forklift-1, road: transit, at: initial}
  - {name: f1-at-box, entity: forklift-1, road: grasp-placement, at: {grasp-placement: flat-box}}
  - {name: f1-box-carry, entity: f1-box, road: transfer, at: any}
  - {name: box-start, entity: flat-box, road: placement, at: initial}
  - name: box-goal
    entity: flat-box
    road: placement
    at: {region: {min: [-4.6, -3.0], max: [-3.4, -2.0]}, on: floor}
effects:
  - {fact: (door-open door-1), obstacle: table, present-while: false}
)";

class LinksLoader : public ::testing::Test {
 protected:
  // Writes the three files (after the replacements) and loads them; returns the error message
  // and line, or an empty message when the load succeeds.
  struct Outcome {
    std::string message;
    std::string file;
    int line = 0;
  };
  Outcome load(const std::string& links, const std::string& problem = kProblem, const std::string& domain = kDomain) {
    dir_.write("tiny-domain.pddl", domain);
    dir_.write("tiny-problem.pddl", problem);
    std::string text = links;
    if (auto pos = text.find("WORLD"); pos != std::string::npos) text.replace(pos, 5, example("world.yaml"));
    auto file = dir_.write("tiny.links.yaml", text);
    try {
      auto p = loadLinkedProblem(file);
      loaded_ = std::make_unique<LinkedProblem>(std::move(p));
    } catch (const InputError& e) {
      return {e.what(), e.where().file, e.where().line};
    }
    return {};
  }
  // Expects a links-file error containing `text` on the line of `marker` in the links text.
  void expectLinksError(const std::string& links, const std::string& marker, const std::string& text,
                        const std::string& problem = kProblem) {
    Outcome o = load(links, problem);
    ASSERT_FALSE(o.message.empty()) << "expected an error about: " << text;
    EXPECT_NE(o.message.find(text), std::string::npos) << o.message;
    EXPECT_NE(o.file.find("tiny.links.yaml"), std::string::npos) << o.message;
    EXPECT_EQ(o.line, lineOf(links, marker)) << o.message;
  }
  void expectProblemError(const std::string& problem, const std::string& marker, const std::string& text,
                          const std::string& links = kLinks) {
    Outcome o = load(links, problem);
    ASSERT_FALSE(o.message.empty()) << "expected an error about: " << text;
    EXPECT_NE(o.message.find(text), std::string::npos) << o.message;
    EXPECT_NE(o.file.find("tiny-problem.pddl"), std::string::npos) << o.message;
    EXPECT_EQ(o.line, lineOf(problem, marker)) << o.message;
  }
  TempDir dir_;
  std::unique_ptr<LinkedProblem> loaded_;
};

TEST_F(LinksLoader, LoadsTheTinyProblemAndResolvesNames) {
  ASSERT_EQ(load(kLinks).message, "");
  const Links& links = loaded_->links;
  const auto& world = *loaded_->world;
  const LinksComposition* c = links.findComposition("f1-box");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->robotId, *world.findRobot("forklift-1"));
  EXPECT_EQ(c->objectId, *world.findRobot("flat-box"));
  ASSERT_EQ(c->grasps.size(), 1u);
  EXPECT_EQ(world.grasps(c->objectId)[static_cast<std::size_t>(c->grasps[0])].name, "end-a");
  const LinksEntity* comp = links.findEntity("f1-box");
  ASSERT_NE(comp, nullptr);
  EXPECT_EQ(comp->kind, EntityKind::kComposition);
  const LinksEntity* box = links.findEntity("flat-box");  // implicit: same name in the world
  ASSERT_NE(box, nullptr);
  EXPECT_EQ(box->kind, EntityKind::kObject);
  const LinksPosition* goal = links.findPosition("box-goal");
  ASSERT_NE(goal, nullptr);
  EXPECT_EQ(goal->at.kind, PositionSpec::Kind::kRegion);
  ASSERT_EQ(goal->at.surfaces.size(), 1u);
  EXPECT_EQ(world.surfaces()[static_cast<std::size_t>(goal->at.surfaces[0])].name, "floor/top");
  EXPECT_TRUE(goal->at.region->contains(-4.0, -2.5, 3.0));
  EXPECT_FALSE(goal->at.region->contains(-3.0, -2.5, 0.0));
  ASSERT_EQ(links.effects.size(), 1u);
  EXPECT_EQ(links.effects[0].fact(), "(door-open door-1)");
  EXPECT_TRUE(links.effects[0].staticBody.has_value());
  EXPECT_FALSE(links.effects[0].presentWhile);
}

TEST_F(LinksLoader, LoadsEveryExample) {
  for (const char* name :
       {"problem1", "problem1-window-closed", "problem1-big-box-fixed", "problem1-unreachable", "problem2"}) {
    SCOPED_TRACE(name);
    LinkedProblem p = loadLinkedProblem(example(std::string(name) + ".links.yaml"));
    EXPECT_FALSE(p.links.positions.empty());
    for (const auto& pos : p.links.positions) EXPECT_NE(p.links.findEntity(pos.entity), nullptr);
  }
  LinkedProblem p2 = loadLinkedProblem(example("problem2.links.yaml"));
  ASSERT_EQ(p2.links.effects.size(), 1u);
  // The door is an object of the world (nobody can grasp it): the hybrid planner switches
  // objects on and off, not static bodies.
  EXPECT_EQ(p2.links.effects[0].object, p2.world->findRobot("door-1"));
  EXPECT_FALSE(p2.links.effects[0].staticBody.has_value());
  LinkedProblem fixed = loadLinkedProblem(example("problem1-big-box-fixed.links.yaml"));
  for (const auto& c : fixed.links.compositions) EXPECT_NE(c.object, "big-box");
}

TEST_F(LinksLoader, UnknownKeyIsAnError) {
  std::string links = replaced(kLinks, "effects:", "effect:");
  expectLinksError(links, "effect:", "effect");
}

TEST_F(LinksLoader, UnsupportedVersion) {
  std::string links = replaced(kLinks, "asymov_links: 1", "asymov_links: 2");
  Outcome o = load(links);
  EXPECT_NE(o.message.find("version 2"), std::string::npos) << o.message;
  EXPECT_EQ(o.line, 1);
}

TEST_F(LinksLoader, MissingWorldFile) {
  std::string links = replaced(kLinks, "world: WORLD", "world: nowhere.yaml");
  Outcome o = load(links);
  EXPECT_NE(o.message.find("world file not found"), std::string::npos) << o.message;
  EXPECT_EQ(o.line, 2);
}

TEST_F(LinksLoader, EntityMappedToUnknownRobot) {
  std::string links = replaced(kLinks, "forklift-1: forklift-1", "forklift-1: forklift-9");
  expectLinksError(links, "forklift-1: forklift-9", "no robot named 'forklift-9'");
}

TEST_F(LinksLoader, EntityMappedToAnObject) {
  std::string links = replaced(kLinks, "forklift-1: forklift-1", "forklift-1: big-box");
  expectLinksError(links, "forklift-1: big-box", "mapped to the world object 'big-box'");
}

TEST_F(LinksLoader, PddlRobotMissingFromTheWorld) {
  std::string problem = replaced(kProblem, "forklift-1 f1-box - robot", "forklift-1 forklift-7 f1-box - robot");
  expectProblemError(problem, "forklift-7", "no robot named 'forklift-7'");
}

TEST_F(LinksLoader, CompositionOfUnknownObject) {
  std::string links = replaced(kLinks, "object: flat-box, grasps", "object: crate, grasps");
  expectLinksError(links, "name: f1-box, robot", "'crate' is not an object");
}

TEST_F(LinksLoader, CompositionWithUnknownGrasp) {
  std::string links = replaced(kLinks, "grasps: [end-a]", "grasps: [handle]");
  expectLinksError(links, "name: f1-box, robot", "no grasp named 'handle'");
}

TEST_F(LinksLoader, CompositionNotInTheProblem) {
  std::string problem = replaced(kProblem, "(compose forklift-1 flat-box f1-box)", "");
  expectLinksError(kLinks, "name: f1-box, robot", "lacks the fact (compose forklift-1 flat-box f1-box)", problem);
}

TEST_F(LinksLoader, ComposeFactWithoutComposition) {
  std::string problem = replaced(kProblem, "f1-box - robot", "f1-box f1-big - robot");
  problem = replaced(problem, "(compose forklift-1 flat-box f1-box)",
                     "(compose forklift-1 flat-box f1-box)\n         (compose forklift-1 flat-box f1-big)");
  // f1-big is a PDDL robot with no world robot: reported first, at its declaration.
  expectProblemError(problem, "f1-big - robot", "no robot named 'f1-big'");
  std::string links = replaced(kLinks, "entities:\n", "entities:\n  f1-big: forklift-1\n");
  expectProblemError(problem, "(compose forklift-1 flat-box f1-big)", "is not a composition of the links file", links);
}

TEST_F(LinksLoader, PositionOfUnknownEntity) {
  std::string links = replaced(kLinks, "{name: f1-box-carry, entity: f1-box,", "{name: f1-box-carry, entity: f2-box,");
  expectLinksError(links, "{name: f1-box-carry", "unknown entity 'f2-box'");
}

TEST_F(LinksLoader, TransferForARobotAlone) {
  std::string links = replaced(kLinks, "{name: f1-start, entity: forklift-1, road: transit",
                               "{name: f1-start, entity: forklift-1, road: transfer");
  expectLinksError(links, "{name: f1-start", "road transfer does not fit robot 'forklift-1'");
}

TEST_F(LinksLoader, PlacementForARobot) {
  std::string links = replaced(kLinks, "{name: f1-start, entity: forklift-1, road: transit",
                               "{name: f1-start, entity: forklift-1, road: placement");
  expectLinksError(links, "{name: f1-start", "road placement does not fit robot");
}

TEST_F(LinksLoader, UnknownRoadType) {
  std::string links = replaced(kLinks, "road: transit", "road: highway");
  expectLinksError(links, "road: highway", "unknown road type 'highway'");
}

TEST_F(LinksLoader, ConfigurationInCollision) {
  // forklift-1 inside the middle wall.
  std::string links = replaced(kLinks, "  - name: box-goal\n",
                               "  - {name: f1-inside, entity: forklift-1, road: transit,\n"
                               "     at: {configuration: {base: [0, 0, 0], lift: 0}}}\n  - name: box-goal\n");
  std::string problem = replaced(kProblem, "box-goal - position", "box-goal f1-inside - position");
  problem = replaced(problem, "(on forklift-1 f1-start)",
                     "(on forklift-1 f1-start) (belongs-to f1-inside forklift-1 transit)");
  expectLinksError(links, "at: {configuration", "in collision", problem);
  Outcome o = load(links, problem);
  EXPECT_NE(o.message.find("wall"), std::string::npos) << o.message;
}

TEST_F(LinksLoader, ConfigurationOutOfLimits) {
  std::string links = replaced(kLinks, "  - name: box-goal\n",
                               "  - {name: f1-high, entity: forklift-1, road: transit,\n"
                               "     at: {configuration: {base: [-5, 0, 0], lift: 2.5}}}\n  - name: box-goal\n");
  std::string problem = replaced(kProblem, "box-goal - position", "box-goal f1-high - position");
  problem =
      replaced(problem, "(on forklift-1 f1-start)", "(on forklift-1 f1-start) (belongs-to f1-high forklift-1 transit)");
  expectLinksError(links, "lift: 2.5", "outside its limits", problem);
}

TEST_F(LinksLoader, ObjectPoseInCollision) {
  std::string links = replaced(kLinks, "at: {region: {min: [-4.6, -3.0], max: [-3.4, -2.0]}, on: floor}",
                               "at: {pose: {xyz: [-6.6, 0.6, 0]}, tolerance: 0.05}");
  expectLinksError(links, "at: {pose", "the pose is in collision");
}

TEST_F(LinksLoader, PositionWithoutPddlObject) {
  std::string links =
      replaced(kLinks, "  - name: box-goal\n",
               "  - {name: box-extra, entity: flat-box, road: placement, at: any}\n  - name: box-goal\n");
  expectLinksError(links, "{name: box-extra", "not a PDDL object of type position");
}

TEST_F(LinksLoader, PddlPositionMissingFromTheLinks) {
  std::string problem = replaced(kProblem, "box-goal - position", "box-goal box-lost - position");
  expectProblemError(problem, "box-lost", "'box-lost' has no entry in the links file");
}

TEST_F(LinksLoader, BelongsToContradictsTheLinks) {
  std::string problem =
      replaced(kProblem, "(belongs-to box-goal flat-box placement)", "(belongs-to box-goal forklift-1 placement)");
  expectProblemError(problem, "belongs-to box-goal forklift-1", "contradicts the links file");
}

TEST_F(LinksLoader, BelongsToMissing) {
  std::string problem = replaced(kProblem, "(belongs-to box-goal flat-box placement)", "");
  expectLinksError(kLinks, "  - name: box-goal", "lacks the fact (belongs-to box-goal flat-box placement)", problem);
}

TEST_F(LinksLoader, SpecificInitNotInitial) {
  std::string problem = replaced(kProblem, "(is-specific-pos box-start init)",
                                 "(is-specific-pos box-start init) (is-specific-pos box-goal init)");
  expectProblemError(problem, "(is-specific-pos box-goal init)", "is not `at: initial`");
}

TEST_F(LinksLoader, InitialPositionWithoutSpecificFact) {
  std::string problem = replaced(kProblem, "(is-specific-pos box-start init)", "");
  expectLinksError(kLinks, "{name: box-start", "lacks the fact (is-specific-pos box-start init)", problem);
}

TEST_F(LinksLoader, InitialOnFactOutsideItsRegion) {
  // The flat-box starts in room B, not in the goal region.
  std::string problem = replaced(kProblem, "(on flat-box box-start)", "(on flat-box box-goal)");
  expectProblemError(problem, "(on flat-box box-goal)", "is not in position 'box-goal'");
}

TEST_F(LinksLoader, EffectOnUnknownPredicate) {
  std::string links = replaced(kLinks, "fact: (door-open door-1)", "fact: (door-unlocked door-1)");
  expectLinksError(links, "fact: (door-unlocked", "no predicate 'door-unlocked'");
}

TEST_F(LinksLoader, EffectOnUnknownObstacle) {
  std::string links = replaced(kLinks, "obstacle: table", "obstacle: sofa");
  expectLinksError(links, "fact: (door-open", "obstacle 'sofa'");
}

TEST_F(LinksLoader, GraspPlacementWithoutComposition) {
  std::string links = replaced(kLinks, "at: {grasp-placement: flat-box}", "at: {grasp-placement: big-box}");
  std::string problem = replaced(kProblem, "flat-box - obj", "flat-box big-box - obj");
  expectLinksError(links, "at: {grasp-placement: big-box}", "no composition of robot 'forklift-1' and object 'big-box'",
                   problem);
}

TEST_F(LinksLoader, DomainWithAFixedPredicateOfTheWrongArity) {
  std::string domain = replaced(kDomain, "(connection ?a ?b - position)", "(connection ?a ?b ?c - position)");
  Outcome o = load(kLinks, kProblem, domain);
  EXPECT_NE(o.message.find("the fixed predicate connection takes 2 arguments, not 3"), std::string::npos) << o.message;
  EXPECT_NE(o.file.find("tiny-domain.pddl"), std::string::npos);
  EXPECT_EQ(o.line, lineOf(domain, "connection ?a ?b ?c"));
}

}  // namespace
}  // namespace asymov::io
