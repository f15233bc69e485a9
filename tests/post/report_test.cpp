#include "post/report.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "hybrid/planner.hpp"
#include "io/html_export.hpp"
#include "io/world_loader.hpp"
#include "post/postprocess.hpp"
#include "solution_builder.hpp"
#include "support/run_program.hpp"

namespace asymov::post {
namespace {

namespace fs = std::filesystem;
namespace geo = asymov::geometry;
using hybrid::ActionKind;
using nlohmann::json;
using testing::Q;
using testing::SolutionBuilder;
constexpr double kPi = std::numbers::pi;

const std::string kExamples = std::string(ASYMOV_SOURCE_DIR) + "/examples/forklifts/";

std::shared_ptr<const geo::World> forkliftWorld() {
  static auto world = io::loadWorld(kExamples + "world.yaml");
  return world;
}

// A solved result by hand: forklift-2 takes the flat-box by its end-b, lifts and backs away,
// puts it down; meanwhile forklift-1 drives in room A; two symbolic steps, one without robot.
struct Fixture {
  hybrid::PlannerResult result;
  Trajectories trajectories;
  SolveReport report;
};

const Fixture& solved() {
  static const Fixture f = [] {
    Fixture f;
    SolutionBuilder b(forkliftWorld());
    b.motion("forklift-2", {{6.0, -2.6, kPi, 0}, {4.6, -2.6, kPi, 0}})
        .compose("forklift-2", "flat-box", 1)
        .motion("forklift-2", {{4.6, -2.6, kPi, 0.2}, {6.0, -2.6, kPi, 0.2}, {6.0, -2.6, kPi, 0}})
        .decompose("forklift-2")
        .motion("forklift-1", {{-4.0, 0.5, 0, 0}, {-3.0, 0, 0, 0}})
        .symbolic("(report forklift-1)", "forklift-1")
        .symbolic("(tick)", "");
    f.result.status = hybrid::PlannerResult::Status::kSolved;
    f.result.solution = b.done();
    for (const auto& s : f.result.solution->steps) f.result.plan.push_back(s.label);
    f.result.stats.steps = 42;
    f.result.stats.states = 17;
    f.result.stats.collisionChecks = 123456;
    f.result.stats.searchSeconds = 1.23456789;
    f.result.roadmaps = {{"forklift-1/transit", 3, 2, 1}, {"forklift-2/transit", 10, 12, 2}};
    f.result.stopReason = "goal reached";
    f.trajectories = postprocess(forkliftWorld(), *f.result.solution);

    f.report.linksFile = kExamples + "problem1.links.yaml";
    f.report.worldFile = kExamples + "world.yaml";
    f.report.domainFile = kExamples + "domain.pddl";
    f.report.problemFile = kExamples + "problem1.pddl";
    f.report.seed = 7;
    f.report.heuristic = "hybrid";
    f.report.strategy = "auto";
    f.report.result = &f.result;
    f.report.trajectories = &f.trajectories;
    f.report.roadmaps = {{"forklift-1/transit",
                          *forkliftWorld()->findRobot("forklift-1"),
                          {{-5, 0, 0, 0}, {-4, 0.5, 0.1, 0}, {-3, 0, 0, 0}},
                          {{0, 1}, {1, 2}}}};
    return f;
  }();
  return f;
}

fs::path tempDir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("asymov-report-test-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// Removes the temporary folder after the tests of this process (ASYMOV_KEEP_TEST_FILES=1: keeps it).
class TempDirCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    if (const char* keep = std::getenv("ASYMOV_KEEP_TEST_FILES"); keep != nullptr && std::string(keep) == "1") return;
    std::error_code ec;
    fs::remove_all(fs::temp_directory_path() / ("asymov-report-test-" + std::to_string(::getpid())), ec);
  }
};
[[maybe_unused]] const ::testing::Environment* const kCleanup = ::testing::AddGlobalTestEnvironment(new TempDirCleanup);

std::string readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path writeText(const std::string& name, const std::string& text) {
  const fs::path file = tempDir() / name;
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

// The solved result written with writeResultJson, as JSON.
json solvedJson() {
  const fs::path file = tempDir() / "solved.json";
  writeResultJson(file, *forkliftWorld(), solved().report);
  return json::parse(readAll(file));
}

// The InputError readResultFile throws for `doc` (written to `name`), or fails.
InputError readError(const std::string& name, const std::string& text) {
  const fs::path file = writeText(name, text);
  try {
    readResultFile(file);
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, file.string()) << e.what();
    return e;
  }
  ADD_FAILURE() << name << ": no InputError";
  return InputError({}, "none");
}

TEST(ResultJson, HoldsTheProblemThePlanAndTheSchedule) {
  const Fixture& f = solved();
  const json doc = json::parse(resultJson(*forkliftWorld(), f.report));
  EXPECT_EQ(doc["asymov_result"], 1);
  EXPECT_EQ(doc["problem"]["links"], kExamples + "problem1.links.yaml");  // as given
  EXPECT_EQ(doc["seed"], 7);
  EXPECT_EQ(doc["configuration"], json({{"heuristic", "hybrid"}, {"strategy", "auto"}, {"learning", true}}));
  EXPECT_EQ(doc["status"], "solved");
  EXPECT_EQ(doc["stop_reason"], "goal reached");
  EXPECT_EQ(doc["plan"].get<std::vector<std::string>>(), f.result.plan);

  const auto& steps = f.result.solution->steps;
  ASSERT_EQ(doc["steps"].size(), steps.size());
  const std::vector<std::string> kinds = {"motion", "composition", "motion",  "decomposition",
                                          "motion", "symbolic",    "symbolic"};
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const json& s = doc["steps"][i];
    EXPECT_EQ(s["index"], i);
    EXPECT_EQ(s["action"], steps[i].label);
    EXPECT_EQ(s["kind"], kinds[i]);
    EXPECT_NEAR(s["start"].get<double>(), f.trajectories.coordinated[i].start, 1e-6);
    EXPECT_NEAR(s["end"].get<double>(), f.trajectories.coordinated[i].end, 1e-6);
    EXPECT_NEAR(s["sequential_start"].get<double>(), f.trajectories.sequential[i].start, 1e-6);
    EXPECT_NEAR(s["sequential_end"].get<double>(), f.trajectories.sequential[i].end, 1e-6);
    if (steps[i].kind == ActionKind::kMotion)
      EXPECT_GT(s["path_length"].get<double>(), 0.0) << i;
    else
      EXPECT_EQ(s["path_length"], 0.0) << i;
  }
  EXPECT_EQ(doc["steps"][0]["robot"], "forklift-2");
  EXPECT_EQ(doc["steps"][1]["object"], "flat-box");
  EXPECT_TRUE(doc["steps"][0]["object"].is_null());
  EXPECT_TRUE(doc["steps"][6]["robot"].is_null());
  // The metric lengths of the steps add up to the total after shortcutting.
  double total = 0.0;
  for (const json& s : doc["steps"]) total += s["path_length"].get<double>();
  EXPECT_NEAR(total, f.trajectories.pathLengthAfter, 1e-5);

