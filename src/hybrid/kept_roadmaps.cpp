// The roadmaps file (docs/roadmaps-format.md): JSON, read strictly (every defect an InputError
// naming the file and the field), written through a temporary file renamed over the old one.
#include "hybrid/kept_roadmaps.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "core/error.hpp"
#include "io/json_fields.hpp"

namespace asymov::hybrid {

using nlohmann::json;
using ojson = nlohmann::ordered_json;

namespace {

// One letter per node role (NodeRole), in the file's "roles" string.
constexpr const char* kRoleLetters = "sgcka";  // specific, guard, connector, sample (k-PRM), approach

char roleLetter(motion::NodeRole role) { return kRoleLetters[static_cast<int>(role)]; }

class Reader : public io::JsonFields {
 public:
  using JsonFields::JsonFields;

  std::int32_t index(const json& j, std::size_t size, const std::string& what) const {
    if (!j.is_number_integer()) fail(what + " must be an integer");
    const auto v = j.get<std::int64_t>();
    if (v < 0 || static_cast<std::size_t>(v) >= size) fail(fmt::format("{} {} is out of range (0..{})", what, v, size));
    return static_cast<std::int32_t>(v);
  }
  std::uint64_t key(const json& j, const std::string& what) const {
    const auto v = fromHex(string(j, what));
    if (!v) fail(what + " must be 16 lower-case hexadecimal digits");
    return *v;
  }
  double finite(const json& j, const std::string& what) const {
    const double v = number(j, what);
    if (!std::isfinite(v)) fail(what + " must be finite");
    return v;
  }
  template <typename Id>
  std::vector<Id> ids(const json& j, const char* field, std::size_t size, const std::string& what) const {
    std::vector<Id> out;
    for (const json& v : array(j, field, what)) out.emplace_back(index(v, size, what + " \"" + field + "\""));
    return out;
  }

  KeptRoadmap roadmap(const json& j, const std::string& what) const {
    if (!j.is_object()) fail(what + " must be an object");
    KeptRoadmap r;
    r.name = string(required(j, "name", what), what + " \"name\"");
    const json& dim = required(j, "dimension", what);
    if (!dim.is_number_integer() || dim.get<std::int64_t>() <= 0)
      fail(what + " \"dimension\" must be a positive integer");
    r.dimension = dim.get<std::size_t>();
    const json& nodes = array(j, "nodes", what);
    if (nodes.size() % r.dimension != 0)
      fail(fmt::format("{} \"nodes\": {} numbers are not a whole number of nodes of {} values", what, nodes.size(),
                       r.dimension));
    const std::size_t count = nodes.size() / r.dimension;
    r.nodes.assign(count, std::vector<double>(r.dimension));
    for (std::size_t k = 0; k < nodes.size(); ++k)
      r.nodes[k / r.dimension][k % r.dimension] = finite(nodes[k], what + " node value");
    const std::string roles = string(required(j, "roles", what), what + " \"roles\"");
    if (roles.size() != count) fail(fmt::format("{} \"roles\": {} letters for {} nodes", what, roles.size(), count));
    for (char c : roles) {
      const char* at = std::strchr(kRoleLetters, c);
      if (!at || c == '\0') fail(fmt::format("{} \"roles\": unknown role '{}' (one of {})", what, c, kRoleLetters));
      r.roles.push_back(static_cast<motion::NodeRole>(at - kRoleLetters));
    }
    const json& edges = array(j, "edges", what);
    if (edges.size() % 3 != 0) fail(what + " \"edges\" must hold triples (node, node, cost)");
    for (std::size_t k = 0; k < edges.size(); k += 3) {
      KeptRoadmap::Edge e{index(edges[k], count, what + " edge node"), index(edges[k + 1], count, what + " edge node"),
                          finite(edges[k + 2], what + " edge cost")};
      if (e.a == e.b || e.cost < 0.0) fail(fmt::format("{} edge {}: a self loop or a negative cost", what, k / 3));
      r.edges.push_back(e);
    }
    for (const json& v : array(j, "verdicts", what)) {
      const std::string w = what + " verdicts";
      if (!v.is_object()) fail(w + " must be objects");
      KeptVerdicts kv;
      kv.key = key(required(v, "key", w), w + " \"key\"");
      kv.verdicts.freeNodes = ids<motion::NodeId>(v, "free_nodes", count, w);
      kv.verdicts.blockedNodes = ids<motion::NodeId>(v, "blocked_nodes", count, w);
      kv.verdicts.freeEdges = ids<motion::EdgeId>(v, "free_edges", r.edges.size(), w);
      kv.verdicts.blockedEdges = ids<motion::EdgeId>(v, "blocked_edges", r.edges.size(), w);
      r.verdicts.push_back(std::move(kv));
    }
    r.certified = ids<std::int32_t>(j, "certified", r.edges.size(), what);
    r.condemned = ids<std::int32_t>(j, "condemned", r.edges.size(), what);
    return r;
  }

