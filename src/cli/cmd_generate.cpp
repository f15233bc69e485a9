// asymov generate META.yaml: write the domain, problem and links file of a "basic" problem
// (geometry-only goals) from a short meta-description (docs/links-format.md).
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/verbosity.hpp"
#include "core/error.hpp"
#include "io/generate.hpp"

namespace asymov::cli {
namespace {

struct GenerateOptions {
  std::string meta;
  bool dryRun = false;
};

void addGenerateCommand(CLI::App& app, int& exitCode) {
  auto opts = std::make_shared<GenerateOptions>();
  CLI::App* cmd =
      app.add_subcommand("generate",
                         "Write the PDDL domain, the PDDL problem and the links file of a basic problem (goals on "
                         "where objects and robots end up) from a meta-description; the files are checked against "
                         "the world before they are written.\nExit codes: 0 written, 3 input error.");
  cmd->add_option("meta", opts->meta, "meta-description (YAML, docs/links-format.md)")->required();
  cmd->add_flag("--dry-run,-n", opts->dryRun, "check and print the file names, write nothing");
  addVerbosityOptions(*cmd);
  cmd->callback([opts, &exitCode] {
    auto generated = io::generateBasicProblem(opts->meta);
    if (!opts->dryRun) io::writeGeneratedProblem(generated);
    const char* verb = opts->dryRun ? "would write" : "wrote";
    fmt::print("{} {}\n{} {}\n{} {}\n", verb, generated.domainFile.string(), verb, generated.problemFile.string(), verb,
               generated.linksFile.string());
    exitCode = toInt(ExitCode::kSuccess);
  });
}

const Registration registration{"generate", &addGenerateCommand};

}  // namespace
}  // namespace asymov::cli
