// Parses every bundled IPC instance (benchmarks/pddl, listed in reference.tsv) and checks the
// counts of what each declares. How long parsing takes is measured by
// `asymov bench-pddl benchmarks/pddl` (the "parse" column), not here.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "pddl/parser.hpp"

namespace asymov::pddl {
namespace {

const std::string kDir = std::string(ASYMOV_SOURCE_DIR) + "/benchmarks/pddl/";

struct Expected {
  std::size_t actions, predicates, types, constants, objects, init, initValues;
  bool minimizeTotalCost;
};

// Domain -> problem file name, from reference.tsv.
std::map<std::string, std::string> referenceProblems() {
  std::ifstream in(kDir + "reference.tsv");
  std::map<std::string, std::string> out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string domain, problem;
    if (std::getline(fields, domain, '\t') && std::getline(fields, problem, '\t')) out[domain] = problem;
  }
  return out;
}

// Counted from the files by an independent script. types: declared names other than "object";
// objects: those of the problem that are not domain constants; init: atoms; initValues: (= ...).
const std::map<std::string, Expected> kExpected = {
    {"gripper", {3, 7, 0, 0, 8, 15, 0, false}},
    {"blocks", {4, 5, 0, 0, 6, 9, 0, false}},
    {"logistics00", {6, 9, 0, 0, 15, 30, 0, false}},
    {"depot", {5, 15, 0, 0, 13, 36, 0, false}},
    {"driverlog", {6, 10, 0, 0, 11, 33, 0, false}},
    {"rovers", {9, 25, 7, 0, 13, 45, 0, false}},
    {"satellite", {5, 12, 0, 0, 12, 17, 0, false}},
    {"storage", {5, 8, 9, 0, 13, 30, 0, false}},
    {"tidybot-opt11-strips", {30, 24, 6, 0, 22, 85, 0, false}},
    {"childsnack-opt14-strips", {6, 13, 6, 1, 31, 38, 0, false}},
    {"mprime", {4, 12, 0, 0, 21, 54, 0, false}},
    {"termes-opt18-strips", {7, 6, 2, 0, 16, 51, 0, false}},
    {"miconic-simpleadl", {3, 6, 2, 0, 9, 22, 0, false}},
    {"miconic-fulladl", {3, 15, 2, 0, 9, 22, 0, false}},
    {"schedule", {9, 11, 8, 14, 12, 28, 0, false}},
    {"assembly", {4, 10, 2, 0, 21, 46, 0, false}},
    {"elevators-opt08-strips", {6, 8, 5, 0, 15, 75, 31, true}},
    {"transport-opt08-strips", {3, 5, 6, 0, 12, 14, 5, true}},
    {"barman-opt11-strips", {12, 15, 9, 0, 19, 30, 1, true}},
    {"woodworking-opt08-strips", {13, 15, 17, 11, 20, 32, 13, true}},
    {"citycar-opt14-adl", {7, 10, 4, 0, 11, 19, 1, true}},
};

TEST(PddlParserBenchmarks, EveryBundledInstanceParsesWithTheExpectedCounts) {
  const auto problems = referenceProblems();
  ASSERT_EQ(problems.size(), 21u);
  for (const auto& [name, problemFile] : problems) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(kExpected.count(name));
    const Expected& e = kExpected.at(name);
    Domain d = parseDomainFile(kDir + name + "/domain.pddl");
    Problem p = parseProblemFile(kDir + name + "/" + problemFile, d);
    EXPECT_EQ(d.actions.size(), e.actions);
    EXPECT_EQ(d.predicates.size(), e.predicates);
    EXPECT_EQ(d.types.size(), e.types);
    EXPECT_EQ(d.constants.size(), e.constants);
    EXPECT_EQ(p.objects.size(), e.objects);
    EXPECT_EQ(p.init.size(), e.init);
    EXPECT_EQ(p.initValues.size(), e.initValues);
    EXPECT_EQ(p.minimizeTotalCost, e.minimizeTotalCost);
    EXPECT_EQ(d.hasRequirement("action-costs"), e.minimizeTotalCost);
    EXPECT_EQ(p.domainName, d.name);
  }
}

// Spot checks of content, beyond counts.
TEST(PddlParserBenchmarks, ContentOfSomeInstances) {
  Domain storage = parseDomainFile(kDir + "storage/domain.pddl");
  EXPECT_EQ(storage.name, "storage-propositional");
  EXPECT_TRUE(storage.isSubtype("storearea", "surface"));  // area is declared under surface too
  EXPECT_TRUE(storage.isSubtype("container", "place"));
  EXPECT_FALSE(storage.isSubtype("crate", "place"));

  Domain elevators = parseDomainFile(kDir + "elevators-opt08-strips/domain.pddl");
  const ActionDecl* up = elevators.findAction("move-up-slow");
  ASSERT_NE(up, nullptr);
  const Effect& inc = up->effect.children.back();
  EXPECT_EQ(inc.kind, Effect::Kind::kIncrease);
  EXPECT_EQ(inc.amount.kind, NumericExpression::Kind::kFunction);
  EXPECT_EQ(inc.amount.function.predicate, "travel-slow");
  Problem ep = parseProblemFile(kDir + "elevators-opt08-strips/p01.pddl", elevators);
  EXPECT_EQ(ep.initValues.front().function.predicate, "travel-slow");
  EXPECT_DOUBLE_EQ(ep.initValues.front().value, 6.0);

  Domain schedule = parseDomainFile(kDir + "schedule/domain.pddl");
  EXPECT_TRUE(schedule.hasRequirement("conditional-effects"));  // implied by :adl
  const ActionDecl* grind = schedule.findAction("do-grind");
  ASSERT_NE(grind, nullptr);
  EXPECT_EQ(grind->effect.children[0].atom.arguments[0].name, "grinder");  // "GRINDER" in the file
}

}  // namespace
}  // namespace asymov::pddl