  ASSERT_EQ(doc["robots"].size(), 4u);
  EXPECT_EQ(doc["robots"][0], json({{"name", "forklift-1"}, {"object", false}}));
  EXPECT_EQ(doc["robots"][2], json({{"name", "flat-box"}, {"object", true}}));

  ASSERT_EQ(doc["trajectories"].size(), f.trajectories.tracks.size());
  for (std::size_t k = 0; k < f.trajectories.tracks.size(); ++k) {
    const Track& t = f.trajectories.tracks[k];
    const json& j = doc["trajectories"][k];
    EXPECT_EQ(j["robot"], forkliftWorld()->robot(t.thing).name());
    std::vector<std::string> names;
    for (const geo::Variable& v : forkliftWorld()->robot(t.thing).variables()) names.push_back(v.name);
    EXPECT_EQ(j["variables"].get<std::vector<std::string>>(), names);
    EXPECT_EQ(names.size(), t.configs.front().size());
    ASSERT_EQ(j["times"].size(), t.times.size());
    ASSERT_EQ(j["configurations"].size(), t.configs.size());
    for (std::size_t i = 0; i < t.configs.size(); ++i) {
      ASSERT_EQ(j["configurations"][i].size(), t.configs[i].size());
      for (std::size_t v = 0; v < t.configs[i].size(); ++v)
        EXPECT_NEAR(j["configurations"][i][v].get<double>(), t.configs[i][v], 5e-7);
    }
  }
  EXPECT_NEAR(doc["makespan"]["sequential"].get<double>(), f.trajectories.makespanSequential, 1e-6);
  EXPECT_NEAR(doc["makespan"]["coordinated"].get<double>(), f.trajectories.makespanCoordinated, 1e-6);
  EXPECT_NEAR(doc["path_length"]["before"].get<double>(), f.trajectories.pathLengthBefore, 1e-6);
  EXPECT_EQ(doc["fine_check"]["ok"], f.trajectories.check.ok);
  EXPECT_EQ(doc["fine_check"]["samples"], f.trajectories.check.samples);
  EXPECT_EQ(doc["fine_check"]["collisions"].get<std::vector<std::string>>(), f.trajectories.check.collisions);