  KeptGrasp grasp(const json& j, const KeptRoadmaps& k, const std::string& what) const {
    if (!j.is_object()) fail(what + " must be an object");
    KeptGrasp g;
    g.placement = index(required(j, "placement", what), k.placements.size(), what + " \"placement\"");
    g.robotIndex = index(required(j, "robot", what), 1u << 20, what + " \"robot\"");
    g.grasp = index(required(j, "grasp", what), 1u << 20, what + " \"grasp\"");
    g.transitUnit = index(required(j, "transit", what), k.roadmaps.size(), what + " \"transit\"");
    g.transferUnit = index(required(j, "transfer", what), k.roadmaps.size(), what + " \"transfer\"");
    g.transitNode = index(required(j, "transit_node", what),
                          k.roadmaps[static_cast<std::size_t>(g.transitUnit)].nodes.size(), what + " \"transit_node\"");
    g.transferNode =
        index(required(j, "transfer_node", what), k.roadmaps[static_cast<std::size_t>(g.transferUnit)].nodes.size(),
              what + " \"transfer_node\"");
    return g;
  }

  KeptRoadmaps document(const json& doc) const {
    if (!doc.is_object()) fail("not a roadmaps file (a JSON object with \"asymov_roadmaps\" expected)");
    const json& version = required(doc, "asymov_roadmaps", "the roadmaps file");
    if (!version.is_number_integer()) fail("\"asymov_roadmaps\" must be the format version, an integer");
    if (version.get<std::int64_t>() != kKeptRoadmapsVersion)
      throw InputError(SourceLocation{file_},
                       fmt::format("roadmaps format version {}; this asymov reads version {} only",
                                   version.get<std::int64_t>(), kKeptRoadmapsVersion),
                       true);
    KeptRoadmaps k;
    k.source = file_;
    k.world = string(required(doc, "world", "the roadmaps file"), "\"world\"");
    const json& f = required(doc, "fingerprint", "the roadmaps file");
    k.fingerprint.staticWorld = key(required(f, "static_world", "\"fingerprint\""), "fingerprint \"static_world\"");
    k.fingerprint.robots = key(required(f, "robots", "\"fingerprint\""), "fingerprint \"robots\"");
    k.fingerprint.compositions = key(required(f, "compositions", "\"fingerprint\""), "fingerprint \"compositions\"");
    k.fingerprint.validity = key(required(f, "validity", "\"fingerprint\""), "fingerprint \"validity\"");
    const json& roadmaps = array(doc, "roadmaps", "the roadmaps file");
    for (std::size_t i = 0; i < roadmaps.size(); ++i)
      k.roadmaps.push_back(roadmap(roadmaps[i], fmt::format("roadmap {}", i)));
    for (const json& p : array(doc, "placements", "the roadmaps file")) {
      const std::string what = fmt::format("placement {}", k.placements.size());
      if (!p.is_object()) fail(what + " must be an object");
      KeptPlacement kp;
      kp.objectIndex = index(required(p, "object", what), 1u << 20, what + " \"object\"");
      kp.surface = index(required(p, "surface", what), 1u << 20, what + " \"surface\"");
      const json& pose = required(p, "pose", what);
      if (!pose.is_array() || pose.size() != 12) fail(what + " \"pose\" must be 12 numbers (3 rows of 4)");
      for (std::size_t i = 0; i < 12; ++i) kp.pose[i] = finite(pose[i], what + " \"pose\"");
      k.placements.push_back(kp);
    }
    for (const json& g : array(doc, "grasps", "the roadmaps file"))
      k.grasps.push_back(grasp(g, k, fmt::format("grasp {}", k.grasps.size())));
    return k;
  }
};

ojson roadmapJson(const KeptRoadmap& r) {
  ojson nodes = ojson::array(), edges = ojson::array(), verdicts = ojson::array();
  std::string roles;
  for (std::size_t n = 0; n < r.nodes.size(); ++n) {
    for (double v : r.nodes[n]) nodes.push_back(v);
    roles += roleLetter(r.roles[n]);
  }
  for (const KeptRoadmap::Edge& e : r.edges) {
    edges.push_back(e.a);
    edges.push_back(e.b);
    edges.push_back(e.cost);
  }
  auto values = [](const auto& ids) {
    ojson out = ojson::array();
    for (const auto& id : ids) out.push_back(id.value());
    return out;
  };
  for (const KeptVerdicts& kv : r.verdicts)
    verdicts.push_back({{"key", toHex(kv.key)},
                        {"free_nodes", values(kv.verdicts.freeNodes)},
                        {"blocked_nodes", values(kv.verdicts.blockedNodes)},
                        {"free_edges", values(kv.verdicts.freeEdges)},
                        {"blocked_edges", values(kv.verdicts.blockedEdges)}});
  return {{"name", r.name},           {"dimension", r.dimension},  {"nodes", std::move(nodes)},
          {"roles", roles},           {"edges", std::move(edges)}, {"verdicts", std::move(verdicts)},
          {"certified", r.certified}, {"condemned", r.condemned}};
}

}  // namespace

KeptRoadmaps readKeptRoadmaps(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(SourceLocation{file.string()}, "cannot open the roadmaps file");
  std::stringstream text;
  text << in.rdbuf();
  const std::string name = file.string();
  const json doc = io::parseJson(text.str(), name);
  try {
    return Reader(name).document(doc);
  } catch (const json::exception& e) {
    throw InputError(SourceLocation{name}, std::string("malformed roadmaps file: ") + e.what());
  }
}

void writeKeptRoadmaps(const std::filesystem::path& file, const KeptRoadmaps& k) {
  ojson roadmaps = ojson::array(), placements = ojson::array(), grasps = ojson::array();
  for (const KeptRoadmap& r : k.roadmaps) roadmaps.push_back(roadmapJson(r));
  for (const KeptPlacement& p : k.placements)
    placements.push_back({{"object", p.objectIndex}, {"surface", p.surface}, {"pose", p.pose}});
  for (const KeptGrasp& g : k.grasps)
    grasps.push_back({{"placement", g.placement},
                      {"robot", g.robotIndex},
                      {"grasp", g.grasp},
                      {"transit", g.transitUnit},
                      {"transit_node", g.transitNode},
                      {"transfer", g.transferUnit},
                      {"transfer_node", g.transferNode}});
  ojson doc;
  doc["asymov_roadmaps"] = kKeptRoadmapsVersion;
  doc["world"] = k.world;
  doc["fingerprint"] = {{"static_world", toHex(k.fingerprint.staticWorld)},
                        {"robots", toHex(k.fingerprint.robots)},
                        {"compositions", toHex(k.fingerprint.compositions)},
                        {"validity", toHex(k.fingerprint.validity)}};
  doc["roadmaps"] = std::move(roadmaps);
  doc["placements"] = std::move(placements);
  doc["grasps"] = std::move(grasps);
  const std::filesystem::path temporary = file.string() + fmt::format(".{}.tmp", static_cast<long>(getpid()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
      throw InputError(SourceLocation{file.string()}, "cannot write the roadmaps file (" + temporary.string() + ")");
    out << doc.dump() << '\n';
    out.close();
    if (!out) throw InputError(SourceLocation{file.string()}, "cannot write the roadmaps file (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw InputError(SourceLocation{file.string()}, "cannot write the roadmaps file: " + ec.message());
  }
}

}  // namespace asymov::hybrid
