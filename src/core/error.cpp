#include "core/error.hpp"

namespace asymov {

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
      unsupported_(unsupported) {}

}  // namespace asymov
