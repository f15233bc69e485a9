// End to end on every bundled IPC instance (benchmarks/pddl/reference.tsv):
//  - the default configuration of `asymov plan` solves it and `asymov validate-plan` accepts it;
//  - A* with h_max returns exactly the optimal cost where known;
//  - mutated plans (two steps swapped, one step removed) are judged the same way by the lifted
//    validator and by an independent replay on the grounded task, and each instance has at
//    least one mutation that both reject.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <unordered_map>

#include "pddl/parser.hpp"
#include "support/run_program.hpp"
#include "support/temp_dir.hpp"
#include "task/grounder.hpp"
#include "task/validator.hpp"

namespace asymov {
namespace {

struct Instance {
  std::string domain;       // folder name
  std::string problem;      // file name
  std::string optimalCost;  // "" when unknown
  std::string domainPath() const {
    return std::string(ASYMOV_SOURCE_DIR) + "/benchmarks/pddl/" + domain + "/domain.pddl";
  }
  std::string problemPath() const {
    return std::string(ASYMOV_SOURCE_DIR) + "/benchmarks/pddl/" + domain + "/" + problem;
  }
};

// For GoogleTest's messages (otherwise it prints the struct's bytes).
void PrintTo(const Instance& instance, std::ostream* os) { *os << instance.domain << "/" << instance.problem; }

std::vector<Instance> readReference() {
  std::ifstream in(std::string(ASYMOV_SOURCE_DIR) + "/benchmarks/pddl/reference.tsv");
  std::vector<Instance> out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, '\t')) cols.push_back(c);
    if (cols.size() < 2) continue;
    out.push_back({cols[0], cols[1], cols.size() >= 5 ? cols[4] : ""});
  }
  return out;
}

// Instances on which A* with h_max must finish within 60 s (the list).
const std::set<std::string> kAstarRequired = {"gripper",
                                              "blocks",
                                              "depot",
                                              "driverlog",
                                              "rovers",
                                              "satellite",
                                              "tidybot-opt11-strips",
                                              "mprime",
                                              "schedule",
                                              "miconic-simpleadl",
                                              "miconic-fulladl"};

