#pragma once
// Error types shared by every layer, and the program's documented exit codes.
//
// Input problems (a malformed file, an unknown name, an unsupported language feature) are
// reported by throwing InputError, which carries the source location when there is one. Its
// what() is the complete message the user sees: "file:line:col: error: text".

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

// Exit codes of the asymov program (documented in docs/exit-codes.md).
enum class ExitCode : int {
  kSuccess = 0,              // solved, plan valid, world loaded without problem
  kInternalError = 1,        // a bug: please report it
  kUsageError = 2,           // bad command line
  kInputError = 3,           // a file is missing, malformed or inconsistent
  kUnsupported = 4,          // the input uses a language feature asymov does not support
  kUnsolvable = 10,          // proven unsolvable (search space exhausted or goal relaxed-unreachable)
  kLimitReached = 11,        // no plan within the time or expansion limit
  kPlanInvalid = 12,         // validate-plan: the plan does not solve the problem
  kInitialCollision = 13,    // check: the world's initial state has collisions
  kTrajectoryCollision = 14,  // solve: a plan, but the fine check of its final trajectories found a collision
  kPlanNotCertified = 15      // solve: a plan, but a motion of it is not proven free of the static world
};

inline int toInt(ExitCode code) { return static_cast<int>(code); }

// A problem with the input. `kind` is "error" or "unsupported".
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& message, bool unsupported = false);

  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }
  bool unsupported() const { return unsupported_; }
  ExitCode exitCode() const { return unsupported_ ? ExitCode::kUnsupported : ExitCode::kInputError; }

 private:
  SourceLocation where_;
  std::string message_;
  bool unsupported_;
};

}  // namespace asymov
