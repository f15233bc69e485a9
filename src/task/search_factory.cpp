// Searches configured by name (SearchConfig, see search.hpp).
#include <cmath>
#include <stdexcept>

#include "task/search.hpp"

namespace asymov::task {

namespace {

bool isGreedyFamily(const std::string& search) {
  return search == "lazy-gbfs" || search == "eager-gbfs" || search == "ehc";
}

bool heuristicHasPreferred(const std::string& heuristic) { return heuristic == "ff" || heuristic == "add"; }

}  // namespace

CostType parseCostType(std::string_view name) {
  if (name == "unit") return CostType::kUnit;
  if (name == "normal") return CostType::kNormal;
  throw std::invalid_argument("unknown cost type \"" + std::string(name) + "\" (expected one of: unit, normal)");
}

std::string_view toString(CostType type) { return type == CostType::kUnit ? "unit" : "normal"; }

void validateSearchConfig(const SearchConfig& c) {
  if (c.search != "lazy-gbfs" && c.search != "eager-gbfs" && c.search != "ehc" && c.search != "wastar" &&
      c.search != "astar")
    throw std::invalid_argument("unknown search \"" + c.search +
                                "\" (expected one of: lazy-gbfs, eager-gbfs, ehc, wastar, astar)");
  if (c.heuristic != "ff" && c.heuristic != "add" && c.heuristic != "max" && c.heuristic != "goalcount")
    throw std::invalid_argument("unknown heuristic \"" + c.heuristic + "\" (expected one of: ff, add, max, goalcount)");
  if (c.search == "wastar" && (!std::isfinite(c.weight) || c.weight < 1.0))
    throw std::invalid_argument("wastar: the weight must be a finite number >= 1, got " + std::to_string(c.weight));
  if (c.preferred.value_or(false)) {
    if (!heuristicHasPreferred(c.heuristic))
      throw std::invalid_argument("the " + c.heuristic + " heuristic provides no preferred operators (use ff or add)");
    if (c.search == "astar")
      throw std::invalid_argument("astar does not use preferred operators (they would break optimality)");
  }
}

bool usesPreferredOperators(const SearchConfig& c) {
  if (c.preferred) return *c.preferred;
  return isGreedyFamily(c.search) && heuristicHasPreferred(c.heuristic);
}

std::string describe(const SearchConfig& c) {
  std::string s = c.search + "(" + c.heuristic + ", " + std::string(toString(c.costType)) + " cost";
  if (c.search == "wastar") {
    std::string w = std::to_string(c.weight);
    w.erase(w.find_last_not_of('0') + 1);
    if (!w.empty() && w.back() == '.') w.pop_back();
    s += ", weight " + w;
  }
  if (usesPreferredOperators(c)) s += ", preferred";
  if (c.search == "ehc") s += c.ehcFallback ? ", fallback" : ", no fallback";
  return s + ")";
}

ConfiguredSearch createSearch(const Task& task, const SearchConfig& c) {
  validateSearchConfig(c);
  ConfiguredSearch out;
  out.heuristic = createHeuristic(task, c.heuristic, c.costType);
  const bool preferred = usesPreferredOperators(c);
  if (c.search == "lazy-gbfs") {
    LazySearchOptions o;
    o.usePreferred = preferred;
    o.costType = c.costType;
    out.engine = makeLazyGreedySearch(task, *out.heuristic, o);
  } else if (c.search == "eager-gbfs") {
    out.engine = makeEagerSearch(task, *out.heuristic, EagerSearchOptions::greedyBestFirst(preferred, c.costType));
  } else if (c.search == "ehc") {
    EnforcedHillClimbingOptions o;
    o.usePreferred = preferred;
    o.fallback = c.ehcFallback;
    o.costType = c.costType;
    out.engine = makeEnforcedHillClimbing(task, *out.heuristic, o);
  } else if (c.search == "wastar") {
    EagerSearchOptions o = EagerSearchOptions::weightedAStar(c.weight, c.costType);
    o.usePreferred = preferred;
    out.engine = makeEagerSearch(task, *out.heuristic, o);
  } else {
    out.engine = makeEagerSearch(task, *out.heuristic, EagerSearchOptions::aStar(c.costType));
  }
  return out;
}

SearchResult runSearch(const Task& task, const SearchConfig& config, const StopCondition& stop) {
  ConfiguredSearch s = createSearch(task, config);
  return s.engine->run(stop);
}

}  // namespace asymov::task
