#include "cli/verbosity.hpp"

#include <gtest/gtest.h>
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace asymov::cli {
namespace {

struct Parsed {
  log::Level level;
  bool quiet;
  std::vector<std::string> lines;
};

Parsed parse(std::vector<std::string> args) {
  log::setLevel(log::Level::kWarn);
  Parsed out{log::Level::kWarn, false, {}};
  log::setSink([&out](log::Level, std::string_view line) { out.lines.emplace_back(line); });
  CLI::App app;
  addVerbosityOptions(app, &out.quiet, "print less");
  std::reverse(args.begin(), args.end());
  app.parse(args);
  out.level = log::level();
  log::setSink({});
  log::setLevel(log::Level::kWarn);
  return out;
}

TEST(Verbosity, VerboseAndQuietSetTheLogLevel) {
  EXPECT_EQ(parse({}).level, log::Level::kWarn);
  EXPECT_EQ(parse({"-v"}).level, log::Level::kDebug);
  EXPECT_EQ(parse({"-vv"}).level, log::Level::kTrace);
  EXPECT_EQ(parse({"--verbose", "--verbose"}).level, log::Level::kTrace);
  EXPECT_EQ(parse({"-q"}).level, log::Level::kError);
  EXPECT_EQ(parse({"-qq"}).level, log::Level::kOff);
  EXPECT_EQ(parse({"--quiet"}).level, log::Level::kError);
}

TEST(Verbosity, QuietKeepsItsMeaningForTheCommandsOwnOutput) {
  EXPECT_FALSE(parse({}).quiet);
  EXPECT_FALSE(parse({"-v"}).quiet);
  EXPECT_TRUE(parse({"-q"}).quiet);
  EXPECT_TRUE(parse({"--quiet"}).quiet);
}

TEST(Verbosity, VerboseSaysItsLevelInTheLog) {
  EXPECT_EQ(parse({"-v"}).lines, std::vector<std::string>{"log level debug"});
  EXPECT_TRUE(parse({}).lines.empty());
}

TEST(Verbosity, BothAtOnceIsAUsageError) {
  CLI::App app;
  addVerbosityOptions(app);
  EXPECT_THROW(app.parse(std::vector<std::string>{"-q", "-v"}), CLI::ExcludesError);
  log::setLevel(log::Level::kWarn);
}

TEST(Verbosity, LevelForCounts) {
  EXPECT_EQ(logLevelFor(0, 0), log::Level::kWarn);
  EXPECT_EQ(logLevelFor(3, 0), log::Level::kTrace);
  EXPECT_EQ(logLevelFor(0, 5), log::Level::kOff);
}

}  // namespace
}  // namespace asymov::cli