  const json& stats = doc["statistics"];
  EXPECT_EQ(stats["steps"], 42);
  EXPECT_EQ(stats["states"], 17);
  EXPECT_EQ(stats["collision_checks"], 123456);
  EXPECT_EQ(stats["search_seconds"], 1.234568);
  for (const char* key : {"learning_actions", "useful_learning", "actions_applied", "evaluations", "pending_woken",
                          "blocked_motions", "adaptations", "reinstantiations", "duplicates", "setup_seconds",
                          "static_seconds", "learning_seconds", "initial_heuristic"})
    EXPECT_TRUE(stats.contains(key)) << key;
  EXPECT_EQ(stats["roadmaps"][1],
            json({{"name", "forklift-2/transit"}, {"nodes", 10}, {"edges", 12}, {"components", 2}}));
  EXPECT_TRUE(doc["explanation"].empty());
  ASSERT_EQ(doc["roadmaps"].size(), 1u);
  EXPECT_EQ(doc["roadmaps"][0]["robot"], "forklift-1");
  EXPECT_EQ(doc["roadmaps"][0]["edges"], json::parse("[[0, 1], [1, 2]]"));
}

TEST(ResultJson, WritesFilePathsRelativeToTheResultFolder) {
  // Inputs and result in one tree: relative paths, found again from the result's folder.
  fs::create_directories(tempDir() / "inputs");
  fs::create_directories(tempDir() / "out");
  fs::copy_file(kExamples + "world.yaml", tempDir() / "inputs" / "world.yaml", fs::copy_options::overwrite_existing);
  SolveReport report = solved().report;
  report.worldFile = (tempDir() / "inputs" / "world.yaml").string();
  report.linksFile = (tempDir() / "inputs" / "." / "problem1.links.yaml").string();
  writeResultJson(tempDir() / "out" / "result.json", *forkliftWorld(), report);
  const json doc = json::parse(readAll(tempDir() / "out" / "result.json"));
  EXPECT_EQ(doc["problem"]["world"], "../inputs/world.yaml");
  EXPECT_EQ(doc["problem"]["links"], "../inputs/problem1.links.yaml");
  EXPECT_TRUE(
      fs::equivalent(readResultFile(tempDir() / "out" / "result.json").world, tempDir() / "inputs" / "world.yaml"));

  // A relative path given relative to the working folder is rewritten for the result's folder.
  const fs::path cwd = fs::current_path();
  fs::current_path(tempDir());
  report.worldFile = "inputs/world.yaml";
  writeResultJson("out/result.json", *forkliftWorld(), report);
  fs::current_path(cwd);
  EXPECT_EQ(json::parse(readAll(tempDir() / "out" / "result.json"))["problem"]["world"], "../inputs/world.yaml");

  // Trees that share only the root: absolute paths.
  const json other = solvedJson();
  const fs::path world = other["problem"]["world"].get<std::string>();
  EXPECT_TRUE(fs::equivalent(world.is_relative() ? tempDir() / world : world, kExamples + "world.yaml")) << world;
  const fs::path temp = tempDir(), examples = kExamples;
  if (*std::next(temp.begin()) != *std::next(examples.begin())) {
    EXPECT_TRUE(world.is_absolute()) << world;
  }
}

