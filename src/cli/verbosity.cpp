#include "cli/verbosity.hpp"

#include <CLI/CLI.hpp>

namespace asymov::cli {

log::Level logLevelFor(int verbose, int quiet) {
  if (quiet >= 2) return log::Level::kOff;
  if (quiet == 1) return log::Level::kError;
  if (verbose >= 2) return log::Level::kTrace;
  if (verbose == 1) return log::Level::kDebug;
  return log::Level::kWarn;
}

void addVerbosityOptions(CLI::App& cmd, bool* quiet, const std::string& quietHelp) {
  CLI::Option* v = cmd.add_flag_function(
      "-v,--verbose",
      [](std::int64_t count) {
        log::setLevel(logLevelFor(static_cast<int>(count), 0));
        log::debug("log level {}", log::toString(log::level()));
      },
      "log more on stderr: -v debug, -vv trace (the default logs warnings and errors)");
  CLI::Option* q = cmd.add_flag_function(
      "-q,--quiet",
      [quiet](std::int64_t count) {
        log::setLevel(logLevelFor(0, static_cast<int>(count)));
        if (quiet) *quiet = count > 0;
      },
      quietHelp.empty() ? std::string("log errors only on stderr (-qq: nothing)")
                        : quietHelp + "; log errors only on stderr (-qq: nothing)");
  v->excludes(q);
}

}  // namespace asymov::cli
