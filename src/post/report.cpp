#include "post/report.hpp"

#include "io/json_fields.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"
#include "hybrid/result.hpp"
#include "io/world_loader.hpp"
#include "motion/path.hpp"
#include "motion/robot_adapter.hpp"

namespace asymov::post {
namespace {

namespace fs = std::filesystem;
using geometry::RobotId;
using geometry::World;
using hybrid::ActionKind;
using hybrid::PlannerResult;
using nlohmann::json;
// Written in the order of docs/result-format.md.
using ojson = nlohmann::ordered_json;

constexpr int kResultVersion = 1;

// Six decimals: a micrometre, a microradian, a microsecond.
double rounded(double v) {
  if (!std::isfinite(v)) return v;  // dumped as null
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0.0 ? 0.0 : r;  // no "-0.0"
}

ojson roundedArray(const std::vector<double>& values) {
  ojson out = ojson::array();
  for (double v : values) out.push_back(rounded(v));
  return out;
}

bool known(const World& world, RobotId id) {
  return id.valid() && id.index() < static_cast<std::size_t>(world.robotCount());
}

std::string nameOf(const World& world, RobotId id, const std::string& what) {
  if (!known(world, id)) throw std::invalid_argument(what + ": not a robot or object of world '" + world.name() + "'");
  return world.robot(id).name();
}

ojson nameOrNull(const World& world, RobotId id, const std::string& what) {
  if (!id.valid()) return nullptr;
  return nameOf(world, id, what);
}

// "problem1.links.yaml" -> "problem1"
std::string problemName(const std::string& linksFile) {
  std::string name = fs::path(linksFile).filename().string();
  for (const char* suffix : {".links.yaml", ".yaml"})
    if (name.size() > std::string(suffix).size() && name.ends_with(suffix))
      return name.substr(0, name.size() - std::string(suffix).size());
  return name;
}

std::string titleOf(const std::string& linksFile, const std::string& status, std::uint64_t seed) {
  std::string name = problemName(linksFile);
  return (name.empty() ? std::string("asymov") : name) + ": " + status + " (seed " + std::to_string(seed) + ")";
}

double metricLength(const World& world, const hybrid::SolutionStep& step,
                    const std::vector<std::vector<double>>& path) {
  if (path.size() < 2) return 0.0;
  auto space = motion::robotSpace(world, step.mover);
  motion::Path p;
  for (const auto& q : path) p.append(Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size())));
  return p.length(*space);
}

// The times of each step of a schedule (checkReport: one per step).
std::vector<TimedStep> byStep(const std::vector<TimedStep>& schedule) {
  std::vector<TimedStep> out(schedule.size());
  for (const TimedStep& ts : schedule) out[ts.step] = ts;
  return out;
}

// Checks that the parts of `report` fit each other and `world`.
void checkReport(const World& world, const SolveReport& report) {
  if (report.result == nullptr) throw std::invalid_argument("result report: no planner result");
  const PlannerResult& r = *report.result;
  if (report.trajectories == nullptr) return;
  if (!r.solution) throw std::invalid_argument("result report: trajectories without a solution");
  const std::size_t n = r.solution->steps.size();
  const Trajectories& t = *report.trajectories;
  if (t.coordinated.size() != n || t.sequential.size() != n)
    throw std::invalid_argument("result report: " + std::to_string(n) + " steps but " +
                                std::to_string(t.sequential.size()) + " sequential and " +
                                std::to_string(t.coordinated.size()) + " coordinated times");
  if (!t.paths.empty() && t.paths.size() != n)
    throw std::invalid_argument("result report: " + std::to_string(n) + " steps but " + std::to_string(t.paths.size()) +
                                " paths");
  for (const auto* schedule : {&t.sequential, &t.coordinated}) {
    std::vector<bool> seen(n, false);
    for (const TimedStep& ts : *schedule) {
      if (ts.step >= n || seen[ts.step])
        throw std::invalid_argument("result report: a schedule names step " + std::to_string(ts.step) +
                                    " twice or out of range");
      seen[ts.step] = true;
    }
  }
  for (const GripperStep& g : t.grippers) {
    const bool fits = g.step < n && r.solution->steps[g.step].robot.valid() &&
                      g.from.size() == g.variables.size() && g.to.size() == g.variables.size() &&
                      std::all_of(g.variables.begin(), g.variables.end(), [&](int v) {
                        return v >= 0 && v < world.robot(r.solution->steps[g.step].robot).variableCount();
                      });
    if (!fits)
      throw std::invalid_argument("result report: the gripper step of step " + std::to_string(g.step) +
                                  " does not fit the solution (step, robot or variables)");
  }
  for (std::size_t k = 0; k < t.tracks.size(); ++k) {
    const std::string name = nameOf(world, t.tracks[k].thing, "track " + std::to_string(k));
    const std::size_t size = static_cast<std::size_t>(world.robot(t.tracks[k].thing).variableCount());
    for (const auto& q : t.tracks[k].configs)
      if (q.size() != size)
        throw std::invalid_argument("result report: track of '" + name + "' has a configuration of " +
                                    std::to_string(q.size()) + " values, not " + std::to_string(size));
  }
}

