#include "cli/search_options.hpp"

#include <CLI/CLI.hpp>

#include "cli/registry_choice.hpp"
#include "task/registry.hpp"

namespace asymov::cli {

namespace {

// "normal for wastar, astar; unit for lazy-gbfs, eager-gbfs, ehc".
std::string autoCostTypes() {
  std::string normal, unit;
  for (const auto& e : task::searchRegistry().entries())
    (e.value.naturalCostType == task::CostType::kNormal ? normal : unit) += (e.name + ", ");
  auto trim = [](std::string s) { return s.empty() ? s : s.substr(0, s.size() - 2); };
  return "normal for " + trim(normal) + "; unit for " + trim(unit);
}

// "lazy-gbfs, eager-gbfs, ehc with ff, add".
std::string preferredDefaults() {
  std::string searches, heuristics;
  for (const auto& e : task::searchRegistry().entries())
    if (e.value.preferred == task::PreferredUse::kByDefault) searches += (searches.empty() ? "" : ", ") + e.name;
  for (const auto& e : task::heuristicRegistry().entries())
    if (e.value.preferredOperators) heuristics += (heuristics.empty() ? "" : ", ") + e.name;
  return searches + " with " + heuristics;
}

}  // namespace

void addSearchOptions(CLI::App& cmd, SearchOptions& o) {
  const auto& searches = task::searchRegistry();
  const auto& heuristics = task::heuristicRegistry();
  auto supports = [](const auto& info) { return task::supportsText(info); };
  cmd.add_option("--search", o.search, "search algorithm: " + searches.choicesHelp(supports))
      ->check(choiceOf(searches))
      ->capture_default_str();
  cmd.add_option("--heuristic", o.heuristic, "heuristic: " + heuristics.choicesHelp(supports))
      ->check(choiceOf(heuristics))
      ->capture_default_str();
  cmd.add_option("--cost-type", o.costType,
                 "costs the search and heuristic see: normal (the task's action costs), unit (every action 1), or "
                 "auto (" +
                     autoCostTypes() + "); reported plan costs are always the task's own")
      ->check(CLI::IsMember({"auto", "normal", "unit"}))
      ->capture_default_str();
  cmd.add_option("--weight", o.weight, "weight W of weighted A* (f = g + W h)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd.add_flag("--no-preferred", o.noPreferred,
               "do not use helpful actions (preferred operators; by default on for " + preferredDefaults() + ")");
  cmd.add_option("--time-limit", o.timeLimit, "search time limit in seconds (default: none)")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--expansion-limit", o.expansionLimit, "stop after this many expansions (default: none)")
      ->check(CLI::PositiveNumber);
}

task::PipelineOptions toPipelineOptions(const SearchOptions& o) {
  task::PipelineOptions p;
  p.search.search = o.search;
  p.search.heuristic = o.heuristic;
  p.search.costType = o.costType == "auto" ? task::searchRegistry().at(o.search).value.naturalCostType
                                           : task::parseCostType(o.costType);
  p.search.weight = o.weight;
  if (o.noPreferred) p.search.preferred = false;
  if (o.timeLimit > 0) p.timeLimit = o.timeLimit;
  if (o.expansionLimit > 0) p.expansionLimit = o.expansionLimit;
  return p;
}

}  // namespace asymov::cli
