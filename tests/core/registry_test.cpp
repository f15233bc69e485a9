#include "core/registry.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace asymov {
namespace {

Registry<int> colours() {
  Registry<int> r("colour");
  r.add("red", "warm", 1).add("blue", "", 2).add("green", "grass", 3);
  return r;
}

TEST(Registry, KeepsTheOrderOfRegistration) {
  const auto r = colours();
  EXPECT_EQ(r.names(), (std::vector<std::string>{"red", "blue", "green"}));
  EXPECT_EQ(r.nameList(), "red, blue, green");
  EXPECT_EQ(r.at("blue").value, 2);
  EXPECT_TRUE(r.contains("green"));
  EXPECT_FALSE(r.contains("Green"));
  EXPECT_EQ(r.find("grey"), nullptr);
}

TEST(Registry, AnUnknownNameIsAnErrorListingTheRegisteredOnes) {
  const auto r = colours();
  try {
    r.at("grey");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown colour \"grey\" (expected one of: red, blue, green)");
  }
  EXPECT_EQ(r.unknownMessage(""), "unknown colour \"\" (expected one of: red, blue, green)");
}

TEST(Registry, HelpGivesEachChoiceWithItsDescription) {
  const auto r = colours();
  EXPECT_EQ(r.choicesHelp(), "red (warm), blue, green (grass)");
  EXPECT_EQ(r.choicesHelp([](int v) { return v == 3 ? std::string() : "value " + std::to_string(v); }),
            "red (warm; value 1), blue (value 2), green (grass)");
}

TEST(Registry, ANameIsRegisteredOnceAndNotEmpty) {
  auto r = colours();
  EXPECT_THROW(r.add("red", "again", 4), std::logic_error);
  EXPECT_THROW(r.add("", "nameless", 5), std::logic_error);
  EXPECT_EQ(r.entries().size(), 3u);
}

}  // namespace
}  // namespace asymov
