#pragma once
// The task layer's searches and heuristics, each registered once (registry.cpp) with its name, a
// one-line description, its factory and what it supports. SearchConfig names are looked up here:
// createSearch(), createHeuristic(), validateSearchConfig() and the command line's --search and
// --heuristic choices, help and errors all read these two registries.
#include <functional>
#include <memory>
#include <string>

#include "core/registry.hpp"
#include "task/heuristic.hpp"
#include "task/search.hpp"

namespace asymov::task {

struct HeuristicInfo {
  std::function<std::unique_ptr<Heuristic>(const Task&, CostType)> create;
  bool actionCosts = true;          // reads the task's action costs under CostType::kNormal
  bool preferredOperators = false;  // provides helpful actions (preferred operators)
  bool admissible = false;          // never overestimates: A* with it finds optimal plans
};

// When a search uses preferred operators (SearchConfig::preferred unset or set).
enum class PreferredUse {
  kByDefault,  // on when the heuristic provides them, unless turned off
  kOnRequest,  // off unless asked for
  kNever,      // asking for them is an error (they would break the search's guarantee)
};

struct SearchInfo {
  // `preferred`: the resolved setting (usesPreferredOperators); the config is valid.
  std::function<std::unique_ptr<SearchEngine>(const Task&, Heuristic&, const SearchConfig&, bool preferred)> create;
  PreferredUse preferred = PreferredUse::kOnRequest;
  bool takesWeight = false;                    // reads SearchConfig::weight (>= 1)
  bool hasFallback = false;                    // reads SearchConfig::ehcFallback
  bool optimal = false;                        // optimal plans with an admissible heuristic and normal costs
  CostType naturalCostType = CostType::kUnit;  // what the command line's "--cost-type auto" chooses
};

const Registry<HeuristicInfo>& heuristicRegistry();
const Registry<SearchInfo>& searchRegistry();

// What an entry supports, for --help: "action costs, preferred operators, admissible".
std::string supportsText(const HeuristicInfo& info);
std::string supportsText(const SearchInfo& info);

}  // namespace asymov::task