TEST(ResultJson, ReadsBackAsTheViewContent) {
  const Fixture& f = solved();
  const fs::path file = tempDir() / "roundtrip.json";
  writeResultJson(file, *forkliftWorld(), f.report);
  const LoadedResult loaded = readResultFile(file);
  EXPECT_TRUE(fs::equivalent(loaded.world, kExamples + "world.yaml")) << loaded.world;
  EXPECT_NO_THROW(io::validateViewContent(*forkliftWorld(), loaded.content));

  const io::ViewContent direct = viewContentOf(*forkliftWorld(), f.report);
  EXPECT_NO_THROW(io::validateViewContent(*forkliftWorld(), direct));
  EXPECT_EQ(loaded.content.title, direct.title);
  EXPECT_EQ(direct.title, "problem1: solved (seed 7)");
  ASSERT_TRUE(loaded.content.replay && direct.replay);
  const io::Replay& a = *loaded.content.replay;
  const io::Replay& b = *direct.replay;

  // Steps: the plan's labels and robots, at their coordinated times.
  ASSERT_EQ(a.steps.size(), f.result.plan.size());
  ASSERT_EQ(b.steps.size(), f.result.plan.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].label, f.result.plan[i]);
    EXPECT_EQ(b.steps[i].label, f.result.plan[i]);
    EXPECT_EQ(a.steps[i].robots, b.steps[i].robots) << i;
    EXPECT_NEAR(a.steps[i].start, f.trajectories.coordinated[i].start, 1e-6);
    EXPECT_NEAR(a.steps[i].end, f.trajectories.coordinated[i].end, 1e-6);
    EXPECT_EQ(b.steps[i].start, f.trajectories.coordinated[i].start);
  }
  EXPECT_EQ(a.steps[0].robots, std::vector<geo::RobotId>{*forkliftWorld()->findRobot("forklift-2")});
  EXPECT_TRUE(a.steps[6].robots.empty());

  // Tracks: forklift-1, forklift-2 and the carried flat-box move; sizes kept.
  ASSERT_EQ(a.tracks.size(), f.trajectories.tracks.size());
  ASSERT_EQ(b.tracks.size(), f.trajectories.tracks.size());
  EXPECT_EQ(a.tracks.size(), 3u);
  for (std::size_t k = 0; k < a.tracks.size(); ++k) {
    const Track& t = f.trajectories.tracks[k];
    EXPECT_EQ(a.tracks[k].robot, t.thing);
    EXPECT_EQ(b.tracks[k].robot, t.thing);
    ASSERT_EQ(a.tracks[k].times.size(), t.times.size());
    ASSERT_EQ(a.tracks[k].configurations.size(), t.configs.size());
    for (std::size_t i = 0; i < t.times.size(); ++i) {
      EXPECT_NEAR(a.tracks[k].times[i], t.times[i], 5e-7);
      ASSERT_EQ(a.tracks[k].configurations[i].size(), t.configs[i].size());
    }
  }

  ASSERT_EQ(a.steps.size(), b.steps.size());
  ASSERT_EQ(loaded.content.roadmaps.size(), 1u);
  EXPECT_EQ(loaded.content.roadmaps[0].name, "forklift-1/transit");
  EXPECT_EQ(loaded.content.roadmaps[0].nodes, f.report.roadmaps[0].nodes);
  EXPECT_EQ(loaded.content.roadmaps[0].edges, f.report.roadmaps[0].edges);
  // The page can be made from it.
  if (io::viewerAvailable()) {
    EXPECT_NO_THROW(io::viewHtml(*forkliftWorld(), loaded.content));
  }
}

