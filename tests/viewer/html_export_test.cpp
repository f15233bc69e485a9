// The viewer export (src/io/html_export.hpp): the scene data of a world and of a replay, the
// replay file reader's errors, the page, and `asymov view` end to end.
#include "io/html_export.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/world_loader.hpp"
#include "support/run_program.hpp"
#include "support/temp_dir.hpp"

namespace {

using asymov::InputError;
using asymov::geometry::RobotId;
using nlohmann::json;
namespace io = asymov::io;

std::string examplePath() { return std::string(ASYMOV_SOURCE_DIR) + "/examples/worlds/forklift-room.yaml"; }

const asymov::geometry::World& forkliftRoom() {
  static auto world = io::loadWorld(examplePath());
  return *world;
}
RobotId forklift() { return *forkliftRoom().findRobot("forklift-1"); }

void expectNear(const json& actual, std::initializer_list<double> expected, double eps = 1e-6) {
  ASSERT_EQ(actual.size(), expected.size()) << actual.dump();
  std::size_t i = 0;
  for (double e : expected) EXPECT_NEAR(actual[i++].get<double>(), e, eps) << actual.dump();
}
json slice(const json& poses, int link) {
  json out = json::array();
  for (int k = 0; k < 7; ++k) out.push_back(poses[link * 7 + k]);
  return out;
}

TEST(HtmlExport, SceneOfAWorldHasItsBodiesColoursAndInitialLinkPoses) {
  json scene = json::parse(io::viewSceneJson(forkliftRoom()));
  EXPECT_EQ(scene["format"], "asymov-view");
  EXPECT_EQ(scene["version"], 1);
  EXPECT_EQ(scene["title"], "forklift-room");
  EXPECT_TRUE(scene["replay"].is_null());
  EXPECT_TRUE(scene["roadmaps"].empty());
  expectNear(scene["world"]["workspace"]["min"], {-8, -4, 0});
  ASSERT_EQ(scene["statics"].size(), 4u);
  const json& shelf = scene["statics"][3];
  EXPECT_EQ(shelf["name"], "shelf");
  expectNear(shelf["pose"], {5.5, -2.5, 0, 0, 0, 0, 1});
  expectNear(shelf["shapes"][0]["color"], {0x8b / 255.0, 0x5a / 255.0, 0x2b / 255.0, 1}, 1e-6);
  EXPECT_EQ(shelf["shapes"][0]["kind"], "box");
  EXPECT_EQ(shelf["shapes"][0]["name"], "top");
  expectNear(shelf["shapes"][0]["size"], {1.6, 1.2, 0.05});
  EXPECT_FALSE(scene["statics"][0]["collides"].get<bool>());

  ASSERT_EQ(scene["robots"].size(), 2u);
  const json& robot = scene["robots"][0];
  EXPECT_EQ(robot["name"], "forklift-1");
  EXPECT_FALSE(robot["object"].get<bool>());
  ASSERT_EQ(robot["links"].size(), 3u);
  expectNear(robot["links"][0]["shapes"][0]["color"], {0xe0 / 255.0, 0x8a / 255.0, 0x1e / 255.0, 1});
  expectNear(robot["links"][2]["shapes"][0]["color"], {0.3, 0.3, 0.3, 1});
  ASSERT_EQ(robot["initial"].size(), 21u);
  expectNear(slice(robot["initial"], 0), {-5, 0, 0, 0, 0, 0, 1});
  expectNear(slice(robot["initial"], 2), {-5 + 0.65 + 0.05, 0, 0.1, 0, 0, 0, 1});
  const json& box = scene["robots"][1];
  EXPECT_TRUE(box["object"].get<bool>());
  expectNear(box["initial"], {-2, -2, 0, 0, 0, 0, 1});
}

TEST(HtmlExport, ReplayKeyframesAreLinkPosesByForwardKinematics) {
  io::ViewContent content;
  io::Replay replay;
  const double half = std::numbers::pi / 2;
  replay.tracks.push_back({forklift(), {0.0, 2.0}, {{-5, 0, 0, 0}, {-2, 1, half, 0.8}}});
  replay.steps.push_back({"(goto forklift-1 a b)", {forklift()}, 0.0, 2.5});
  content.replay = replay;
  json scene = json::parse(io::viewSceneJson(forkliftRoom(), content));
  const json& r = scene["replay"];
  EXPECT_DOUBLE_EQ(r["duration"].get<double>(), 2.5);  // the last step ends after the last keyframe
  ASSERT_EQ(r["tracks"].size(), 1u);
  EXPECT_EQ(r["tracks"][0]["robot"], 0);
  const json& last = r["tracks"][0]["poses"][1];
  const double s = std::sqrt(0.5);
  expectNear(slice(last, 0), {-2, 1, 0, 0, 0, s, s});
  // Forks: 0.7 m ahead of the chassis (now along +y), 0.1 + 0.8 m up.
  expectNear(slice(last, 2), {-2, 1.7, 0.9, 0, 0, s, s});
  EXPECT_EQ(r["steps"][0]["label"], "(goto forklift-1 a b)");
  EXPECT_EQ(r["steps"][0]["robots"], json::array({0}));
}

TEST(HtmlExport, RoadmapNodesAreDrawnAtTheFirstAttachmentFrame) {
  io::ViewContent content;
  content.roadmaps.push_back({"forklift-1/empty", forklift(), {{0, 0, 0, 0}, {1, 2, 0, 0.5}}, {{0, 1}}});
  json scene = json::parse(io::viewSceneJson(forkliftRoom(), content));
  const json& roadmap = scene["roadmaps"][0];
  EXPECT_EQ(roadmap["name"], "forklift-1/empty");
  // The fork frame: 0.65 + 0.05 + 0.65 m ahead, 0.1 + 0.05 m up, plus the lift.
  expectNear(roadmap["nodes"], {1.35, 0, 0.15, 2.35, 2, 0.65});
  EXPECT_EQ(roadmap["edges"], json::array({0, 1}));
}

TEST(HtmlExport, ContentIsValidatedAgainstTheWorld) {
  auto expectInvalid = [](const io::ViewContent& content, const std::string& part) {
    try {
      io::validateViewContent(forkliftRoom(), content);
      ADD_FAILURE() << "accepted; expected: " << part;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  io::ViewContent wrongSize;
  wrongSize.replay = io::Replay{{{forklift(), {0.0}, {{1, 2, 3}}}}, {}, {}};
  expectInvalid(wrongSize, "3 values for forklift-1, which has 4");
  io::ViewContent backwards;
  backwards.replay = io::Replay{{{forklift(), {1.0, 0.5}, {{0, 0, 0, 0}, {0, 0, 0, 0}}}}, {}, {}};
  expectInvalid(backwards, "times decrease at keyframe 1");
  io::ViewContent twice;
  twice.replay = io::Replay{{{forklift(), {0.0}, {{0, 0, 0, 0}}}, {forklift(), {0.0}, {{0, 0, 0, 0}}}}, {}, {}};
  expectInvalid(twice, "a second track");
  io::ViewContent badStep;
  badStep.replay = io::Replay{{}, {{"x", {forklift()}, 2.0, 1.0}}, {}};
  expectInvalid(badStep, "start <= end");
  io::ViewContent badEdge;
  badEdge.roadmaps.push_back({"r", forklift(), {{0, 0, 0, 0}}, {{0, 1}}});
  expectInvalid(badEdge, "edge [0, 1] names a node that does not exist");
  io::ViewContent unknownRobot;
  unknownRobot.roadmaps.push_back({"r", RobotId(7), {}, {}});
  expectInvalid(unknownRobot, "no such robot");
}

std::string replayError(const std::string& text) {
  try {
    io::parseReplay(text, "r.json", forkliftRoom());
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(HtmlExport, ReplayFileErrorsSayWhereAndWhat) {
  EXPECT_EQ(replayError("{\n  \"asymov_replay\": 1,\n  \"tracks\": [}\n"),
            "r.json:3:14: error: syntax error while parsing value - unexpected '}'; expected '[', "
            "'{', or a literal")
      << replayError("{\n  \"asymov_replay\": 1,\n  \"tracks\": [}\n");
  EXPECT_EQ(replayError(R"({"tracks": []})"), "r.json: error: the replay file needs \"asymov_replay\": 1");
  EXPECT_EQ(replayError(R"({"asymov_replay": 2})"),
            "r.json: unsupported: asymov_replay version 2; this asymov reads 1");
  EXPECT_EQ(replayError(R"({"asymov_replay": 1, "track": []})"),
            "r.json: error: the replay file: unknown key \"track\"");
  EXPECT_EQ(
      replayError(R"({"asymov_replay": 1, "tracks": [{"robot": "nobody", "times": [0], "configurations": [[0]]}]})"),
      "r.json: error: track 0 robot: no robot or object named 'nobody' in world 'forklift-room'");
  EXPECT_EQ(
      replayError(
          R"({"asymov_replay": 1, "tracks": [{"robot": "forklift-1", "times": [0], "configurations": [[0, "x", 0, 0]]}]})"),
      "r.json: error: track 0 (forklift-1) configuration (an element) must be a number");
  EXPECT_EQ(
      replayError(
          R"({"asymov_replay": 1, "tracks": [{"robot": "forklift-1", "times": [0], "configurations": [[0, 0]]}]})"),
      "r.json: error: track 0 (forklift-1) keyframe 0: 2 values for forklift-1, which has 4");
  EXPECT_EQ(replayError(R"({"asymov_replay": 1, "roadmaps": [{"name": "r", "robot": "box", "edges": [[0, 1.5]]}]})"),
            "r.json: error: roadmap 0: an edge is a pair of node indices [a, b]");
  io::ViewContent ok = io::parseReplay(
      R"({"asymov_replay": 1, "title": "t", "steps": [{"label": "s", "robots": ["forklift-1", "box"], "start": 0, "end": 1}]})",
      "r.json", forkliftRoom());
  EXPECT_EQ(ok.title, "t");
  ASSERT_TRUE(ok.replay.has_value());
  EXPECT_EQ(ok.replay->steps.at(0).robots.size(), 2u);
  // Absences: "to" null is to the end; from after to is refused, naming the absence.
  io::ViewContent gone = io::parseReplay(
      R"({"asymov_replay": 1, "absences": [{"robot": "box", "from": 1, "to": null}, {"robot": "box", "from": 0, "to": 0.5}]})",
      "r.json", forkliftRoom());
  ASSERT_TRUE(gone.replay.has_value());
  ASSERT_EQ(gone.replay->absences.size(), 2u);
  EXPECT_EQ(gone.replay->absences[0].to, std::numeric_limits<double>::infinity());
  EXPECT_EQ(gone.replay->absences[1].to, 0.5);
  EXPECT_EQ(replayError(R"({"asymov_replay": 1, "absences": [{"robot": "box", "from": 2, "to": 1}]})"),
            "r.json: error: absence 0 (box): needs 0 <= from <= to (to may be infinite)");
  EXPECT_EQ(replayError(R"({"asymov_replay": 1, "absences": [{"robot": "box", "from": 2}]})"),
            "r.json: error: absence 0: missing \"to\"");
}

TEST(HtmlExport, PageEmbedsTheSceneAndEscapesWhatWouldEndTheScript) {
  if (!io::viewerAvailable()) GTEST_SKIP() << "built without the viewer page (no node/npm)";
  io::ViewContent content;
  content.title = "</script><!-- a title";
  std::string html = io::viewHtml(forkliftRoom(), content);
  EXPECT_EQ(html.rfind("<!doctype html>", 0), 0u);
  EXPECT_EQ(html.find("@@ASYMOV_SCENE_JSON@@"), std::string::npos);
  EXPECT_EQ(html.find("</script><!--"), std::string::npos);
  const std::string open = R"(<script id="asymov-scene" type="application/json">)";
  auto start = html.find(open);
  ASSERT_NE(start, std::string::npos);
  start += open.size();
  auto end = html.find("</script>", start);
  json scene = json::parse(html.substr(start, end - start));
  EXPECT_EQ(scene["title"], "</script><!-- a title");
  // No address outside the page: it must work offline.
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("href=\"http"), std::string::npos);
}

using asymov::testing::ProgramResult;
using asymov::testing::runAsymov;

TEST(ViewCommand, WritesThePageAndReportsBadInput) {
  if (!io::viewerAvailable()) GTEST_SKIP() << "built without the viewer page (no node/npm)";
  const asymov::testing::TempDir dir;
  const std::string page = (dir.path() / "page.html").string();
  const ProgramResult ok = runAsymov({"view", examplePath(), "-o", page});
  EXPECT_EQ(ok.exitCode, 0) << ok.output();
  EXPECT_GT(std::filesystem::file_size(page), 100000u);

  const std::string bad =
      dir.write("bad.json", R"({"asymov_replay": 1, "tracks": [{"robot": "forklift-9"}]})").string();
  const ProgramResult badReplay = runAsymov({"view", examplePath(), "--replay", bad, "-o", page});
  EXPECT_EQ(badReplay.exitCode, 3) << badReplay.output();
  EXPECT_NE(badReplay.output().find("no robot or object named 'forklift-9'"), std::string::npos) << badReplay.output();

  const ProgramResult noOutput = runAsymov({"view", examplePath()});
  EXPECT_EQ(noOutput.exitCode, 2) << noOutput.output();
  const ProgramResult unwritable =
      runAsymov({"view", examplePath(), "-o", (dir.path() / "missing" / "x.html").string()});
  EXPECT_EQ(unwritable.exitCode, 3) << unwritable.output();
}

}  // namespace
