// One registration per search and per heuristic: a new one is an add() call here.
#include "task/registry.hpp"

#include "task/heuristics.hpp"

namespace asymov::task {

namespace {

template <class H>
HeuristicInfo heuristicOf(bool actionCosts, bool preferredOperators, bool admissible) {
  HeuristicInfo info;
  info.create = [](const Task& task, CostType costType) { return std::make_unique<H>(task, costType); };
  info.actionCosts = actionCosts;
  info.preferredOperators = preferredOperators;
  info.admissible = admissible;
  return info;
}

Registry<HeuristicInfo> makeHeuristicRegistry() {
  Registry<HeuristicInfo> r("heuristic");
  r.add("ff", "relaxed plan", heuristicOf<FFHeuristic>(true, true, false));
  r.add("add", "additive", heuristicOf<AdditiveHeuristic>(true, true, false));
  r.add("max", "h_max", heuristicOf<MaxHeuristic>(true, false, true));
  r.add("goalcount", "goals not yet true", heuristicOf<GoalCountHeuristic>(false, false, false));
  return r;
}

std::unique_ptr<SearchEngine> lazyGreedy(const Task& task, Heuristic& h, const SearchConfig& c, bool preferred) {
  LazySearchOptions o;
  o.usePreferred = preferred;
  o.costType = c.costType;
  return makeLazyGreedySearch(task, h, o);
}

std::unique_ptr<SearchEngine> eagerGreedy(const Task& task, Heuristic& h, const SearchConfig& c, bool preferred) {
  return makeEagerSearch(task, h, EagerSearchOptions::greedyBestFirst(preferred, c.costType));
}

std::unique_ptr<SearchEngine> hillClimbing(const Task& task, Heuristic& h, const SearchConfig& c, bool preferred) {
  EnforcedHillClimbingOptions o;
  o.usePreferred = preferred;
  o.fallback = c.ehcFallback;
  o.costType = c.costType;
  return makeEnforcedHillClimbing(task, h, o);
}

std::unique_ptr<SearchEngine> weightedAStar(const Task& task, Heuristic& h, const SearchConfig& c, bool preferred) {
  EagerSearchOptions o = EagerSearchOptions::weightedAStar(c.weight, c.costType);
  o.usePreferred = preferred;
  return makeEagerSearch(task, h, o);
}

std::unique_ptr<SearchEngine> aStar(const Task& task, Heuristic& h, const SearchConfig& c, bool) {
  return makeEagerSearch(task, h, EagerSearchOptions::aStar(c.costType));
}

SearchInfo searchOf(decltype(SearchInfo::create) create, PreferredUse preferred, CostType naturalCostType) {
  SearchInfo info;
  info.create = std::move(create);
  info.preferred = preferred;
  info.naturalCostType = naturalCostType;
  return info;
}

Registry<SearchInfo> makeSearchRegistry() {
  Registry<SearchInfo> r("search");
  r.add("lazy-gbfs", "greedy best-first, lazy, helpful actions",
        searchOf(&lazyGreedy, PreferredUse::kByDefault, CostType::kUnit));
  r.add("eager-gbfs", "greedy best-first, eager", searchOf(&eagerGreedy, PreferredUse::kByDefault, CostType::kUnit));
  SearchInfo ehc = searchOf(&hillClimbing, PreferredUse::kByDefault, CostType::kUnit);
  ehc.hasFallback = true;
  r.add("ehc", "enforced hill-climbing", std::move(ehc));
  SearchInfo wastar = searchOf(&weightedAStar, PreferredUse::kOnRequest, CostType::kNormal);
  wastar.takesWeight = true;
  r.add("wastar", "weighted A*", std::move(wastar));
  SearchInfo astar = searchOf(&aStar, PreferredUse::kNever, CostType::kNormal);
  astar.optimal = true;
  r.add("astar", "A*", std::move(astar));
  return r;
}

}  // namespace

const Registry<HeuristicInfo>& heuristicRegistry() {
  static const Registry<HeuristicInfo> registry = makeHeuristicRegistry();
  return registry;
}

const Registry<SearchInfo>& searchRegistry() {
  static const Registry<SearchInfo> registry = makeSearchRegistry();
  return registry;
}

std::string supportsText(const HeuristicInfo& info) {
  std::string out;
  auto add = [&out](const char* what) { out += (out.empty() ? "" : ", ") + std::string(what); };
  add(info.actionCosts ? "action costs" : "ignores action costs");
  if (info.preferredOperators) add("preferred operators");
  if (info.admissible) add("admissible");
  return out;
}

std::string supportsText(const SearchInfo& info) {
  std::string out;
  auto add = [&out](const char* what) { out += (out.empty() ? "" : ", ") + std::string(what); };
  if (info.preferred == PreferredUse::kByDefault) add("preferred operators by default");
  if (info.preferred == PreferredUse::kOnRequest) add("preferred operators on request");
  if (info.takesWeight) add("takes a weight");
  if (info.hasFallback) add("falls back to greedy best-first");
  if (info.optimal) add("optimal with an admissible heuristic");
  return out;
}

}  // namespace asymov::task
