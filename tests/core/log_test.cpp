#include "core/log.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace asymov::log {
namespace {

struct Captured {
  std::vector<std::pair<Level, std::string>> lines;
};

class LogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    setSink([this](Level l, std::string_view m) { got.lines.emplace_back(l, std::string(m)); });
  }
  void TearDown() override {
    setSink({});
    setLevel(Level::kWarn);
  }
  Captured got;
};

TEST_F(LogTest, MessagesBelowTheLevelAreDroppedAndTheOthersFormatted) {
  setLevel(Level::kDebug);
  trace("hidden {}", 1);
  debug("step {} of {}", 3, "search");
  warn("careful");
  ASSERT_EQ(got.lines.size(), 2u);
  EXPECT_EQ(got.lines[0].first, Level::kDebug);
  EXPECT_EQ(got.lines[0].second, "step 3 of search");
  EXPECT_EQ(got.lines[1].first, Level::kWarn);
}

TEST_F(LogTest, OffSilencesEverything) {
  setLevel(Level::kOff);
  warn("nothing");
  EXPECT_TRUE(got.lines.empty());
  EXPECT_FALSE(enabled(Level::kError));
}

TEST(LogNames, EveryLevelHasANameThatReadsBack) {
  for (Level l : {Level::kTrace, Level::kDebug, Level::kInfo, Level::kWarn, Level::kError, Level::kOff})
    EXPECT_EQ(levelFromName(toString(l)), l);
  EXPECT_FALSE(levelFromName("loud").has_value());
}

}  // namespace
}  // namespace asymov::log
