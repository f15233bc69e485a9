// asymov validate-plan DOMAIN PROBLEM PLAN: our own plan validator.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "cli/verbosity.hpp"
#include "core/error.hpp"
#include "pddl/parser.hpp"
#include "task/validator.hpp"

namespace asymov::cli {
namespace {

struct ValidateOptions {
  std::string domain, problem, plan;
};

void addValidatePlanCommand(CLI::App& app, int& exitCode) {
  auto opts = std::make_shared<ValidateOptions>();
  CLI::App* cmd =
      app.add_subcommand("validate-plan",
                         "Check a plan against a PDDL domain and problem: applies it step by step and says which "
                         "step fails and why, or that the goal does not hold at the end, or the plan's cost.\n"
                         "Exit code 0 when valid, 12 when invalid, 3 on an input error.");
  cmd->add_option("domain", opts->domain, "PDDL domain file")->required();
  cmd->add_option("problem", opts->problem, "PDDL problem file")->required();
  cmd->add_option("plan", opts->plan, "plan file, one (action arg ...) a line")->required();
  addVerbosityOptions(*cmd);
  cmd->callback([opts, &exitCode] {
    const pddl::Domain domain = pddl::parseDomainFile(opts->domain);
    const pddl::Problem problem = pddl::parseProblemFile(opts->problem, domain);
    const std::vector<task::PlanStep> plan = task::parsePlanFile(opts->plan);
    const task::ValidationResult result = task::validatePlan(domain, problem, plan);
    fmt::print("{}\n", result.summary(plan));
    exitCode = toInt(result.valid ? ExitCode::kSuccess : ExitCode::kPlanInvalid);
  });
}

const Registration registration{"validate-plan", &addValidatePlanCommand};

}  // namespace
}  // namespace asymov::cli