// `p` as the result file shows it: relative to `relativeTo` when given and the two share more
// than the root ("/work/a/x.yaml" from "/work/b": "../a/x.yaml"), else absolute
// ("/usr/share/x.yaml" from "/tmp/out").
std::string shownPath(const std::string& p, const std::optional<fs::path>& relativeTo) {
  if (p.empty() || !relativeTo) return p;
  std::error_code ec;
  const fs::path absolute = fs::absolute(p, ec).lexically_normal();
  if (ec) return p;
  const fs::path folder = fs::absolute(*relativeTo, ec).lexically_normal();
  if (ec) return absolute.generic_string();
  auto a = absolute.begin(), b = folder.begin();
  std::size_t shared = 0;
  for (; a != absolute.end() && b != folder.end() && *a == *b; ++a, ++b) ++shared;
  const fs::path relative = absolute.lexically_relative(folder);
  if (shared <= 1 || relative.empty()) return absolute.generic_string();
  return relative.generic_string();
}

// "steps": one entry per step of the solution, with its times when there are trajectories.
ojson stepsJson(const World& world, const PlannerResult& r, const Trajectories* t) {
  const std::vector<TimedStep> coordinated = t != nullptr ? byStep(t->coordinated) : std::vector<TimedStep>{};
  const std::vector<TimedStep> sequential = t != nullptr ? byStep(t->sequential) : std::vector<TimedStep>{};
  ojson steps = ojson::array();
  if (!r.solution) return steps;
  for (std::size_t i = 0; i < r.solution->steps.size(); ++i) {
    const hybrid::SolutionStep& s = r.solution->steps[i];
    const std::string what = "step " + std::to_string(i) + " '" + s.label + "'";
    ojson j;
    j["index"] = i;
    j["action"] = s.label;
    j["kind"] = hybrid::toString(s.kind);
    j["robot"] = nameOrNull(world, s.robot, what + " robot");
    const bool grasp = s.kind == ActionKind::kComposition || s.kind == ActionKind::kDecomposition;
    j["object"] = grasp ? nameOrNull(world, s.object, what + " object") : ojson(nullptr);
    if (t != nullptr) {
      j["start"] = rounded(coordinated[i].start);
      j["end"] = rounded(coordinated[i].end);
      j["sequential_start"] = rounded(sequential[i].start);
      j["sequential_end"] = rounded(sequential[i].end);
    } else {
      j["start"] = j["end"] = j["sequential_start"] = j["sequential_end"] = nullptr;
    }
    double length = 0.0;
    if (s.kind == ActionKind::kMotion)
      length = metricLength(world, s, t != nullptr && !t->paths.empty() ? t->paths[i] : s.path);
    j["path_length"] = rounded(length);
    j["gripper"] = nullptr;
    if (t != nullptr)
      for (const GripperStep& g : t->grippers) {
        if (g.step != i) continue;
        const geometry::Robot& robot = world.robot(s.robot);
        ojson names = ojson::array();
        for (int v : g.variables) names.push_back(robot.variables()[static_cast<std::size_t>(v)].name);
        j["gripper"] = {{"action", g.close ? "close" : "open"},
                        {"variables", std::move(names)},
                        {"from", roundedArray(g.from)},
                        {"to", roundedArray(g.to)}};
      }
    steps.push_back(std::move(j));
  }
  return steps;
}

