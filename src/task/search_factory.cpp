// Searches configured by name (SearchConfig, see search.hpp).
#include <cmath>
#include <stdexcept>

#include "task/registry.hpp"
#include "task/search.hpp"

namespace asymov::task {

CostType parseCostType(std::string_view name) {
  if (name == "unit") return CostType::kUnit;
  if (name == "normal") return CostType::kNormal;
  throw std::invalid_argument("unknown cost type \"" + std::string(name) + "\" (expected one of: unit, normal)");
}

std::string_view toString(CostType type) { return type == CostType::kUnit ? "unit" : "normal"; }

void validateSearchConfig(const SearchConfig& c) {
  const SearchInfo& search = searchRegistry().at(c.search).value;
  const HeuristicInfo& heuristic = heuristicRegistry().at(c.heuristic).value;
  if (search.takesWeight && (!std::isfinite(c.weight) || c.weight < 1.0))
    throw std::invalid_argument(c.search + ": the weight must be a finite number >= 1, got " +
                                std::to_string(c.weight));
  if (c.preferred.value_or(false)) {
    if (!heuristic.preferredOperators) {
      std::string providers;
      for (const auto& e : heuristicRegistry().entries())
        if (e.value.preferredOperators) providers += (providers.empty() ? "" : " or ") + e.name;
      throw std::invalid_argument("the " + c.heuristic + " heuristic provides no preferred operators (use " +
                                  providers + ")");
    }
    if (search.preferred == PreferredUse::kNever)
      throw std::invalid_argument(c.search + " does not use preferred operators (they would break optimality)");
  }
}

bool usesPreferredOperators(const SearchConfig& c) {
  if (c.preferred) return *c.preferred;
  return searchRegistry().at(c.search).value.preferred == PreferredUse::kByDefault &&
         heuristicRegistry().at(c.heuristic).value.preferredOperators;
}

std::string describe(const SearchConfig& c) {
  const SearchInfo& search = searchRegistry().at(c.search).value;
  std::string s = c.search + "(" + c.heuristic + ", " + std::string(toString(c.costType)) + " cost";
  if (search.takesWeight) {
    std::string w = std::to_string(c.weight);
    w.erase(w.find_last_not_of('0') + 1);
    if (!w.empty() && w.back() == '.') w.pop_back();
    s += ", weight " + w;
  }
  if (usesPreferredOperators(c)) s += ", preferred";
  if (search.hasFallback) s += c.ehcFallback ? ", fallback" : ", no fallback";
  return s + ")";
}

ConfiguredSearch createSearch(const Task& task, const SearchConfig& c) {
  validateSearchConfig(c);
  ConfiguredSearch out;
  out.heuristic = createHeuristic(task, c.heuristic, c.costType);
  out.engine = searchRegistry().at(c.search).value.create(task, *out.heuristic, c, usesPreferredOperators(c));
  return out;
}

SearchResult runSearch(const Task& task, const SearchConfig& config, const StopCondition& stop) {
  ConfiguredSearch s = createSearch(task, config);
  return s.engine->run(stop);
}

}  // namespace asymov::task
