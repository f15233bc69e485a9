#pragma once
// The check every generated example's end-to-end test makes: its committed domain.pddl,
// problem.pddl and problem.links.yaml are what `asymov generate meta.yaml` writes (run on a
// copy of meta.yaml and world.yaml, in a scratch folder beside a link to examples/robots).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/run_program.hpp"
#include "support/temp_dir.hpp"

namespace asymov::testing {

inline void expectGeneratedFilesUpToDate(const std::string& exampleDir, const std::string& scratchName) {
  const std::string dir = tempDir() + "/" + scratchName + "/example";
  std::filesystem::create_directories(dir);
  for (const char* f : {"meta.yaml", "world.yaml"})
    std::filesystem::copy_file(exampleDir + f, dir + "/" + f, std::filesystem::copy_options::overwrite_existing);
  if (!std::filesystem::is_symlink(dir + "/../robots"))
    std::filesystem::create_directory_symlink(std::filesystem::path(exampleDir) / "../robots", dir + "/../robots");
  auto r = runAsymov({"generate", dir + "/meta.yaml"});
  ASSERT_EQ(r.exitCode, 0) << r.output();
  for (const char* f : {"domain.pddl", "problem.pddl", "problem.links.yaml"})
    EXPECT_EQ(readFile(dir + "/" + f), readFile(exampleDir + f)) << f;
}

}  // namespace asymov::testing
