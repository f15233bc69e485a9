#include "hybrid/registry.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace asymov::hybrid {
namespace {

TEST(HybridRegistry, HeuristicModesAreRegisteredUnderTheirNames) {
  const auto& r = heuristicModeRegistry();
  EXPECT_EQ(r.nameList(), "hybrid, symbolic, none");
  for (const auto& e : r.entries()) {
    SCOPED_TRACE(e.name);
    EXPECT_EQ(e.name, toString(e.value));
    EXPECT_EQ(heuristicModeFromName(e.name), e.value);
    EXPECT_FALSE(e.description.empty());
  }
}

TEST(HybridRegistry, StrategiesAreRegisteredUnderTheirNames) {
  const auto& r = strategyRegistry();
  EXPECT_EQ(r.nameList(), "plan, uniform, auto");
  for (const auto& e : r.entries()) {
    SCOPED_TRACE(e.name);
    EXPECT_EQ(e.name, toString(e.value));
    EXPECT_EQ(strategyFromName(e.name), e.value);
    EXPECT_FALSE(e.description.empty());
  }
}

TEST(HybridRegistry, AnUnknownNameIsAnErrorListingTheRegisteredOnes) {
  try {
    heuristicModeRegistry().at("greedy");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown heuristic \"greedy\" (expected one of: hybrid, symbolic, none)");
  }
  EXPECT_EQ(strategyRegistry().unknownMessage("random"),
            "unknown learning strategy \"random\" (expected one of: plan, uniform, auto)");
}

}  // namespace
}  // namespace asymov::hybrid
