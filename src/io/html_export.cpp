#include "io/html_export.hpp"
#include "io/json_fields.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "core/error.hpp"

namespace asymov::io {

namespace detail {
// The bundled page (viewer/build.mjs generates its definition); empty when node and npm were
// missing at configure time.
std::string_view viewerTemplate();
}  // namespace detail

namespace {

using geometry::RobotId;
using geometry::World;
using nlohmann::json;

constexpr int kSceneVersion = 1;
constexpr int kReplayVersion = 1;
constexpr std::string_view kScenePlaceholder = "@@ASYMOV_SCENE_JSON@@";

// Six decimals: a micrometre, and about a microradian on quaternions; keeps pages small.
double rounded(double v) {
  double r = std::round(v * 1e6) / 1e6;
  return r == 0.0 ? 0.0 : r;  // no "-0.0"
}

// [x, y, z, qx, qy, qz, qw]
void appendPose(json& out, const Eigen::Isometry3d& pose) {
  Eigen::Quaterniond q(pose.rotation());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d& t = pose.translation();
  for (double v : {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()}) out.push_back(rounded(v));
}

json poseJson(const Eigen::Isometry3d& pose) {
  json out = json::array();
  appendPose(out, pose);
  return out;
}

json linkPosesJson(const geometry::Robot& robot, const std::vector<double>& q) {
  json out = json::array();
  for (const auto& pose : robot.linkPoses(q)) appendPose(out, pose);
  return out;
}

class SceneWriter {
 public:
  json shapes(const std::vector<geometry::Shape>& shapes) {
    json out = json::array();
    for (const auto& s : shapes) {
      json j;
      std::visit(
          [&](const auto& kind) {
            using K = std::decay_t<decltype(kind)>;
            if constexpr (std::is_same_v<K, geometry::Box>) {
              j["kind"] = "box";
              j["size"] = {kind.size.x(), kind.size.y(), kind.size.z()};
            } else if constexpr (std::is_same_v<K, geometry::Cylinder>) {
              j["kind"] = "cylinder";
              j["radius"] = kind.radius;
              j["length"] = kind.length;
            } else if constexpr (std::is_same_v<K, geometry::Sphere>) {
              j["kind"] = "sphere";
              j["radius"] = kind.radius;
            } else {
              j["kind"] = "mesh";
              j["mesh"] = meshIndex(*kind.mesh);
            }
          },
          s.kind);
      if (!s.name.empty()) j["name"] = s.name;
      j["pose"] = poseJson(s.pose);
      j["color"] = {s.color.r, s.color.g, s.color.b, s.color.a};
      out.push_back(std::move(j));
    }
    return out;
  }

  json meshes() const { return meshes_; }

 private:
  int meshIndex(const geometry::TriangleMesh& mesh) {
    auto [it, added] = meshIndex_.emplace(&mesh, static_cast<int>(meshes_.size()));
    if (added) {
      json positions = json::array();
      for (const auto& v : mesh.vertices)
        for (double c : {v.x(), v.y(), v.z()}) positions.push_back(rounded(c));
      json indices = json::array();
      for (const auto& t : mesh.triangles)
        for (int i : t) indices.push_back(i);
      meshes_.push_back(
          {{"source", mesh.source}, {"positions", std::move(positions)}, {"indices", std::move(indices)}});
    }
    return it->second;
  }

  std::map<const geometry::TriangleMesh*, int> meshIndex_;
  json meshes_ = json::array();
};

// Where a roadmap node is drawn (see RoadmapView).
Eigen::Vector3d nodePoint(const geometry::Robot& robot, const std::vector<double>& q) {
  auto poses = robot.linkPoses(q);
  if (!robot.frames().empty()) return robot.framePose(0, poses).translation();
  return poses.back().translation();
}

double replayDuration(const Replay& replay) {
  double duration = 0.0;
  for (const auto& t : replay.tracks) duration = std::max(duration, t.times.back());
  for (const auto& s : replay.steps) duration = std::max(duration, s.end);
  for (const auto& a : replay.absences) duration = std::max(duration, std::isfinite(a.to) ? a.to : a.from);
  return duration;
}

std::string robotName(const World& world, RobotId id) { return world.robot(id).name(); }

void checkRobot(const World& world, RobotId id, const std::string& what) {
  if (!id.valid() || id.index() >= static_cast<std::size_t>(world.robotCount()))
    throw std::invalid_argument(what + ": no such robot or object");
}

void checkConfiguration(const World& world, RobotId id, const std::vector<double>& q, const std::string& what) {
  const auto& robot = world.robot(id);
  if (static_cast<int>(q.size()) != robot.variableCount())
    throw std::invalid_argument(what + ": " + std::to_string(q.size()) + " values for " + robot.name() +
                                ", which has " + std::to_string(robot.variableCount()));
  for (double v : q)
    if (!std::isfinite(v)) throw std::invalid_argument(what + ": a value is not finite");
}

// Strict reading of the replay file: every key known, every value of the right type.
class ReplayReader : JsonFields {
 public:
  ReplayReader(const std::string& fileName, const World& world) : JsonFields(fileName), world_(world) {}

