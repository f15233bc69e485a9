#pragma once
// The asymov program's subcommands. Each lives in its own cmd_<name>.cpp and registers itself
// on the application: it adds a CLI11 subcommand whose callback runs the work and stores the
// process exit code in `exitCode`. The CLI is a thin shell: the work is done by the libraries.
namespace CLI {
class App;
}

namespace asymov::cli {

using RegisterFn = void (*)(CLI::App& app, int& exitCode);

// Registration happens through static objects in each cmd_*.cpp:
//   static const Registration reg{"plan", &addPlanCommand};
struct Registration {
  Registration(const char* name, RegisterFn fn);
};

// All registered commands, in name order.
void registerAll(CLI::App& app, int& exitCode);

}  // namespace asymov::cli
