#pragma once
// Runs the asymov program from a test and captures what it prints.
#include <string>
#include <vector>

namespace asymov::testing {

struct ProgramResult {
  int exitCode = -1;
  std::string out;  // standard output
  std::string err;  // standard error
};

// Runs ASYMOV_BINARY with `args` (no shell involved).
ProgramResult runAsymov(const std::vector<std::string>& args);

// A fresh temporary directory for this test process.
std::string tempDir();

std::string readFile(const std::string& path);
void writeFile(const std::string& path, const std::string& text);

}  // namespace asymov::testing