  ViewContent read(const json& root) {
    object(root, "the replay file", {"asymov_replay", "title", "tracks", "steps", "absences", "roadmaps"});
    if (!root.contains("asymov_replay")) fail("the replay file needs \"asymov_replay\": 1");
    const json& version = root["asymov_replay"];
    if (!version.is_number_integer() || version.get<int>() != kReplayVersion)
      throw InputError(
          {file_}, "asymov_replay version " + version.dump() + "; this asymov reads " + std::to_string(kReplayVersion),
          true);
    ViewContent content;
    if (root.contains("title")) content.title = string(root["title"], "title");
    Replay replay;
    for (const json& t : array(root, "tracks", "the replay file")) replay.tracks.push_back(track(t));
    for (const json& s : array(root, "steps", "the replay file")) replay.steps.push_back(step(s));
    for (const json& a : array(root, "absences", "the replay file")) replay.absences.push_back(absence(a));
    if (!replay.tracks.empty() || !replay.steps.empty() || !replay.absences.empty()) content.replay = std::move(replay);
    for (const json& r : array(root, "roadmaps", "the replay file")) content.roadmaps.push_back(roadmap(r));
    try {
      validateViewContent(world_, content);
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
    return content;
  }

 private:
  void object(const json& j, const std::string& what, std::initializer_list<const char*> keys) const {
    if (!j.is_object()) fail(what + " must be a JSON object");
    for (const auto& [key, value] : j.items()) {
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; }))
        fail(what + ": unknown key \"" + key + "\"");
    }
  }
  RobotId robot(const json& j, const std::string& what) const { return robotNamed(j, world_, what); }

  ReplayTrack track(const json& j) {
    std::string what = "track " + std::to_string(tracks_++);
    object(j, what, {"robot", "times", "configurations"});
    ReplayTrack t;
    t.robot = robot(required(j, "robot", what), what + " robot");
    what += " (" + robotName(world_, t.robot) + ")";
    t.times = numbers(required(j, "times", what), what + " times");
    const json& qs = required(j, "configurations", what);
    if (!qs.is_array()) fail(what + ": configurations must be an array of configurations");
    for (const json& q : qs) t.configurations.push_back(numbers(q, what + " configuration"));
    return t;
  }

  ReplayStep step(const json& j) {
    std::string what = "step " + std::to_string(steps_++);
    object(j, what, {"label", "robots", "start", "end"});
    ReplayStep s;
    s.label = string(required(j, "label", what), what + " label");
    for (const json& r : array(j, "robots", what)) s.robots.push_back(robot(r, what + " robot"));
    s.start = number(required(j, "start", what), what + " start");
    s.end = number(required(j, "end", what), what + " end");
    return s;
  }

  ReplayAbsence absence(const json& j) {
    std::string what = "absence " + std::to_string(absences_++);
    object(j, what, {"robot", "from", "to"});
    ReplayAbsence a;
    a.robot = robot(required(j, "robot", what), what + " robot");
    a.from = number(required(j, "from", what), what + " from");
    a.to = numberOrInfinity(required(j, "to", what), what + " to");
    return a;
  }

  RoadmapView roadmap(const json& j) {
    std::string what = "roadmap " + std::to_string(roadmaps_++);
    object(j, what, {"name", "robot", "nodes", "edges"});
    RoadmapView r;
    r.name = string(required(j, "name", what), what + " name");
    r.robot = robot(required(j, "robot", what), what + " robot");
    for (const json& q : array(j, "nodes", what)) r.nodes.push_back(numbers(q, what + " node"));
    for (const json& e : array(j, "edges", what)) {
      auto pair = numbers(e, what + " edge");
      if (pair.size() != 2 || pair[0] != std::floor(pair[0]) || pair[1] != std::floor(pair[1]))
        fail(what + ": an edge is a pair of node indices [a, b]");
      r.edges.emplace_back(static_cast<int>(pair[0]), static_cast<int>(pair[1]));
    }
    return r;
  }

