// The searches on the bundled IPC instances (benchmarks/pddl): every plan is replayed on the
// grounded Task and checked by the independent lifted validator; A* with h_max must reach the
// optimal costs listed in reference.tsv.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "pddl/parser.hpp"
#include "task/grounder.hpp"
#include "task/plan.hpp"
#include "task/search.hpp"
#include "task/validator.hpp"

namespace asymov::task {
namespace {

struct Instance {
  std::string domain, problem;
  std::int64_t optimal = -1;  // -1: unknown
};

std::vector<Instance> instances() {
  std::ifstream in(std::string(ASYMOV_SOURCE_DIR) + "/benchmarks/pddl/reference.tsv");
  std::vector<Instance> out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::vector<std::string> cols;
    for (std::string c; std::getline(ss, c, '\t');) cols.push_back(c);
    if (cols.size() < 2) continue;
    Instance i{cols[0], cols[1]};
    if (cols.size() >= 5 && !cols[4].empty()) i.optimal = std::stoll(cols[4]);
    out.push_back(i);
  }
  return out;
}

struct Loaded {
  pddl::Domain domain;
  pddl::Problem problem;
  GroundingResult grounding;
};

Loaded load(const Instance& i) {
  const std::string dir = std::string(ASYMOV_SOURCE_DIR) + "/benchmarks/pddl/" + i.domain + "/";
  pddl::Domain d = pddl::parseDomainFile(dir + "domain.pddl");
  pddl::Problem p = pddl::parseProblemFile(dir + i.problem, d);
  GroundingResult g = ground(d, p);
  return {std::move(d), std::move(p), std::move(g)};
}

// Searches are deterministic, so they are bounded by expansions (machine-independent), with a
// generous wall-clock safety net for slow sanitizer builds.
SearchResult solveAndCheck(const Loaded& l, const SearchConfig& c, std::uint64_t expansions) {
  const Task& task = l.grounding.task;
  SearchResult r = runSearch(task, c, StopCondition::stepLimit(expansions) | StopCondition::timeLimit(240));
  EXPECT_EQ(r.status, SearchStatus::kSolved) << describe(c) << ": " << r.reason;
  if (r.status != SearchStatus::kSolved) return r;
  PlanCheck onTask = checkPlan(task, r.plan);
  EXPECT_TRUE(onTask.valid) << describe(c) << ": " << onTask.message;
  const std::string text = formatPlan(task, r.plan);
  const std::vector<PlanStep> steps = parsePlan(text, "plan");
  ValidationResult lifted = validatePlan(l.domain, l.problem, steps);
  EXPECT_TRUE(lifted.valid) << describe(c) << ": " << lifted.summary(steps) << "\n" << text;
  EXPECT_EQ(lifted.cost, r.cost) << describe(c);
  EXPECT_EQ(lifted.generalCost, task.usesActionCosts());
  return r;
}

class BenchmarkSearch : public ::testing::TestWithParam<Instance> {};

TEST_P(BenchmarkSearch, DefaultConfigurationSolvesAndValidates) {
  const Loaded l = load(GetParam());
  ASSERT_TRUE(l.grounding.goalReachable);
  solveAndCheck(l, SearchConfig{}, 100000);
}

TEST_P(BenchmarkSearch, OtherGreedyConfigurationsSolveAndValidate) {
  const Loaded l = load(GetParam());
  SearchConfig eager;
  eager.search = "eager-gbfs";
  solveAndCheck(l, eager, 200000);
  // Enforced hill-climbing crosses plateaus of 60-80 thousand states on termes and barman
  // (2.5 s and 3.2 s in a release build, far longer under sanitizers): not run there.
  if (GetParam().domain != "termes-opt18-strips" && GetParam().domain != "barman-opt11-strips") {
    SearchConfig ehc;
    ehc.search = "ehc";
    solveAndCheck(l, ehc, 200000);
  }
  SearchConfig normal;
  normal.costType = CostType::kNormal;
  solveAndCheck(l, normal, 200000);
  SearchConfig add;
  add.heuristic = "add";
  solveAndCheck(l, add, 200000);
  SearchConfig wastar;
  wastar.search = "wastar";
  wastar.weight = 5;  // lower weights need minutes on childsnack's symmetric plateaus
  wastar.costType = CostType::kNormal;
  solveAndCheck(l, wastar, 200000);
}

std::string instanceName(const ::testing::TestParamInfo<Instance>& info) {
  std::string n = info.param.domain;
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Ipc, BenchmarkSearch, ::testing::ValuesIn(instances()), instanceName);

// A* with h_max on the instances it solves within seconds: the optimal cost.
TEST(BenchmarkSearchOptimal, AStarWithHmaxFindsTheReferenceOptimum) {
  const std::vector<std::string> small{"gripper",
                                       "blocks",
                                       "depot",
                                       "driverlog",
                                       "rovers",
                                       "satellite",
                                       "tidybot-opt11-strips",
                                       "mprime",
                                       "schedule",
                                       "miconic-simpleadl",
                                       "miconic-fulladl",
                                       "storage",
                                       "transport-opt08-strips",
                                       "woodworking-opt08-strips",
                                       "citycar-opt14-adl",
                                       "elevators-opt08-strips"};
  int checked = 0;
  for (const Instance& i : instances()) {
    if (std::find(small.begin(), small.end(), i.domain) == small.end()) continue;
    ASSERT_GE(i.optimal, 0) << i.domain;
    SCOPED_TRACE(i.domain);
    const Loaded l = load(i);
    SearchConfig c;
    c.search = "astar";
    c.heuristic = "max";
    c.costType = CostType::kNormal;
    SearchResult r = solveAndCheck(l, c, 1000000);
    EXPECT_EQ(r.cost, i.optimal);
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(small.size()));
}

}  // namespace
}  // namespace asymov::task