ojson robotsJson(const World& world) {
  ojson robots = ojson::array();
  for (int i = 0; i < world.robotCount(); ++i) {
    const auto& robot = world.robot(RobotId(i));
    robots.push_back({{"name", robot.name()}, {"object", robot.isObject()}});
  }
  return robots;
}

// The names of a robot's configuration values (Robot::variables()), as a track's "variables".
ojson variableNames(const geometry::Robot& robot) {
  ojson names = ojson::array();
  for (const geometry::Variable& v : robot.variables()) names.push_back(v.name);
  return names;
}

ojson tracksJson(const World& world, const Trajectories* t) {
  ojson tracks = ojson::array();
  if (t != nullptr) {
    for (const Track& track : t->tracks) {
      ojson qs = ojson::array();
      for (const auto& q : track.configs) qs.push_back(roundedArray(q));
      const geometry::Robot& robot = world.robot(track.thing);
      tracks.push_back({{"robot", robot.name()},
                        {"variables", variableNames(robot)},
                        {"times", roundedArray(track.times)},
                        {"configurations", std::move(qs)}});
    }
  }
  return tracks;
}

ojson absencesJson(const World& world, const Trajectories* t) {
  ojson absences = ojson::array();
  if (t != nullptr)
    for (const Absence& a : t->absences)
      absences.push_back({{"object", world.robot(a.thing).name()},
                          {"from", rounded(a.from)},
                          {"to", std::isfinite(a.to) ? ojson(rounded(a.to)) : ojson(nullptr)}});
  return absences;
}

// "makespan", "path_length", "fine_check" and "notes" (null, null, null and [] without trajectories).
void addTrajectorySummary(ojson& doc, const Trajectories* t) {
  if (t != nullptr) {
    doc["makespan"] = {{"sequential", rounded(t->makespanSequential)},
                       {"coordinated", rounded(t->makespanCoordinated)}};
    doc["path_length"] = {{"before", rounded(t->pathLengthBefore)}, {"after", rounded(t->pathLengthAfter)}};
    doc["fine_check"] = {{"ok", t->check.ok},
                         {"time_step", t->check.timeStep},
                         {"resolution", t->check.resolution},
                         {"samples", t->check.samples},
                         {"configurations", t->check.configurations},
                         {"collisions", t->check.collisions}};
    doc["notes"] = t->notes;
  } else {
    doc["makespan"] = doc["path_length"] = doc["fine_check"] = nullptr;
    doc["notes"] = ojson::array();
  }
}

ojson statisticsJson(const PlannerResult& r) {
  const hybrid::PlannerStats& s = r.stats;
  ojson stats = {{"steps", s.steps},
                 {"states", s.states},
                 {"learning_actions", s.learningActions},
                 {"useful_learning", s.usefulLearning},
                 {"actions_applied", s.actionsApplied},
                 {"evaluations", s.evaluations},
                 {"pending_woken", s.pendingWoken},
                 {"blocked_motions", s.blockedMotions},
                 {"adaptations", s.adaptations},
                 {"reinstantiations", s.reinstantiations},
                 {"duplicates", s.duplicates},
                 {"collision_checks", s.collisionChecks},
                 {"setup_seconds", rounded(s.setupSeconds)},
                 {"static_seconds", rounded(s.staticSeconds)},
                 {"search_seconds", rounded(s.searchSeconds)},
                 {"learning_seconds", rounded(s.learningSeconds)},
                 {"initial_heuristic", s.initialHeuristic}};
  ojson summaries = ojson::array();
  for (const hybrid::RoadmapSummary& m : r.roadmaps)
    summaries.push_back({{"name", m.name}, {"nodes", m.nodes}, {"edges", m.edges}, {"components", m.components}});
  stats["roadmaps"] = std::move(summaries);
  return stats;
}