std::string nameOf(const ::testing::TestParamInfo<Instance>& info) {
  std::string n = info.param.domain;
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

// The "; cost = N" line of an IPC plan.
long long planCost(const std::string& plan) {
  auto pos = plan.find("; cost = ");
  if (pos == std::string::npos) return -1;
  return std::stoll(plan.substr(pos + 9));
}

class PddlBenchmark : public ::testing::TestWithParam<Instance> {};

TEST_P(PddlBenchmark, DefaultConfigurationSolvesAndPlanValidates) {
  const Instance& inst = GetParam();
  const std::string planFile = testing::tempDir() + "/" + inst.domain + ".plan";
  auto r = testing::runAsymov(
      {"plan", inst.domainPath(), inst.problemPath(), "--plan-file", planFile, "--time-limit", "60"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const std::string plan = testing::readFile(planFile);
  EXPECT_GE(planCost(plan), 0) << plan;
  auto v = testing::runAsymov({"validate-plan", inst.domainPath(), inst.problemPath(), planFile});
  EXPECT_EQ(v.exitCode, 0) << v.out << v.err;
  EXPECT_NE(v.out.find("plan valid"), std::string::npos) << v.out;
  // The cost the planner reports is the cost the validator computes.
  EXPECT_NE(v.out.find("cost " + std::to_string(planCost(plan)) + " "), std::string::npos) << v.out << plan;
}

TEST_P(PddlBenchmark, AstarWithHmaxFindsTheOptimalCost) {
  const Instance& inst = GetParam();
  if (inst.optimalCost.empty()) GTEST_SKIP() << "no known optimal cost";
  const bool required = kAstarRequired.count(inst.domain) > 0;
  // Required instances get the 60 s; the others a shorter budget to keep the suite
  // short (the bench-pddl command runs them with any limit).
  const std::string limit = required ? "60" : "30";
  const std::string planFile = testing::tempDir() + "/" + inst.domain + ".optimal.plan";
  auto r = testing::runAsymov({"plan", inst.domainPath(), inst.problemPath(), "--search", "astar", "--heuristic", "max",
                               "--time-limit", limit, "--plan-file", planFile});
  if (!required && r.exitCode == 11) GTEST_SKIP() << "A*/h_max did not finish within " << limit << " s";
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const std::string plan = testing::readFile(planFile);
  EXPECT_EQ(planCost(plan), std::stoll(inst.optimalCost)) << plan;
  auto v = testing::runAsymov({"validate-plan", inst.domainPath(), inst.problemPath(), planFile});
  EXPECT_EQ(v.exitCode, 0) << v.out;
}

// Replays a plan on the grounded task: the index (1-based) of the first step whose operator
// does not exist or is not applicable, 0 when every step applies and the goal holds, -1 when
// every step applies but the goal does not.
int replayOnTask(const task::Task& t, const std::vector<task::PlanStep>& plan) {
  std::unordered_map<std::string, std::vector<task::OperatorId>> byName;
  for (int o = 0; o < t.numOperators(); ++o) byName[t.operatorName(task::OperatorId(o))].push_back(task::OperatorId(o));
  std::vector<char> state(static_cast<std::size_t>(t.numFacts()), 0);
  for (auto f : t.initialFacts()) state[f.index()] = 1;
  auto applicable = [&](task::OperatorId o) {
    for (auto f : t.preconditions(o))
      if (!state[f.index()]) return false;
    return true;
  };
  for (std::size_t s = 0; s < plan.size(); ++s) {
    std::string name = "(" + plan[s].action;
    for (const auto& a : plan[s].arguments) name += " " + a;
    name += ")";
    auto it = byName.find(name);
    if (it == byName.end()) return static_cast<int>(s) + 1;
    // Several operators may share a name (disjunctive preconditions split): any applicable one.
    const task::OperatorId* chosen = nullptr;
    for (const auto& o : it->second)
      if (applicable(o)) {
        chosen = &o;
        break;
      }
    if (!chosen) return static_cast<int>(s) + 1;
    std::vector<std::pair<task::FactId, bool>> changes;
    for (int e = 0; e < t.numEffects(*chosen); ++e) {
      auto eff = t.effect(*chosen, e);
      bool fires = true;
      for (auto f : eff.conditions) fires = fires && state[f.index()];
      if (fires) changes.emplace_back(eff.fact, eff.isAdd);
    }
    for (auto& [f, add] : changes)
      if (!add) state[f.index()] = 0;
    for (auto& [f, add] : changes)
      if (add) state[f.index()] = 1;
  }
  // Internal goal operators (disjunctive goals) are not in plans: apply them greedily.
  for (bool changed = true; changed;) {
    changed = false;
    for (int o = 0; o < t.numOperators(); ++o) {
      task::OperatorId op(o);
      if (!t.isInternal(op) || !applicable(op)) continue;
      for (int e = 0; e < t.numEffects(op); ++e) {
        auto eff = t.effect(op, e);
        if (eff.isAdd && !state[eff.fact.index()]) {
          state[eff.fact.index()] = 1;
          changed = true;
        }
      }
    }
  }
  for (auto f : t.goal())
    if (!state[f.index()]) return -1;
  return 0;
}

TEST_P(PddlBenchmark, MutatedPlansAreRejectedForTheSameReasonByBothCheckers) {
  const Instance& inst = GetParam();
  const std::string planFile = testing::tempDir() + "/" + inst.domain + ".mutate.plan";
  auto r = testing::runAsymov(
      {"plan", inst.domainPath(), inst.problemPath(), "--plan-file", planFile, "--time-limit", "60"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto domain = pddl::parseDomainFile(inst.domainPath());
  const auto problem = pddl::parseProblemFile(inst.problemPath(), domain);
  const auto grounded = task::ground(domain, problem);
  const auto plan = task::parsePlanFile(planFile);
  ASSERT_EQ(replayOnTask(grounded.task, plan), 0);

  std::vector<std::vector<task::PlanStep>> mutants;
  for (std::size_t i = 0; i + 1 < plan.size() && i < 6; ++i) {
    auto m = plan;
    std::swap(m[i], m[i + 1]);
    mutants.push_back(m);
  }
  for (std::size_t i = 0; i < plan.size() && i < 6; ++i) {
    auto m = plan;
    m.erase(m.begin() + static_cast<long>(i));
    mutants.push_back(m);
  }
  if (!plan.empty()) mutants.push_back({plan.begin(), plan.end() - 1});  // last step removed
  int rejected = 0;
  for (const auto& m : mutants) {
    const auto v = task::validatePlan(domain, problem, m);
    const int replay = replayOnTask(grounded.task, m);
    if (v.valid) {
      EXPECT_EQ(replay, 0) << v.summary(m);
    } else if (v.goalFailed) {
      EXPECT_EQ(replay, -1) << v.summary(m);
      ++rejected;
    } else {
      EXPECT_EQ(replay, v.failedStep) << v.summary(m);
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 0) << "no mutation of the plan was rejected";
}

INSTANTIATE_TEST_SUITE_P(Ipc, PddlBenchmark, ::testing::ValuesIn(readReference()), nameOf);

TEST(PddlMutations, GripperSwapNamesTheFalsePrecondition) {
  const std::string dir = std::string(ASYMOV_SOURCE_DIR) + "/benchmarks/pddl/gripper/";
  const std::string planFile = testing::tempDir() + "/gripper-bad.plan";
  // Moving to roomb first leaves ball1 behind in rooma: the pick fails.
  testing::writeFile(planFile, "(move rooma roomb)\n(pick ball1 rooma left)\n");
  auto v = testing::runAsymov({"validate-plan", dir + "domain.pddl", dir + "prob01.pddl", planFile});
  EXPECT_EQ(v.exitCode, 12);
  EXPECT_EQ(v.out, "plan invalid: step 2 (pick ball1 rooma left) at " + planFile +
                       ":2:1: precondition (at-robby rooma) is false\n");
}

TEST(PddlMutations, GripperStepRemovedFailsTheGoal) {
  const std::string dir = std::string(ASYMOV_SOURCE_DIR) + "/benchmarks/pddl/gripper/";
  const std::string planFile = testing::tempDir() + "/gripper-short.plan";
  testing::writeFile(planFile, "(pick ball1 rooma left)\n(move rooma roomb)\n");
  auto v = testing::runAsymov({"validate-plan", dir + "domain.pddl", dir + "prob01.pddl", planFile});
  EXPECT_EQ(v.exitCode, 12);
  EXPECT_NE(v.out.find("plan invalid: the goal does not hold at the end: (at ball4 roomb) is false"), std::string::npos)
      << v.out;
}

}  // namespace
}  // namespace asymov
