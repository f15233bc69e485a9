#pragma once
// -v/--verbose and -q/--quiet, the same on every subcommand: they set the level of the library's
// log (core/log.hpp; default warn). -v debug, -vv trace; -q errors only, -qq nothing. -q also
// makes the command's own output shorter where the command says so (`quietOutput`).
#include <string>

#include "core/log.hpp"

namespace CLI {
class App;
}

namespace asymov::cli {

// The log level for `verbose` -v and `quiet` -q flags (at most one of them non-zero).
log::Level logLevelFor(int verbose, int quiet);

// Adds the two flags to `cmd`. `quiet`, when not null, is set by -q; `quietHelp` then says what
// the command leaves out of its own output.
void addVerbosityOptions(CLI::App& cmd, bool* quiet = nullptr, const std::string& quietHelp = "");

}  // namespace asymov::cli