ojson roadmapsJson(const World& world, const std::vector<RoadmapDrawing>& roadmaps) {
  ojson drawings = ojson::array();
  for (std::size_t k = 0; k < roadmaps.size(); ++k) {
    const RoadmapDrawing& d = roadmaps[k];
    ojson nodes = ojson::array();
    for (const auto& q : d.nodes) nodes.push_back(roundedArray(q));
    ojson edges = ojson::array();
    for (const auto& [a, b] : d.edges) edges.push_back({a, b});
    drawings.push_back({{"name", d.name},
                        {"robot", nameOf(world, d.robot, "roadmap " + std::to_string(k) + " '" + d.name + "'")},
                        {"nodes", std::move(nodes)},
                        {"edges", std::move(edges)}});
  }
  return drawings;
}

ojson document(const World& world, const SolveReport& report, const std::optional<fs::path>& relativeTo) {
  checkReport(world, report);
  const PlannerResult& r = *report.result;
  auto path = [&](const std::string& p) { return shownPath(p, relativeTo); };
  ojson doc;
  doc["asymov_result"] = kResultVersion;
  doc["problem"] = {{"links", path(report.linksFile)},
                    {"world", path(report.worldFile.empty() ? world.source() : report.worldFile)},
                    {"domain", path(report.domainFile)},
                    {"problem", path(report.problemFile)}};
  doc["seed"] = report.seed;
  doc["configuration"] = {
      {"heuristic", report.heuristic}, {"strategy", report.strategy}, {"learning", report.learning}};
  doc["status"] = hybrid::toString(r.status);
  doc["stop_reason"] = r.stopReason;
  doc["plan"] = r.plan;
  const Trajectories* t = report.trajectories;
  doc["steps"] = stepsJson(world, r, t);
  doc["robots"] = robotsJson(world);
  doc["trajectories"] = tracksJson(world, t);
  doc["absences"] = absencesJson(world, t);
  addTrajectorySummary(doc, t);
  doc["statistics"] = statisticsJson(r);
  doc["explanation"] = r.explanation;
  if (!report.roadmaps.empty()) doc["roadmaps"] = roadmapsJson(world, report.roadmaps);
  return doc;
}

// Pretty, but an array of numbers on one line: a configuration is one line.
void print(std::string& out, const ojson& j, int indent) {
  auto scalar = [](const ojson& v) { return v.is_number() || v.is_boolean() || v.is_null(); };
  auto newline = [&](int level) {
    out += '\n';
    out.append(static_cast<std::size_t>(level) * 2, ' ');
  };
  if (j.is_object() && !j.empty()) {
    out += '{';
    bool first = true;
    for (const auto& [key, value] : j.items()) {
      if (!first) out += ',';
      first = false;
      newline(indent + 1);
      out += ojson(key).dump() + ": ";
      print(out, value, indent + 1);
    }
    newline(indent);
    out += '}';
  } else if (j.is_array() && !j.empty() && !std::all_of(j.begin(), j.end(), scalar)) {
    out += '[';
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (i > 0) out += ',';
      newline(indent + 1);
      print(out, j[i], indent + 1);
    }
    newline(indent);
    out += ']';
  } else if (j.is_array()) {
    out += '[';
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (i > 0) out += ", ";
      out += j[i].dump(-1, ' ', false, ojson::error_handler_t::replace);
    }
    out += ']';
  } else {
    out += j.dump(-1, ' ', false, ojson::error_handler_t::replace);
  }
}

std::string dump(const ojson& doc) {
  std::string out;
  print(out, doc, 0);
  out += '\n';
  return out;
}

