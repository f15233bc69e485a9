// asymov view WORLD -o FILE [--replay REPLAY.json]: write a self-contained HTML page (three.js
// inlined, works offline) that shows the world and, with --replay, replays timed motions.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "io/html_export.hpp"
#include "io/world_loader.hpp"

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
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Write one self-contained HTML page (no network needed, opens from file://) that shows a "
      "world in 3D; with --replay, also the timed motions, plan steps and roadmaps of an "
      "asymov_replay file (docs/viewer.md).\n"
      "Exit codes: 0 written, 3 input error.");
  cmd->add_option("world", opts->world, "world file (YAML, docs/world-format.md)")->required();
  cmd->add_option("-o,--output", opts->output, "the HTML file to write")->required();
  cmd->add_option("--replay", opts->replay,
                  "motions to replay (asymov_replay JSON, docs/viewer.md)");
  cmd->add_option("--title", opts->title, "title of the page (default: the world's name)");
  cmd->callback([opts, &exitCode] {
    auto world = io::loadWorld(opts->world);
    io::ViewContent content;
    if (!opts->replay.empty()) content = io::readReplayFile(opts->replay, *world);
    if (!opts->title.empty()) content.title = opts->title;
    io::writeViewHtml(opts->output, *world, content);
    exitCode = toInt(ExitCode::kSuccess);
  });
}

const Registration registration{"view", &addViewCommand};

}  // namespace
}  // namespace asymov::cli
