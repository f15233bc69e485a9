#include "cli/search_options.hpp"

#include <CLI/CLI.hpp>

namespace asymov::cli {

void addSearchOptions(CLI::App& cmd, SearchOptions& o) {
  cmd.add_option("--search", o.search,
                 "search algorithm: lazy-gbfs (greedy best-first, lazy, helpful actions), "
                 "eager-gbfs, ehc (enforced hill-climbing), wastar (weighted A*), astar")
      ->check(CLI::IsMember({"lazy-gbfs", "eager-gbfs", "ehc", "wastar", "astar"}))
      ->capture_default_str();
  cmd.add_option("--heuristic", o.heuristic, "heuristic: ff (relaxed plan), add, max, goalcount")
      ->check(CLI::IsMember({"ff", "add", "max", "goalcount"}))
      ->capture_default_str();
  cmd.add_option("--cost-type", o.costType,
                 "costs the search and heuristic see: normal (the task's action costs), unit (every "
                 "action 1), or auto (normal for astar and wastar, unit for the greedy searches); "
                 "reported plan costs are always the task's own")
      ->check(CLI::IsMember({"auto", "normal", "unit"}))
      ->capture_default_str();
  cmd.add_option("--weight", o.weight, "weight W of weighted A* (f = g + W h)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd.add_flag("--no-preferred", o.noPreferred,
               "do not use helpful actions (preferred operators; by default on for lazy-gbfs, "
               "eager-gbfs and ehc with ff or add)");
  cmd.add_option("--time-limit", o.timeLimit, "search time limit in seconds (default: none)")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--expansion-limit", o.expansionLimit, "stop after this many expansions (default: none)")
      ->check(CLI::PositiveNumber);
}

task::PipelineOptions toPipelineOptions(const SearchOptions& o) {
  task::PipelineOptions p;
  p.search.search = o.search;
  p.search.heuristic = o.heuristic;
  const bool optimising = o.search == "astar" || o.search == "wastar";
  const std::string costType = o.costType == "auto" ? (optimising ? "normal" : "unit") : o.costType;
  p.search.costType = task::parseCostType(costType);
  p.search.weight = o.weight;
  if (o.noPreferred) p.search.preferred = false;
  if (o.timeLimit > 0) p.timeLimit = o.timeLimit;
  if (o.expansionLimit > 0) p.expansionLimit = o.expansionLimit;
  return p;
}

}  // namespace asymov::cli
