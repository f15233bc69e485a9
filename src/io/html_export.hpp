#pragma once
// The HTML viewer export: one self-contained page (three.js inlined, works offline from file://)
// showing a world, and optionally a timed replay of robot and object motions, plan steps and
// roadmaps. The page template is bundled from viewer/ at build time; this side turns a World and
// its motions into the page's scene data (format: docs/viewer.md), doing all forward kinematics
// here, so that the page only interpolates link poses between keyframes.
//
// A replay can also be read from a small JSON file of configurations (an "asymov_replay" file,
// docs/viewer.md), which is how `asymov view WORLD --replay FILE` and the tests drive it.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "geometry/world.hpp"

namespace asymov::io {

// The motion of one robot or object: its configuration at increasing times (seconds).
struct ReplayTrack {
  geometry::RobotId robot;
  std::vector<double> times;
  std::vector<std::vector<double>> configurations;  // one per time, of the robot's size
};

// One step of a plan, shown in the step list while start <= t < end.
struct ReplayStep {
  std::string label;                      // e.g. "(goto forklift-1 room-a door)"
  std::vector<geometry::RobotId> robots;  // who does it
  double start = 0.0;
  double end = 0.0;
};

// A time during which an object is not there (a door opened: links `effects`); the page hides
// it while from <= t < to. `to` may be +infinity (absent to the end).
struct ReplayAbsence {
  geometry::RobotId robot;
  double from = 0.0;
  double to = 0.0;
};

struct Replay {
  std::vector<ReplayTrack> tracks;  // robots and objects not listed stay at their initial pose
  std::vector<ReplayStep> steps;
  std::vector<ReplayAbsence> absences;
};

// A roadmap drawn as points and segments. Each node is a configuration of `robot`; it is drawn
// at the robot's first attachment frame if it has one (a fork, a gripper), else at the origin of
// its last link.
struct RoadmapView {
  std::string name;
  geometry::RobotId robot;
  std::vector<std::vector<double>> nodes;
  std::vector<std::pair<int, int>> edges;  // node indices
};

struct ViewContent {
  std::string title;  // default: the world's name
  std::optional<Replay> replay;
  std::vector<RoadmapView> roadmaps;
};

// Checks `content` against `world` (known robots, configuration sizes, increasing times, node
// indices) and throws std::invalid_argument saying what is wrong.
void validateViewContent(const geometry::World& world, const ViewContent& content);

// The scene data as JSON text (docs/viewer.md), validated first.
std::string viewSceneJson(const geometry::World& world, const ViewContent& content = {});

// The whole page. Throws std::runtime_error when this program was built without the page
// template (node and npm were missing at configure time).
std::string viewHtml(const geometry::World& world, const ViewContent& content = {});

// Writes viewHtml(world, content) to `file`; throws asymov::InputError when it cannot.
void writeViewHtml(const std::filesystem::path& file, const geometry::World& world, const ViewContent& content = {});

// Reads an asymov_replay JSON file (docs/viewer.md) for `world`; every problem throws
// asymov::InputError naming the file and what is wrong.
ViewContent readReplayFile(const std::filesystem::path& file, const geometry::World& world);
ViewContent parseReplay(const std::string& text, const std::string& fileName, const geometry::World& world);

// True when the page template was bundled into this program.
bool viewerAvailable();

}  // namespace asymov::io