// Objects that are gone for a while (a door opened) reach the page by both roads: straight from
// the trajectories and back from the result file, where "to" is null for "to the end".
TEST(ResultJson, AbsencesReachTheViewContent) {
  const Fixture& f = solved();
  Trajectories t = f.trajectories;
  const geo::RobotId box = *forkliftWorld()->findRobot("big-box");
  t.absences = {{box, 1.5, 4.25}, {box, 6.0, std::numeric_limits<double>::infinity()}};
  SolveReport report = f.report;
  report.trajectories = &t;
  const json doc = json::parse(resultJson(*forkliftWorld(), report));
  ASSERT_TRUE(doc["absences"].is_array());
  ASSERT_EQ(doc["absences"].size(), 2u);
  EXPECT_EQ(doc["absences"][0]["object"], "big-box");
  EXPECT_EQ(doc["absences"][0]["to"], 4.25);
  EXPECT_TRUE(doc["absences"][1]["to"].is_null());

  const fs::path file = tempDir() / "absences.json";
  writeResultJson(file, *forkliftWorld(), report);
  const LoadedResult loaded = readResultFile(file);
  for (const io::ViewContent& c : {loaded.content, viewContentOf(*forkliftWorld(), report)}) {
    ASSERT_TRUE(c.replay);
    ASSERT_EQ(c.replay->absences.size(), 2u);
    EXPECT_EQ(c.replay->absences[0].robot, box);
    EXPECT_DOUBLE_EQ(c.replay->absences[0].from, 1.5);
    EXPECT_DOUBLE_EQ(c.replay->absences[0].to, 4.25);
    EXPECT_EQ(c.replay->absences[1].to, std::numeric_limits<double>::infinity());
    const json scene = json::parse(io::viewSceneJson(*forkliftWorld(), c));
    ASSERT_EQ(scene["replay"]["absences"].size(), 2u);
    EXPECT_EQ(scene["replay"]["absences"][0]["robot"], box.index());
    EXPECT_TRUE(scene["replay"]["absences"][1]["to"].is_null());
  }
  // A result file written before absences existed reads as none.
  json old = doc;
  old.erase("absences");
  const fs::path older = tempDir() / "older.json";
  std::ofstream(older) << old.dump();
  ASSERT_TRUE(readResultFile(older).content.replay);
  EXPECT_TRUE(readResultFile(older).content.replay->absences.empty());
  // A bad one is named.
  json bad = doc;
  bad["absences"][0]["to"] = 1.0;  // before its from
  const fs::path wrong = tempDir() / "wrong.json";
  std::ofstream(wrong) << bad.dump();
  try {
    readResultFile(wrong);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("absence 0 (big-box)"), std::string::npos) << e.what();
  }
}

TEST(ResultJson, AnUnsolvedResultHasNoScheduleAndExplainsWhy) {
  hybrid::PlannerResult r;
  r.status = hybrid::PlannerResult::Status::kLimit;
  r.stopReason = "time limit (20 s)";
  r.explanation = {"flat-box-goal: no placement reached", "forklift-1: 2 components"};
  SolveReport report;
  report.linksFile = kExamples + "problem1.links.yaml";
  report.seed = 3;
  report.result = &r;
  report.roadmaps = solved().report.roadmaps;
  const fs::path file = tempDir() / "limit.json";
  writeResultJson(file, *forkliftWorld(), report);
  const json doc = json::parse(readAll(file));
  EXPECT_EQ(doc["status"], "limit");
  EXPECT_TRUE(doc["plan"].empty());
  EXPECT_TRUE(doc["steps"].empty());
  EXPECT_TRUE(doc["trajectories"].empty());
  EXPECT_TRUE(doc["makespan"].is_null());
  EXPECT_TRUE(doc["fine_check"].is_null());
  EXPECT_EQ(doc["explanation"].size(), 2u);
  // No world file given: the world's own source.
  EXPECT_TRUE(fs::equivalent(tempDir() / doc["problem"]["world"].get<std::string>(), kExamples + "world.yaml"));

  const LoadedResult loaded = readResultFile(file);
  EXPECT_FALSE(loaded.content.replay);
  EXPECT_EQ(loaded.content.roadmaps.size(), 1u);
  EXPECT_EQ(loaded.content.title, "problem1: limit (seed 3)");
  EXPECT_FALSE(viewContentOf(*forkliftWorld(), report).replay);
}

TEST(ResultJson, RejectsAReportThatDoesNotFit) {
  SolveReport empty;
  EXPECT_THROW(resultJson(*forkliftWorld(), empty), std::invalid_argument);
  Fixture f = solved();
  f.report.result = &f.result;
  f.report.trajectories = &f.trajectories;
  f.trajectories.coordinated.pop_back();
  EXPECT_THROW(resultJson(*forkliftWorld(), f.report), std::invalid_argument);
  EXPECT_THROW(viewContentOf(*forkliftWorld(), f.report), std::invalid_argument);
  EXPECT_THROW(writeResultJson(tempDir() / "missing" / "r.json", *forkliftWorld(), solved().report), InputError);
}