std::string readText(const fs::path& file, const char* what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError({file.string()}, std::string("cannot open the ") + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Reading a result file back: the keys the viewer needs, each of the right type; other keys
// (statistics, fine check, ...) are not the viewer's business and are not checked.
class ResultReader : io::JsonFields {
 public:
  explicit ResultReader(const fs::path& file) : io::JsonFields(file.string()), path_(file) {}

  LoadedResult read(const std::string& text) {
    const json root = io::parseJson(text, file_);
    if (!root.is_object()) fail("a result file is a JSON object");
    if (!root.contains("asymov_result")) fail("not a result file: no \"asymov_result\" key");
    const json& version = root["asymov_result"];
    if (!version.is_number_integer() || version.get<long long>() != kResultVersion)
      throw InputError(
          {file_}, "asymov_result version " + version.dump() + "; this asymov reads " + std::to_string(kResultVersion),
          true);

    LoadedResult out;
    const json& problem = object(required(root, "problem", "the result"), "problem");
    const std::string worldName = string(required(problem, "world", "problem"), "problem world");
    if (worldName.empty()) fail("problem world: empty");
    out.world = fs::path(worldName);
    if (out.world.is_relative()) out.world = path_.parent_path() / out.world;
    std::error_code ec;
    if (!fs::is_regular_file(out.world, ec))
      fail("the world file it names, " + out.world.string() + ", does not exist");
    world_ = io::loadWorld(out.world);
    const World& world = *world_;

    for (const json& r : array(root, "robots", "the result")) {
      const std::string what = "robots[" + std::to_string(robots_++) + "]";
      object(r, what);
      const RobotId id = robot(required(r, "name", what), what + " name");
      if (r.contains("object") && (!r["object"].is_boolean() || r["object"].get<bool>() != world.robot(id).isObject()))
        fail(what + " '" + world.robot(id).name() + "': \"object\" does not match world '" + world.name() + "'");
    }

    const std::string status = root.contains("status") ? string(root["status"], "status") : std::string("?");
    std::uint64_t seed = 0;
    if (root.contains("seed")) {
      if (!root["seed"].is_number_unsigned()) fail("seed must be a non-negative integer");
      seed = root["seed"].get<std::uint64_t>();
    }
    std::string links;
    if (problem.contains("links")) links = string(problem["links"], "problem links");
    out.content.title = titleOf(links, status, seed);

    io::Replay replay;
    for (const json& t : array(root, "trajectories", "the result")) replay.tracks.push_back(track(t));
    for (const json& s : array(root, "steps", "the result"))
      if (auto step = this->step(s)) replay.steps.push_back(std::move(*step));
    for (const json& a : array(root, "absences", "the result")) replay.absences.push_back(absence(a));
    if (!replay.tracks.empty() || !replay.steps.empty() || !replay.absences.empty())
      out.content.replay = std::move(replay);
    for (const json& r : array(root, "roadmaps", "the result")) out.content.roadmaps.push_back(roadmap(r));
    try {
      io::validateViewContent(world, out.content);
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
    return out;
  }

 private:
  const json& object(const json& j, const std::string& what) const {
    if (!j.is_object()) fail(what + " must be a JSON object");
    return j;
  }
  RobotId robot(const json& j, const std::string& what) const { return robotNamed(j, *world_, what); }
  const json& array(const json& j, const char* key, const std::string& what) const {
    return JsonFields::array(j, key, what, /*nullIsEmpty=*/true);
  }

  io::ReplayTrack track(const json& j) {
    std::string what = "trajectories[" + std::to_string(tracks_++) + "]";
    object(j, what);
    io::ReplayTrack t;
    t.robot = robot(required(j, "robot", what), what + " robot");
    what += " (" + world_->robot(t.robot).name() + ")";
    if (j.contains("variables")) checkVariables(j["variables"], world_->robot(t.robot), what);
    t.times = numbers(required(j, "times", what), what + " times");
    const json& qs = required(j, "configurations", what);
    if (!qs.is_array()) fail(what + ": configurations must be an array of configurations");
    for (const json& q : qs) t.configurations.push_back(numbers(q, what + " configuration"));
    return t;
  }

  // A track's "variables" (optional: files before it had none) must be the robot's, in order: a
  // result written for another version of the world is not replayed with the wrong joints.
  void checkVariables(const json& j, const geometry::Robot& robot, const std::string& what) const {
    if (!j.is_array() || !std::all_of(j.begin(), j.end(), [](const json& v) { return v.is_string(); }))
      fail(what + ": variables must be an array of strings");
    const std::span<const geometry::Variable> variables = robot.variables();
    bool same = j.size() == variables.size();
    for (std::size_t i = 0; same && i < variables.size(); ++i) same = j[i].get<std::string>() == variables[i].name;
    if (same) return;
    std::string names;
    for (const geometry::Variable& v : variables) names += (names.empty() ? "" : ", ") + v.name;
    fail(what + ": variables " + j.dump() + " are not those of '" + robot.name() + "' in world '" + world_->name() +
         "' (" + names + ")");
  }

  io::ReplayAbsence absence(const json& j) {
    const std::string what = "absences[" + std::to_string(absences_++) + "]";
    object(j, what);
    io::ReplayAbsence a;
    a.robot = robot(required(j, "object", what), what + " object");
    a.from = number(required(j, "from", what), what + " from");
    a.to = numberOrInfinity(required(j, "to", what), what + " to");
    return a;
  }

  // A step without times (a result written without trajectories) is not shown.
  std::optional<io::ReplayStep> step(const json& j) {
    const std::string what = "steps[" + std::to_string(steps_++) + "]";
    object(j, what);
    io::ReplayStep s;
    s.label = string(required(j, "action", what), what + " action");
    if (j.contains("robot") && !j["robot"].is_null()) s.robots.push_back(robot(j["robot"], what + " robot"));
    const json& start = required(j, "start", what);
    const json& end = required(j, "end", what);
    if (start.is_null() && end.is_null()) return std::nullopt;
    s.start = number(start, what + " start");
    s.end = number(end, what + " end");
    return s;
  }

  io::RoadmapView roadmap(const json& j) {
    const std::string what = "roadmaps[" + std::to_string(roadmaps_++) + "]";
    object(j, what);
    io::RoadmapView r;
    r.name = string(required(j, "name", what), what + " name");
    r.robot = robot(required(j, "robot", what), what + " robot");
    for (const json& q : array(j, "nodes", what)) r.nodes.push_back(numbers(q, what + " node"));
    for (const json& e : array(j, "edges", what)) {
      const auto pair = numbers(e, what + " edge");
      if (pair.size() != 2 || pair[0] != std::floor(pair[0]) || pair[1] != std::floor(pair[1]))
        fail(what + ": an edge is a pair of node indices [a, b]");
      r.edges.emplace_back(static_cast<int>(pair[0]), static_cast<int>(pair[1]));
    }
    return r;
  }

  fs::path path_;
  std::shared_ptr<const World> world_;
  int robots_ = 0;
  int tracks_ = 0;
  int steps_ = 0;
  int absences_ = 0;
  int roadmaps_ = 0;
};

}  // namespace

std::string resultJson(const World& world, const SolveReport& report) {
  return dump(document(world, report, std::nullopt));
}

void writeResultJson(const fs::path& file, const World& world, const SolveReport& report) {
  fs::path folder = file.parent_path();
  if (folder.empty()) folder = ".";
  const std::string text = dump(document(world, report, folder));
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError({file.string()}, "cannot open the file for writing");
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw InputError({file.string()}, "cannot write the file");
}

io::ViewContent viewContentOf(const World& world, const SolveReport& report) {
  checkReport(world, report);
  const PlannerResult& r = *report.result;
  io::ViewContent content;
  content.title = titleOf(report.linksFile, hybrid::toString(r.status), report.seed);
  if (const Trajectories* t = report.trajectories) {
    io::Replay replay;
    for (const Track& track : t->tracks) replay.tracks.push_back({track.thing, track.times, track.configs});
    for (const Absence& a : t->absences) replay.absences.push_back({a.thing, a.from, a.to});
    for (const TimedStep& ts : byStep(t->coordinated)) {  // plan order, as in the result file
      const hybrid::SolutionStep& s = r.solution->steps[ts.step];
      io::ReplayStep step;
      step.label = s.label;
      if (s.robot.valid()) step.robots.push_back(s.robot);
      step.start = ts.start;
      step.end = ts.end;
      replay.steps.push_back(std::move(step));
    }
    content.replay = std::move(replay);
  }
  for (const RoadmapDrawing& d : report.roadmaps) content.roadmaps.push_back({d.name, d.robot, d.nodes, d.edges});
  return content;
}

LoadedResult readResultFile(const fs::path& file) { return ResultReader(file).read(readText(file, "result file")); }

bool isResultFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return file.extension() == ".json";  // reading it will say what is wrong
  std::ostringstream text;
  text << in.rdbuf();
  const json j = json::parse(text.str(), nullptr, false);
  if (j.is_object() && j.contains("asymov_result")) return true;
  if (j.is_object() && j.contains("asymov_world")) return false;
  return file.extension() == ".json";
}

}  // namespace asymov::post