  const World& world_;
  int tracks_ = 0;
  int steps_ = 0;
  int absences_ = 0;
  int roadmaps_ = 0;
};

}  // namespace

void validateViewContent(const World& world, const ViewContent& content) {
  if (content.replay) {
    const Replay& replay = *content.replay;
    std::set<RobotId> tracked;
    for (std::size_t k = 0; k < replay.tracks.size(); ++k) {
      const auto& t = replay.tracks[k];
      std::string what = "track " + std::to_string(k);
      checkRobot(world, t.robot, what);
      what += " (" + robotName(world, t.robot) + ")";
      if (!tracked.insert(t.robot).second)
        throw std::invalid_argument(what + ": a second track for the same robot or object");
      if (t.times.empty()) throw std::invalid_argument(what + ": no keyframe");
      if (t.times.size() != t.configurations.size())
        throw std::invalid_argument(what + ": " + std::to_string(t.times.size()) + " times but " +
                                    std::to_string(t.configurations.size()) + " configurations");
      for (std::size_t i = 0; i < t.times.size(); ++i) {
        if (!std::isfinite(t.times[i]) || t.times[i] < 0)
          throw std::invalid_argument(what + ": times are finite and >= 0");
        if (i > 0 && t.times[i] < t.times[i - 1])
          throw std::invalid_argument(what + ": times decrease at keyframe " + std::to_string(i));
        checkConfiguration(world, t.robot, t.configurations[i], what + " keyframe " + std::to_string(i));
      }
    }
    for (std::size_t k = 0; k < replay.steps.size(); ++k) {
      const auto& s = replay.steps[k];
      std::string what = "step " + std::to_string(k) + " '" + s.label + "'";
      for (RobotId r : s.robots) checkRobot(world, r, what);
      if (!std::isfinite(s.start) || !std::isfinite(s.end) || s.start < 0 || s.end < s.start)
        throw std::invalid_argument(what + ": needs 0 <= start <= end");
    }
    for (std::size_t k = 0; k < replay.absences.size(); ++k) {
      const auto& a = replay.absences[k];
      std::string what = "absence " + std::to_string(k);
      checkRobot(world, a.robot, what);
      what += " (" + robotName(world, a.robot) + ")";
      if (!std::isfinite(a.from) || a.from < 0 || std::isnan(a.to) || a.to < a.from)
        throw std::invalid_argument(what + ": needs 0 <= from <= to (to may be infinite)");
    }
  }
  for (std::size_t k = 0; k < content.roadmaps.size(); ++k) {
    const auto& r = content.roadmaps[k];
    std::string what = "roadmap " + std::to_string(k) + " '" + r.name + "'";
    checkRobot(world, r.robot, what);
    for (std::size_t i = 0; i < r.nodes.size(); ++i)
      checkConfiguration(world, r.robot, r.nodes[i], what + " node " + std::to_string(i));
    for (const auto& [a, b] : r.edges) {
      if (a < 0 || b < 0 || a >= static_cast<int>(r.nodes.size()) || b >= static_cast<int>(r.nodes.size()))
        throw std::invalid_argument(what + ": edge [" + std::to_string(a) + ", " + std::to_string(b) +
                                    "] names a node that does not exist");
    }
  }
}

