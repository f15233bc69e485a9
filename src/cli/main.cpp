// The asymov program: hybrid task and motion planning, and the PDDL planner on its own.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <map>
#include <string>

#include "cli/commands.hpp"
#include "core/error.hpp"

namespace asymov::cli {

namespace {
std::map<std::string, RegisterFn>& registry() {
  static std::map<std::string, RegisterFn> commands;
  return commands;
}
}  // namespace

Registration::Registration(const char* name, RegisterFn fn) { registry()[name] = fn; }

void registerAll(CLI::App& app, int& exitCode) {
  for (const auto& [name, fn] : registry()) fn(app, exitCode);
}

}  // namespace asymov::cli

int main(int argc, char** argv) {
  using asymov::ExitCode;
  CLI::App app{"asymov: task and motion planning for several robots and movable objects.\n" + asymov::exitCodesHelp()};
  app.require_subcommand(1);
  app.set_version_flag("--version", "asymov 0.1.0");
  int exitCode = 0;
  asymov::cli::registerAll(app, exitCode);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0 in CLI11.
    int code = app.exit(e);
    return code == 0 ? 0 : asymov::toInt(ExitCode::kUsageError);
  } catch (const asymov::InputError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return asymov::toInt(e.exitCode());
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "error: out of memory\n");
    return asymov::toInt(ExitCode::kInternalError);
  } catch (const std::exception& e) {
    fmt::print(stderr, "internal error: {}\n", e.what());
    return asymov::toInt(ExitCode::kInternalError);
  }
  return exitCode;
}
