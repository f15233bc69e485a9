#include "core/error.hpp"

namespace asymov {

namespace {
constexpr ExitCodeInfo kExitCodes[] = {
#define ASYMOV_EXIT_CODE_INFO(id, number, name, meaning) {ExitCode::id, name, meaning},
    ASYMOV_EXIT_CODES(ASYMOV_EXIT_CODE_INFO)
#undef ASYMOV_EXIT_CODE_INFO
};
}  // namespace

std::span<const ExitCodeInfo> exitCodes() { return kExitCodes; }

std::string exitCodesHelp() {
  std::string out = "Exit codes (docs/exit-codes.md):";
  for (const ExitCodeInfo& c : kExitCodes)
    out += "\n  " + std::to_string(toInt(c.code)) + " " + c.name + ": " + c.meaning;
  return out;
}

std::string SourceLocation::str() const {
  std::string out = file;
  if (line > 0) {
    out += (out.empty() ? "" : ":") + std::to_string(line);
    if (column > 0) out += ":" + std::to_string(column);
  }
  return out;
}

static std::string formatInputError(const SourceLocation& where, const std::string& message, bool unsupported) {
  std::string prefix = where.str();
  if (!prefix.empty()) prefix += ": ";
  return prefix + (unsupported ? "unsupported: " : "error: ") + message;
}

InputError::InputError(SourceLocation where, const std::string& message, bool unsupported)
    : std::runtime_error(formatInputError(where, message, unsupported)),
      where_(std::move(where)),
      message_(message),
      unsupported_(unsupported),
      code_(unsupported ? ExitCode::kUnsupported : ExitCode::kInputError) {}

InputError::InputError(SourceLocation where, const std::string& message, ExitCode code)
    : std::runtime_error(formatInputError(where, message, code == ExitCode::kUnsupported)),
      where_(std::move(where)),
      message_(message),
      unsupported_(code == ExitCode::kUnsupported),
      code_(code) {}

}  // namespace asymov