// A step's `gripper` is what Trajectories::grippers says of it (post-processing makes them from
// a grasp's fingers: tests/post/postprocess_test.cpp), with the variables by name; null elsewhere.
TEST(ResultJson, GripperStepsNameTheirVariables) {
  Fixture f = solved();
  f.report.result = &f.result;
  f.report.trajectories = &f.trajectories;
  ASSERT_TRUE(f.trajectories.grippers.empty());  // the forklifts' grasps have no fingers
  for (const json& s : json::parse(resultJson(*forkliftWorld(), f.report))["steps"])
    EXPECT_TRUE(s["gripper"].is_null()) << s.dump();
  // As if the forks were a gripper that closes from 0 to 0.05 on the pick (step 1).
  f.trajectories.grippers.push_back(GripperStep{1, true, {3}, {0.0}, {0.05}});
  const json doc = json::parse(resultJson(*forkliftWorld(), f.report));
  EXPECT_EQ(doc["steps"][1]["gripper"],
            json({{"action", "close"}, {"variables", {"lift"}}, {"from", {0.0}}, {"to", {0.05}}}));
  EXPECT_TRUE(doc["steps"][3]["gripper"].is_null());
  f.trajectories.grippers.back().variables = {4};  // forklift-2 has 4 values
  EXPECT_THROW(resultJson(*forkliftWorld(), f.report), std::invalid_argument);
  f.trajectories.grippers.back() = GripperStep{6, false, {0}, {0.0}, {1.0}};  // step 6 has no robot
  EXPECT_THROW(resultJson(*forkliftWorld(), f.report), std::invalid_argument);
}

TEST(ReadResultFile, BadJsonSaysLineAndColumn) {
  const InputError e =
      readError("bad-syntax.json", "{\"asymov_result\": 1,\n  \"problem\": {\n    \"world\": oops}}\n");
  EXPECT_EQ(e.where().line, 3) << e.what();
  EXPECT_GT(e.where().column, 1) << e.what();
  EXPECT_NE(std::string(e.what()).find("bad-syntax.json:3:"), std::string::npos) << e.what();

  EXPECT_THROW(readResultFile(tempDir() / "no-such-file.json"), InputError);
}

TEST(ReadResultFile, RejectsWhatIsWrongNamingIt) {
  json good = solvedJson();
  auto expectError = [](const std::string& name, const json& doc, const std::string& part) {
    const InputError e = readError(name, doc.dump(2));
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << name << ": " << e.what();
  };

  json doc = good;
  doc["trajectories"][0]["robot"] = "forklift-9";
  expectError("unknown-track-robot.json", doc, "no robot or object named 'forklift-9'");
  doc = good;
  doc["steps"][2]["robot"] = "forklift-7";
  expectError("unknown-step-robot.json", doc, "'forklift-7'");
  doc = good;
  doc["robots"][1]["name"] = "forklift-8";
  expectError("unknown-robot.json", doc, "'forklift-8'");
  doc = good;
  doc["roadmaps"][0]["robot"] = "forklift-6";
  expectError("unknown-roadmap-robot.json", doc, "'forklift-6'");

  doc = good;
  doc["trajectories"][0]["configurations"][1] = {1.0, 2.0, 3.0};
  expectError("wrong-size.json", doc, "3 values for");
  doc = good;
  doc["trajectories"][0]["times"].erase(0);
  expectError("times-and-configurations.json", doc, "times but");
  doc = good;
  doc["trajectories"][0]["variables"][0] = "base.z";
  expectError("wrong-variables.json", doc, "are not those of 'forklift-");
  doc = good;
  doc["trajectories"][0]["variables"] = "base.x";
  expectError("variables-not-an-array.json", doc, "variables must be an array of strings");
  doc = good;
  doc["trajectories"][0].erase("variables");  // a file written before the key existed
  EXPECT_NO_THROW(readResultFile(writeText("no-variables.json", doc.dump(2))));
  doc = good;
  doc["roadmaps"][0]["edges"][0] = {0, 9};
  expectError("bad-edge.json", doc, "[0, 9]");

  doc = good;
  doc.erase("problem");
  expectError("no-problem.json", doc, "missing \"problem\"");
  doc = good;
  doc["problem"].erase("world");
  expectError("no-world.json", doc, "missing \"world\"");
  doc = good;
  doc["steps"][0].erase("action");
  expectError("no-action.json", doc, "missing \"action\"");
  doc = good;
  doc["steps"][0]["start"] = "soon";
  expectError("bad-start.json", doc, "start must be a number");
  doc = good;
  doc["problem"]["world"] = "nowhere/world.yaml";
  expectError("missing-world.json", doc, "nowhere/world.yaml");
  doc = good;
  doc.erase("asymov_result");
  expectError("not-a-result.json", doc, "asymov_result");
  doc = good;
  doc["asymov_result"] = 2;
  const InputError newer = readError("newer.json", doc.dump());
  EXPECT_TRUE(newer.unsupported()) << newer.what();
  expectError("array.json", json::array(), "JSON object");
}

