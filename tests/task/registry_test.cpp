#include "task/registry.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace asymov::task {
namespace {

Task::FactInfo info(std::string name) {
  Task::FactInfo i;
  i.name = std::move(name);
  return i;
}

// at0 -> at1 -> ... -> at(n-1), unit costs: every search solves it in n-1 steps.
Task line(int n) {
  Task t;
  std::vector<FactId> at;
  for (int i = 0; i < n; ++i) at.push_back(t.addFact(info("at" + std::to_string(i))));
  for (int i = 0; i + 1 < n; ++i)
    t.addOperator("right" + std::to_string(i), 1, {at[i]}, {{{}, at[i], false}, {{}, at[i + 1], true}});
  t.setInitial({at[0]});
  t.setGoal({at[n - 1]});
  return t;
}

TEST(TaskRegistry, EveryHeuristicIsConstructibleAndSaysWhatItProvides) {
  const Task t = line(5);
  ASSERT_FALSE(heuristicRegistry().entries().empty());
  for (const auto& e : heuristicRegistry().entries()) {
    SCOPED_TRACE(e.name);
    EXPECT_FALSE(e.description.empty());
    auto h = e.value.create(t, CostType::kUnit);
    ASSERT_NE(h, nullptr);
    EXPECT_EQ(h->name(), e.name);
    EXPECT_EQ(h->providesPreferredOperators(), e.value.preferredOperators);
    EXPECT_EQ(createHeuristic(t, e.name, CostType::kNormal)->name(), e.name);
    // Admissible heuristics never overestimate the 4 steps of the line.
    if (e.value.admissible) {
      EXPECT_LE(h->evaluate(std::vector<FactId>{FactId(0)}), 4);
    }
  }
}

TEST(TaskRegistry, EverySearchWithEveryHeuristicSolvesALine) {
  const Task t = line(6);
  for (const auto& s : searchRegistry().entries())
    for (const auto& h : heuristicRegistry().entries()) {
      SCOPED_TRACE(s.name + " with " + h.name);
      EXPECT_FALSE(s.description.empty());
      SearchConfig c;
      c.search = s.name;
      c.heuristic = h.name;
      c.costType = s.value.naturalCostType;
      ConfiguredSearch search = createSearch(t, c);
      ASSERT_NE(search.engine, nullptr);
      EXPECT_EQ(usesPreferredOperators(c), s.value.preferred == PreferredUse::kByDefault && h.value.preferredOperators);
      const SearchResult r = search.engine->run(StopCondition::never());
      EXPECT_EQ(r.status, SearchStatus::kSolved);
      EXPECT_EQ(r.plan.size(), 5u);
    }
}

TEST(TaskRegistry, UnknownNamesAreErrorsListingTheRegisteredOnes) {
  const Task t = line(2);
  try {
    createHeuristic(t, "lmcut", CostType::kUnit);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "unknown heuristic \"lmcut\" (expected one of: " + heuristicRegistry().nameList() + ")");
  }
  SearchConfig c;
  c.search = "bfs";
  EXPECT_THROW(validateSearchConfig(c), std::invalid_argument);
  EXPECT_EQ(searchRegistry().unknownMessage("bfs"),
            "unknown search \"bfs\" (expected one of: lazy-gbfs, eager-gbfs, ehc, wastar, astar)");
}

TEST(TaskRegistry, PreferredOperatorsAskedForAreCheckedAgainstTheRegistry) {
  for (const auto& s : searchRegistry().entries())
    for (const auto& h : heuristicRegistry().entries()) {
      SCOPED_TRACE(s.name + " with " + h.name);
      SearchConfig c;
      c.search = s.name;
      c.heuristic = h.name;
      c.preferred = true;
      const bool allowed = h.value.preferredOperators && s.value.preferred != PreferredUse::kNever;
      if (allowed)
        EXPECT_NO_THROW(validateSearchConfig(c));
      else
        EXPECT_THROW(validateSearchConfig(c), std::invalid_argument);
    }
}

TEST(TaskRegistry, SupportsTextNamesTheFeatures) {
  EXPECT_EQ(supportsText(heuristicRegistry().at("ff").value), "action costs, preferred operators");
  EXPECT_EQ(supportsText(heuristicRegistry().at("max").value), "action costs, admissible");
  EXPECT_EQ(supportsText(searchRegistry().at("astar").value), "optimal with an admissible heuristic");
  EXPECT_EQ(supportsText(searchRegistry().at("wastar").value), "preferred operators on request, takes a weight");
}

}  // namespace
}  // namespace asymov::task
