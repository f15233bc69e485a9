#include "core/error.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace asymov {

TEST(InputError, MessageCarriesFileLineAndColumn) {
  InputError e({"domain.pddl", 12, 5}, "unknown predicate 'at'");
  EXPECT_STREQ(e.what(), "domain.pddl:12:5: error: unknown predicate 'at'");
  EXPECT_EQ(e.exitCode(), ExitCode::kInputError);
}

TEST(InputError, UnsupportedHasItsOwnKindAndExitCode) {
  InputError e({"d.pddl", 3, 1}, "durative actions", /*unsupported=*/true);
  EXPECT_STREQ(e.what(), "d.pddl:3:1: unsupported: durative actions");
  EXPECT_EQ(e.exitCode(), ExitCode::kUnsupported);
}

TEST(InputError, LocationWithoutLineIsJustTheFile) {
  InputError e({"missing.pddl", 0, 0}, "cannot open file");
  EXPECT_STREQ(e.what(), "missing.pddl: error: cannot open file");
  InputError bare({}, "no file");
  EXPECT_STREQ(bare.what(), "error: no file");
}

TEST(ExitCodes, TheTableHasEveryCodeOnceInIncreasingOrderWithANameAndAMeaning) {
  std::set<std::string> names;
  int previous = -1;
  for (const ExitCodeInfo& c : exitCodes()) {
    EXPECT_GT(toInt(c.code), previous);
    previous = toInt(c.code);
    EXPECT_TRUE(names.insert(c.name).second) << c.name;
    EXPECT_NE(std::string(c.meaning), "");
  }
  EXPECT_EQ(toInt(exitCodes().front().code), 0);
}

TEST(ExitCodes, TheHelpTextListsEveryCode) {
  const std::string help = exitCodesHelp();
  for (const ExitCodeInfo& c : exitCodes())
    EXPECT_NE(help.find("\n  " + std::to_string(toInt(c.code)) + " " + c.name + ": " + c.meaning), std::string::npos)
        << c.name;
}

}  // namespace asymov