TEST(ReadResultFile, TellsResultsFromWorlds) {
  solvedJson();
  EXPECT_TRUE(isResultFile(tempDir() / "solved.json"));
  EXPECT_FALSE(isResultFile(kExamples + "world.yaml"));
  EXPECT_TRUE(isResultFile(writeText("result-no-extension", readAll(tempDir() / "solved.json"))));
  EXPECT_FALSE(isResultFile(writeText("world.json", "{\"asymov_world\": 1}")));
  EXPECT_TRUE(isResultFile(writeText("broken.json", "{")));  // reading it will say what is wrong
}

using asymov::testing::ProgramResult;
using asymov::testing::runAsymov;

TEST(ViewResultCommand, WritesThePageOfAResult) {
  if (!io::viewerAvailable()) GTEST_SKIP() << "built without the viewer page (no node/npm)";
  solvedJson();
  const std::string result = (tempDir() / "solved.json").string();
  const std::string page = (tempDir() / "solved.html").string();
  const ProgramResult ok = runAsymov({"view", result, "-o", page});
  ASSERT_EQ(ok.exitCode, 0) << ok.output();
  const std::string html = readAll(page);
  for (const std::string& label : solved().result.plan)
    EXPECT_NE(html.find("\"" + label + "\""), std::string::npos) << label;
  EXPECT_NE(html.find("problem1: solved (seed 7)"), std::string::npos);

  // The world file is found from the result's folder, wherever the program runs.
  SolveReport report = solved().report;
  fs::create_directories(tempDir() / "inputs");
  fs::create_directories(tempDir() / "cli");
  fs::copy_file(kExamples + "world.yaml", tempDir() / "inputs" / "world.yaml", fs::copy_options::overwrite_existing);
  report.worldFile = (tempDir() / "inputs" / "world.yaml").string();
  writeResultJson(tempDir() / "cli" / "result.json", *forkliftWorld(), report);
  const ProgramResult elsewhere =
      runAsymov({"view", "cli/result.json", "-o", "other.html", "--title", "other"}, {.workingDir = tempDir()});
  EXPECT_EQ(elsewhere.exitCode, 0) << elsewhere.output();
  EXPECT_NE(readAll(tempDir() / "other.html").find("\"title\":\"other\""), std::string::npos);

  const ProgramResult withReplay = runAsymov({"view", result, "--replay", result, "-o", page});
  EXPECT_EQ(withReplay.exitCode, 2) << withReplay.output();

  const std::string bad = writeText("cli-bad.json", "{\"asymov_result\": 1,\n \"problem\": [}").string();
  const ProgramResult broken = runAsymov({"view", bad, "-o", page});
  EXPECT_EQ(broken.exitCode, 3) << broken.output();
  EXPECT_NE(broken.output().find(bad + ":2:"), std::string::npos) << broken.output();

  // A world file still works as before.
  const ProgramResult world = runAsymov({"view", kExamples + "world.yaml", "-o", page});
  EXPECT_EQ(world.exitCode, 0) << world.output();
}

}  // namespace
}  // namespace asymov::post
