// The asymov program's documented exit codes and messages (docs/exit-codes.md), end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/error.hpp"
#include "core/provenance.hpp"
#include "support/run_program.hpp"
#include "support/temp_dir.hpp"

namespace asymov {
namespace {

using testing::runAsymov;
using testing::tempDir;
using testing::writeFile;

const std::string kPddl = std::string(ASYMOV_SOURCE_DIR) + "/benchmarks/pddl/";

std::string write(const std::string& name, const std::string& text) {
  const std::string path = tempDir() + "/" + name;
  writeFile(path, text);
  return path;
}

const char* kTinyDomain =
    "(define (domain tiny)\n"
    "  (:predicates (p ?x) (q))\n"
    "  (:action a :parameters (?y) :precondition (q) :effect (p ?y)))\n";

TEST(CliExitCodes, HelpOnEverySubcommandExitsZero) {
  for (const char* cmd : {"plan", "validate-plan", "bench-pddl"}) {
    auto r = runAsymov({cmd, "--help"});
    EXPECT_EQ(r.exitCode, 0) << cmd;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd << ": " << r.out;
  }
  auto r = runAsymov({"--help"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.out.find("plan"), std::string::npos);
}

// Every ExitCode is in `asymov --help` and has its row in docs/exit-codes.md.
TEST(CliExitCodes, HelpAndDocsListEveryExitCode) {
  const auto help = runAsymov({"--help"});
  ASSERT_EQ(help.exitCode, 0);
  const std::string docs = testing::readFile(std::string(ASYMOV_SOURCE_DIR) + "/docs/exit-codes.md");
  for (const ExitCodeInfo& c : exitCodes()) {
    const std::string number = std::to_string(toInt(c.code));
    EXPECT_NE(help.out.find("\n  " + number + " " + c.name + ": "), std::string::npos) << c.name << "\n" << help.out;
    EXPECT_NE(docs.find("\n| " + number + " | " + c.name + " | "), std::string::npos) << c.name;
  }
}

// -v and -q on every subcommand: -v logs at debug level on stderr, -q and -v together are a
// usage error.
TEST(CliExitCodes, EverySubcommandTakesVerboseAndQuiet) {
  for (const char* cmd :
       {"plan", "validate-plan", "bench-pddl", "check", "generate", "motion", "solve", "bench", "view"}) {
    auto r = runAsymov({cmd, "--help"});
    EXPECT_NE(r.out.find("-v,--verbose"), std::string::npos) << cmd << ": " << r.out;
    EXPECT_NE(r.out.find("-q,--quiet"), std::string::npos) << cmd << ": " << r.out;
  }
  const std::string domain = kPddl + "gripper/domain.pddl", problem = kPddl + "gripper/prob01.pddl";
  auto verbose = runAsymov({"plan", "-v", domain, problem});
  EXPECT_EQ(verbose.exitCode, 0) << verbose.err;
  EXPECT_NE(verbose.err.find("[debug] log level debug"), std::string::npos) << verbose.err;
  auto quiet = runAsymov({"plan", "-q", domain, problem});
  EXPECT_EQ(quiet.exitCode, 0) << quiet.err;
  EXPECT_EQ(quiet.out.find("; expanded"), std::string::npos) << quiet.out;  // -q keeps its meaning: the plan only
  EXPECT_EQ(runAsymov({"plan", "-q", "-v", domain, problem}).exitCode, 2);
}

TEST(CliExitCodes, UsageErrorsExitTwo) {
  EXPECT_EQ(runAsymov({}).exitCode, 2);
  EXPECT_EQ(runAsymov({"no-such-command"}).exitCode, 2);
  EXPECT_EQ(runAsymov({"plan", "only-one-file.pddl"}).exitCode, 2);
  auto r = runAsymov({"plan", "--search", "dfs", "a.pddl", "b.pddl"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--search"), std::string::npos) << r.err;
}

TEST(CliExitCodes, MissingFileIsAnInputErrorNamingIt) {
  auto r = runAsymov({"plan", "/no/such/domain.pddl", kPddl + "gripper/prob01.pddl"});
  EXPECT_EQ(r.exitCode, 3);
  EXPECT_NE(r.err.find("/no/such/domain.pddl: error: cannot open file"), std::string::npos) << r.err;
}

TEST(CliExitCodes, SemanticErrorNamesFileLineAndColumn) {
  const std::string d = write("bad-domain.pddl",
                              "(define (domain x)\n  (:predicates (p ?x))\n"
                              "  (:action a :parameters (?y) :precondition (q ?y) :effect (p ?y)))\n");
  auto r = runAsymov({"plan", d, kPddl + "gripper/prob01.pddl"});
  EXPECT_EQ(r.exitCode, 3);
  EXPECT_EQ(r.err, d + ":3:46: error: unknown predicate 'q'\n");
}

TEST(CliExitCodes, UnsupportedFeatureExitsFour) {
  const std::string d = write("durative.pddl", "(define (domain x)\n  (:requirements :durative-actions))\n");
  auto r = runAsymov({"plan", d, d});
  EXPECT_EQ(r.exitCode, 4);
  EXPECT_NE(r.err.find(d + ":2:18: unsupported: requirement ':durative-actions'"), std::string::npos) << r.err;
}

TEST(CliExitCodes, RelaxedUnreachableGoalIsProvenUnsolvable) {
  const std::string d = write("tiny.pddl", kTinyDomain);
  const std::string p =
      write("tiny-unreachable.pddl", "(define (problem u) (:domain tiny) (:objects o) (:init) (:goal (p o)))\n");
  auto r = runAsymov({"plan", d, p});
  EXPECT_EQ(r.exitCode, 10);
  EXPECT_NE(r.err.find("proven unsolvable: the goal is unreachable even in the delete relaxation: (p o)"),
            std::string::npos)
      << r.err;
}

TEST(CliExitCodes, ExhaustedSearchIsProvenUnsolvable) {
  // (p o) is reachable in the relaxation, but the only way to it deletes what the goal needs.
  const std::string d = write("trap.pddl",
                              "(define (domain trap)\n  (:predicates (p) (q))\n"
                              "  (:action a :parameters () :precondition (q) :effect (and (p) (not (q)))))\n");
  const std::string p =
      write("trap-problem.pddl", "(define (problem t) (:domain trap) (:init (q)) (:goal (and (p) (q))))\n");
  auto r = runAsymov({"plan", d, p});
  EXPECT_EQ(r.exitCode, 10) << r.out << r.err;
  EXPECT_NE(r.err.find("proven unsolvable"), std::string::npos) << r.err;
}

TEST(CliExitCodes, LimitReachedExitsEleven) {
  auto r = runAsymov({"plan", kPddl + "childsnack-opt14-strips/domain.pddl",
                      kPddl + "childsnack-opt14-strips/child-snack_pfile01.pddl", "--search", "astar", "--heuristic",
                      "max", "--expansion-limit", "50"});
  EXPECT_EQ(r.exitCode, 11);
  EXPECT_NE(r.err.find("no plan within the limit: expansion limit (50)"), std::string::npos) << r.err;
}

TEST(CliExitCodes, PlanOutputIsItselfAValidPlanFile) {
  const std::string planFile = tempDir() + "/stdout.plan";
  auto r = runAsymov({"plan", kPddl + "blocks/domain.pddl", kPddl + "blocks/probBLOCKS-6-0.pddl"});
  ASSERT_EQ(r.exitCode, 0);
  EXPECT_NE(r.out.find("; cost = "), std::string::npos);
  EXPECT_NE(r.out.find("; expanded: "), std::string::npos);
  EXPECT_NE(r.out.find("; peak memory: "), std::string::npos);
  writeFile(planFile, r.out);
  auto v = runAsymov({"validate-plan", kPddl + "blocks/domain.pddl", kPddl + "blocks/probBLOCKS-6-0.pddl", planFile});
  EXPECT_EQ(v.exitCode, 0) << v.out;
}

TEST(CliExitCodes, MalformedPlanFileNamesLine) {
  const std::string planFile = write("broken.plan", "(move rooma roomb)\n(pick ball1\n");
  auto v = runAsymov({"validate-plan", kPddl + "gripper/domain.pddl", kPddl + "gripper/prob01.pddl", planFile});
  EXPECT_EQ(v.exitCode, 3);
  EXPECT_EQ(v.err, planFile + ":2:12: error: missing ')' closing the plan step\n");
}

TEST(CliExitCodes, BenchPddlRunsEveryInstanceOfAFolder) {
  // A folder with two instances of one domain.
  const std::string dir = tempDir() + "/bench";
  std::filesystem::create_directories(dir + "/tiny");
  writeFile(dir + "/tiny/domain.pddl", kTinyDomain);
  writeFile(dir + "/tiny/p1.pddl", "(define (problem a) (:domain tiny) (:objects o) (:init (q)) (:goal (p o)))\n");
  writeFile(dir + "/tiny/p2.pddl", "(define (problem b) (:domain tiny) (:objects o) (:init) (:goal (p o)))\n");
  const std::string csv = tempDir() + "/bench.csv";
  auto r = runAsymov({"bench-pddl", dir, "--csv", csv, "--repeat", "2"});
  EXPECT_EQ(r.exitCode, 11) << r.out << r.err;  // p2 is unsolvable
  EXPECT_NE(r.out.find("tiny/p1.pddl"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("solved 1/2"), std::string::npos) << r.out;
  const std::string rows = testing::readFile(csv);
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 1 + 2 * 2) << rows;
  EXPECT_NE(rows.find("tiny/p1.pddl,0,lazy-gbfs,ff,solved,1,"), std::string::npos) << rows;
  EXPECT_NE(rows.find("tiny/p2.pddl,1,lazy-gbfs,ff,unsolvable,-1,"), std::string::npos) << rows;
  // Where the figures come from: the commit and the machine, first line and every row.
  EXPECT_EQ(r.out.rfind("asymov at commit " + std::string(buildCommit()) + " on ", 0), 0u) << r.out;
  EXPECT_NE(rows.find(",peak_rss_mb,commit,machine\n"), std::string::npos) << rows;
  EXPECT_NE(rows.find("," + std::string(buildCommit()) + ",\""), std::string::npos) << rows;
}

}  // namespace
}  // namespace asymov
