// asymov view WORLD -o FILE [--replay REPLAY.json]: write a self-contained HTML page (three.js
// inlined, works offline) that shows the world and, with --replay, replays timed motions.
// asymov view RESULT.json -o FILE: the same page for a result of `asymov solve` (its world, its
// plan's steps, trajectories and roadmaps).
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/verbosity.hpp"
#include "core/error.hpp"
#include "io/html_export.hpp"
#include "io/world_loader.hpp"
#include "post/report.hpp"

namespace asymov::cli {
namespace {

struct ViewOptions {
  std::string world;
  std::string output;
  std::string replay;
  std::string title;
};

void addViewCommand(CLI::App& app, int& exitCode) {
  auto opts = std::make_shared<ViewOptions>();
  CLI::App* cmd =
      app.add_subcommand("view",
                         "Write one self-contained HTML page (no network needed, opens from file://) that shows a "
                         "world in 3D; with --replay, also the timed motions, plan steps and roadmaps of an "
                         "asymov_replay file (docs/viewer.md). Given a result file of `asymov solve` "
                         "(result.json, docs/result-format.md) instead of a world, shows that result in its world.\n"
                         "Exit codes: 0 written, 2 bad command line, 3 input error, 4 a result of a newer format.");
  cmd->add_option("world", opts->world, "world file (YAML, docs/world-format.md) or result file (result.json)")
      ->required();
  cmd->add_option("-o,--output", opts->output, "the HTML file to write")->required();
  cmd->add_option("--replay", opts->replay, "motions to replay (asymov_replay JSON, docs/viewer.md)");
  cmd->add_option("--title", opts->title, "title of the page (default: the world's name)");
  addVerbosityOptions(*cmd);
  cmd->callback([opts, &exitCode] {
    std::shared_ptr<const geometry::World> world;
    io::ViewContent content;
    if (post::isResultFile(opts->world)) {
      if (!opts->replay.empty())
        throw CLI::ValidationError("--replay", "goes with a world file, not with a result file");
      auto loaded = post::readResultFile(opts->world);
      world = io::loadWorld(loaded.world);
      content = std::move(loaded.content);
    } else {
      world = io::loadWorld(opts->world);
      if (!opts->replay.empty()) content = io::readReplayFile(opts->replay, *world);
    }
    if (!opts->title.empty()) content.title = opts->title;
    io::writeViewHtml(opts->output, *world, content);
    exitCode = toInt(ExitCode::kSuccess);
  });
}

const Registration registration{"view", &addViewCommand};

}  // namespace
}  // namespace asymov::cli
