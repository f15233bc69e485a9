#include "task/pipeline.hpp"

#include <fmt/core.h>

#include "core/memory.hpp"
#include "core/timer.hpp"
#include "pddl/parser.hpp"
#include "task/grounder.hpp"
#include "task/plan.hpp"

namespace asymov::task {

PipelineResult runPipeline(const std::string& domainPath, const std::string& problemPath,
                           const PipelineOptions& options) {
  validateSearchConfig(options.search);
  PipelineResult out;
  Timer timer;
  const pddl::Domain domain = pddl::parseDomainFile(domainPath);
  const pddl::Problem problem = pddl::parseProblemFile(problemPath, domain);
  out.parseSeconds = timer.seconds();

  timer.reset();
  const GroundingResult grounding = ground(domain, problem);
  out.groundSeconds = timer.seconds();
  const Task& task = grounding.task;
  out.facts = task.numFacts();
  out.operators = task.numOperators();
  out.reachableAtoms = grounding.reachableAtoms;
  out.generalCost = task.usesActionCosts();

  if (!grounding.goalReachable) {
    out.status = PipelineStatus::kUnsolvable;
    std::string atoms;
    for (const auto& g : grounding.unreachableGoals) atoms += (atoms.empty() ? "" : ", ") + g;
    out.reason =
        "the goal is unreachable even in the delete relaxation" + (atoms.empty() ? std::string() : ": " + atoms);
    out.peakRssBytes = peakResidentBytes();
    return out;
  }

  timer.reset();
  StopCondition stop = StopCondition::timeLimit(options.timeLimit);
  if (options.expansionLimit != std::numeric_limits<std::uint64_t>::max())
    stop = stop | StopCondition::stepLimit(options.expansionLimit);
  const SearchResult result = runSearch(task, options.search, stop);
  out.searchSeconds = timer.seconds();
  out.expanded = result.statistics.expanded;
  out.evaluated = result.statistics.evaluated;
  out.generated = result.statistics.generated;
  switch (result.status) {
    case SearchStatus::kSolved:
      out.status = PipelineStatus::kSolved;
      out.plan = result.plan;
      out.cost = planCost(task, result.plan);
      out.planText = formatPlan(task, result.plan);
      break;
    case SearchStatus::kUnsolvable:
      out.status = PipelineStatus::kUnsolvable;
      out.reason = result.reason;
      break;
    case SearchStatus::kFailed:
    case SearchStatus::kLimitReached:
    case SearchStatus::kInProgress:
      out.status = PipelineStatus::kLimitReached;
      out.reason = result.reason.empty() ? std::string(toString(result.status)) : result.reason;
      if (result.reason == "time limit") out.reason = fmt::format("time limit ({} s)", options.timeLimit);
      if (result.reason == "step limit") out.reason = fmt::format("expansion limit ({})", options.expansionLimit);
      break;
  }
  out.peakRssBytes = peakResidentBytes();
  return out;
}

}  // namespace asymov::task
