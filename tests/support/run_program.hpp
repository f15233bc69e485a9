#pragma once
// Runs the asymov program from a test and captures what it prints: the one way tests run the
// program (the end-to-end tests and the tests of each command). No shell is involved, so an
// argument is passed as it is, spaces and quotes included.
#include <filesystem>
#include <string>
#include <vector>

namespace asymov::testing {

struct ProgramResult {
  int exitCode = -1;      // the program's exit code; 128 + the signal's number when a signal ended it
  bool timedOut = false;  // killed once RunOptions::timeoutSeconds had passed
  std::string out;        // standard output
  std::string err;        // standard error
  // Both streams, standard output first: for a search in either, and for failure messages.
  std::string output() const { return out + err; }
};

struct RunOptions {
  std::filesystem::path workingDir{};  // empty: the test's own
  double timeoutSeconds = 0;           // 0: no limit (ctest's limit on the whole test still holds)
};

// Runs ASYMOV_BINARY (the program built with the tests) with `args`; its standard input is
// /dev/null. Throws std::runtime_error when the program cannot be started at all.
ProgramResult runAsymov(const std::vector<std::string>& args, const RunOptions& options = {});

}  // namespace asymov::testing
