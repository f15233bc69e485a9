#include "cli/planner_options.hpp"

#include <gtest/gtest.h>
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace asymov::cli {
namespace {

// Parses `args` (without the program name) as a command with the planner options of `command`.
PlannerCommandOptions parse(PlannerCommand command, std::vector<std::string> args, std::size_t staticDefault = 0) {
  CLI::App app;
  PlannerCommandOptions o;
  o.staticLearning = staticDefault;
  addPlannerOptions(app, o, command);
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  app.parse(args);
  return o;
}

TEST(PlannerOptions, SolveAndBenchMapTheSameOptionsToTheSamePlannerOptions) {
  const std::vector<std::string> shared{"--seed",
                                        "7",
                                        "--time-limit",
                                        "12",
                                        "--step-limit",
                                        "300",
                                        "--strategy",
                                        "uniform",
                                        "--static",
                                        "40",
                                        "--resolution",
                                        "0.05",
                                        "--fine-resolution",
                                        "0.02",
                                        "--prm-steps",
                                        "30",
                                        "--connection-distance",
                                        "4.5",
                                        "--certify"};
  const hybrid::PlannerOptions solve = toPlannerOptions(parse(PlannerCommand::kSolve, shared));
  const hybrid::PlannerOptions bench = toPlannerOptions(parse(PlannerCommand::kBench, shared, 120));
  for (const hybrid::PlannerOptions* p : {&solve, &bench}) {
    EXPECT_EQ(p->seed, 7u);
    EXPECT_EQ(p->timeLimit, 12.0);
    EXPECT_EQ(p->stepLimit, 300u);
    EXPECT_EQ(p->strategy, hybrid::Strategy::kUniform);
    EXPECT_FALSE(p->learning);
    EXPECT_EQ(p->staticLearning, 40u);
    EXPECT_EQ(p->geometry.resolution, 0.05);
    EXPECT_EQ(p->geometry.fineResolution, 0.02);
    EXPECT_EQ(p->geometry.prmStepsPerLearning, 30u);
    EXPECT_EQ(p->geometry.maxConnectionDistance, 4.5);
    EXPECT_TRUE(p->geometry.certify);
  }
}

TEST(PlannerOptions, DefaultsAreThePlannersOwn) {
  const hybrid::PlannerOptions p = toPlannerOptions(parse(PlannerCommand::kSolve, {}));
  const hybrid::PlannerOptions d;
  EXPECT_EQ(p.seed, d.seed);
  EXPECT_EQ(p.timeLimit, d.timeLimit);
  EXPECT_EQ(p.heuristic, d.heuristic);
  EXPECT_EQ(p.strategy, d.strategy);
  EXPECT_EQ(p.learning, d.learning);
  EXPECT_EQ(p.geometry.resolution, d.geometry.resolution);
  EXPECT_EQ(p.geometry.fineResolution, d.geometry.fineResolution);
  EXPECT_EQ(p.geometry.certify, d.geometry.certify);
  EXPECT_EQ(p.geometry.prmStepsPerLearning, d.geometry.prmStepsPerLearning);
  EXPECT_EQ(p.geometry.maxConnectionDistance, d.geometry.maxConnectionDistance);
}

TEST(PlannerOptions, SolveTakesTheHeuristicByNameAndBenchFromItsConfigurations) {
  EXPECT_EQ(toPlannerOptions(parse(PlannerCommand::kSolve, {"--heuristic", "none"})).heuristic,
            hybrid::HeuristicMode::kNone);
  EXPECT_THROW(parse(PlannerCommand::kSolve, {"--heuristic", "greedy"}), CLI::ValidationError);
  EXPECT_THROW(parse(PlannerCommand::kBench, {"--heuristic", "none"}), CLI::ExtrasError);
  try {
    parse(PlannerCommand::kSolve, {"--strategy", "random"});
    FAIL() << "no exception";
  } catch (const CLI::ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown learning strategy \"random\" (expected one of: plan, uniform, auto)"),
              std::string::npos)
        << e.what();
  }
  PlannerCommandOptions o;
  o.heuristic = "greedy";
  EXPECT_THROW(toPlannerOptions(o), std::invalid_argument);
}

TEST(PlannerOptions, BenchStaticIsPositiveAndStaticLearningIsItsDeprecatedName) {
  EXPECT_EQ(parse(PlannerCommand::kBench, {}, 120).staticLearning, 120u);
  EXPECT_THROW(parse(PlannerCommand::kBench, {"--static", "0"}, 120), CLI::ValidationError);
  EXPECT_EQ(parse(PlannerCommand::kSolve, {"--static", "0"}).staticLearning, 0u);  // solve: learn in the search
  ::testing::internal::CaptureStderr();
  const PlannerCommandOptions old = parse(PlannerCommand::kBench, {"--static-learning", "30"}, 120);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(old.staticLearning, 30u);
  EXPECT_EQ(err, "warning: --static-learning is deprecated; use --static 30\n");
  EXPECT_THROW(parse(PlannerCommand::kBench, {"--static-learning", "30", "--static", "40"}, 120), CLI::ExcludesError);
  EXPECT_THROW(parse(PlannerCommand::kSolve, {"--static-learning", "30"}), CLI::ExtrasError);
}

}  // namespace
}  // namespace asymov::cli
