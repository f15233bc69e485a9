#include "core/stop_condition.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <thread>

namespace asymov {

TEST(StopCondition, NeverStops) {
  StopCondition c;
  for (int i = 0; i < 1000; ++i) EXPECT_FALSE(c(i));
  EXPECT_EQ(c.reason(), "");
}

TEST(StopCondition, StepLimit) {
  auto c = StopCondition::stepLimit(10);
  EXPECT_FALSE(c(9));
  EXPECT_TRUE(c(10));
  EXPECT_EQ(c.reason(), "step limit");
}

TEST(StopCondition, TimeLimitFires) {
  // Before its limit (an hour: no busy machine reaches it), a time limit does not fire.
  auto hour = StopCondition::timeLimit(3600);
  EXPECT_FALSE(hour());
  EXPECT_EQ(hour.reason(), "");
  auto c = StopCondition::timeLimit(0.02);
  std::this_thread::sleep_for(std::chrono::milliseconds(40));
  bool stopped = false;
  for (int i = 0; i < 64 && !stopped; ++i) stopped = c();
  EXPECT_TRUE(stopped);
  EXPECT_EQ(c.reason(), "time limit");
}

TEST(StopCondition, InfiniteTimeLimitNeverFires) {
  auto c = StopCondition::timeLimit(std::numeric_limits<double>::infinity());
  for (int i = 0; i < 100; ++i) EXPECT_FALSE(c(i));
  auto d = StopCondition::timeLimit(1e300);
  for (int i = 0; i < 100; ++i) EXPECT_FALSE(d(i));
}

TEST(StopCondition, ComposedStopsOnEitherAndNamesTheReason) {
  bool flag = false;
  auto c = StopCondition::timeLimit(100) | StopCondition::when([&] { return flag; }, "solved");
  EXPECT_FALSE(c(5));
  flag = true;
  EXPECT_TRUE(c(5));
  EXPECT_EQ(c.reason(), "solved");
}

}  // namespace asymov
