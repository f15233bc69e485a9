#pragma once
// Error types shared by every layer, and the program's documented exit codes.
//
// Input problems (a malformed file, an unknown name, an unsupported language feature) are
// reported by throwing InputError, which carries the source location when there is one. Its
// what() is the complete message the user sees: "file:line:col: error: text".

#include <span>
#include <stdexcept>
#include <string>

namespace asymov {

// A place in an input file. line and column count from 1; 0 means "unknown".
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  // "file:line:col", "file:line", "file" or "" depending on what is known.
  std::string str() const;
};

// Exit codes of the asymov program, one line each: X(enumerator, number, name, meaning). `asymov
// --help` lists them from here, and docs/exit-codes.md documents each (a test checks both).
#define ASYMOV_EXIT_CODES(X)                                                                               \
  X(kSuccess, 0, "success", "solved; plan valid; world loaded without collision")                          \
  X(kInternalError, 1, "internal error", "a bug in asymov: please report it")                              \
  X(kUsageError, 2, "usage error", "bad command line")                                                     \
  X(kInputError, 3, "input error", "a file is missing, malformed or inconsistent")                         \
  X(kUnsupported, 4, "unsupported", "the input uses a language feature asymov does not support")           \
  X(kUnsolvable, 10, "proven unsolvable", "search space exhausted, or goal unreachable in the relaxation") \
  X(kLimitReached, 11, "limit reached", "no plan within the time or expansion limit")                      \
  X(kPlanInvalid, 12, "plan invalid", "validate-plan: the plan does not solve the problem")                \
  X(kInitialCollision, 13, "initial collision", "check: the world's initial state has collisions")         \
  X(kTrajectoryCollision, 14, "trajectory collision", "solve: a plan, but its final trajectories collide") \
  X(kPlanNotCertified, 15, "plan not certified", "solve: a plan, but a motion not proven free of the static world") \
  X(kRoadmapsMismatch, 16, "roadmaps of another world", "solve, bench: --roadmaps FILE learnt in another world")

enum class ExitCode : int {
#define ASYMOV_EXIT_CODE_ENUMERATOR(id, number, name, meaning) id = number,
  ASYMOV_EXIT_CODES(ASYMOV_EXIT_CODE_ENUMERATOR)
#undef ASYMOV_EXIT_CODE_ENUMERATOR
};

struct ExitCodeInfo {
  ExitCode code;
  const char* name;     // "limit reached", as in docs/exit-codes.md
  const char* meaning;  // one line
};

// Every exit code, in increasing order.
std::span<const ExitCodeInfo> exitCodes();
// "Exit codes:\n  0 success: solved; ...\n  1 internal error: ...": the text of `asymov --help`.
std::string exitCodesHelp();

inline int toInt(ExitCode code) { return static_cast<int>(code); }

// A problem with the input. `kind` is "error" or "unsupported".
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& message, bool unsupported = false);
  // An error of the input with an exit code of its own (kRoadmapsMismatch), worded as an error.
  InputError(SourceLocation where, const std::string& message, ExitCode code);

  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }
  bool unsupported() const { return unsupported_; }
  ExitCode exitCode() const { return code_; }

 private:
  SourceLocation where_;
  std::string message_;
  bool unsupported_;
  ExitCode code_;
};

}  // namespace asymov