std::string viewSceneJson(const World& world, const ViewContent& content) {
  validateViewContent(world, content);
  SceneWriter writer;
  json scene;
  scene["format"] = "asymov-view";
  scene["version"] = kSceneVersion;
  scene["title"] = content.title.empty() ? world.name() : content.title;
  const auto& ws = world.workspace();
  scene["world"] = {
      {"name", world.name()},
      {"source", world.source()},
      {"workspace",
       {{"min", {ws.min().x(), ws.min().y(), ws.min().z()}}, {"max", {ws.max().x(), ws.max().y(), ws.max().z()}}}}};

  json statics = json::array();
  for (const auto& body : world.staticBodies()) {
    statics.push_back({{"name", body.name},
                       {"collides", body.collides},
                       {"pose", poseJson(body.pose)},
                       {"shapes", writer.shapes(body.shapes)}});
  }
  scene["statics"] = std::move(statics);

  json robots = json::array();
  for (int i = 0; i < world.robotCount(); ++i) {
    RobotId id(i);
    const auto& robot = world.robot(id);
    json links = json::array();
    for (const auto& link : robot.links())
      links.push_back({{"name", link.name}, {"shapes", writer.shapes(link.shapes)}});
    robots.push_back({{"name", robot.name()},
                      {"object", robot.isObject()},
                      {"links", std::move(links)},
                      {"initial", linkPosesJson(robot, world.initialConfiguration(id))}});
  }
  scene["robots"] = std::move(robots);

  if (content.replay) {
    const Replay& replay = *content.replay;
    json tracks = json::array();
    for (const auto& t : replay.tracks) {
      const auto& robot = world.robot(t.robot);
      json poses = json::array();
      for (const auto& q : t.configurations) poses.push_back(linkPosesJson(robot, q));
      tracks.push_back({{"robot", t.robot.index()}, {"times", t.times}, {"poses", std::move(poses)}});
    }
    json steps = json::array();
    for (const auto& s : replay.steps) {
      json who = json::array();
      for (RobotId r : s.robots) who.push_back(r.index());
      steps.push_back({{"label", s.label}, {"robots", std::move(who)}, {"start", s.start}, {"end", s.end}});
    }
    json absences = json::array();
    for (const auto& a : replay.absences)
      absences.push_back(
          {{"robot", a.robot.index()}, {"from", a.from}, {"to", std::isfinite(a.to) ? json(a.to) : json(nullptr)}});
    scene["replay"] = {{"duration", replayDuration(replay)},
                       {"tracks", std::move(tracks)},
                       {"steps", std::move(steps)},
                       {"absences", std::move(absences)}};
  } else {
    scene["replay"] = nullptr;
  }

  json roadmaps = json::array();
  for (const auto& r : content.roadmaps) {
    const auto& robot = world.robot(r.robot);
    json nodes = json::array();
    for (const auto& q : r.nodes) {
      Eigen::Vector3d p = nodePoint(robot, q);
      for (double v : {p.x(), p.y(), p.z()}) nodes.push_back(rounded(v));
    }
    json edges = json::array();
    for (const auto& [a, b] : r.edges) {
      edges.push_back(a);
      edges.push_back(b);
    }
    roadmaps.push_back(
        {{"name", r.name}, {"robot", r.robot.index()}, {"nodes", std::move(nodes)}, {"edges", std::move(edges)}});
  }
  scene["roadmaps"] = std::move(roadmaps);
  scene["meshes"] = writer.meshes();
  return scene.dump(-1, ' ', false, json::error_handler_t::replace);
}

bool viewerAvailable() { return !detail::viewerTemplate().empty(); }

std::string viewHtml(const World& world, const ViewContent& content) {
  std::string_view page = detail::viewerTemplate();
  if (page.empty())
    throw std::runtime_error(
        "this asymov was built without the viewer page: node and npm were not found when it was "
        "configured (install them, see scripts/packages.txt, and configure again)");
  std::size_t at = page.find(kScenePlaceholder);
  if (at == std::string_view::npos) throw std::logic_error("the bundled viewer page has no scene placeholder");
  std::string data = viewSceneJson(world, content);
  // Inside <script>, "</script" or "<!--" would change how the page is parsed; '<' only occurs
  // inside JSON strings, where \u003c means the same character.
  std::string escaped;
  escaped.reserve(data.size());
  for (char c : data) {
    if (c == '<')
      escaped += "\\u003c";
    else
      escaped += c;
  }
  std::string html;
  html.reserve(page.size() + escaped.size());
  html.append(page.substr(0, at));
  html.append(escaped);
  html.append(page.substr(at + kScenePlaceholder.size()));
  return html;
}

void writeViewHtml(const std::filesystem::path& file, const World& world, const ViewContent& content) {
  std::string html = viewHtml(world, content);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError({file.string()}, "cannot open the file for writing");
  out.write(html.data(), static_cast<std::streamsize>(html.size()));
  out.close();
  if (!out) throw InputError({file.string()}, "cannot write the file");
}

ViewContent parseReplay(const std::string& text, const std::string& fileName, const World& world) {
  return ReplayReader(fileName, world).read(parseJson(text, fileName));
}

ViewContent readReplayFile(const std::filesystem::path& file, const World& world) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError({file.string()}, "cannot open the replay file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseReplay(text.str(), file.string(), world);
}

}  // namespace asymov::io
