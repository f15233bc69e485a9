#include "post/plan_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "core/error.hpp"

namespace asymov::post {
namespace {

TEST(PlanFile, OneActionALineThenTheUnitCost) {
  EXPECT_EQ(planFileText({"(goto forklift-1 a b transit)", "(pick forklift-1 box a)"}),
            "(goto forklift-1 a b transit)\n(pick forklift-1 box a)\n; cost = 2 (unit cost)\n");
  EXPECT_EQ(planFileText({}), "; cost = 0 (unit cost)\n");
}

TEST(PlanFile, WritesTheTextAndNamesAFileItCannotWrite) {
  const auto dir = std::filesystem::temp_directory_path() / ("asymov-plan-file-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  writePlanFile(dir / "plan.txt", {"(a)"});
  std::ifstream in(dir / "plan.txt");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "(a)\n; cost = 1 (unit cost)\n");
  try {
    writePlanFile(dir / "no-such-folder" / "plan.txt", {"(a)"});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-folder/plan.txt: error: cannot write the plan"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace asymov::post
