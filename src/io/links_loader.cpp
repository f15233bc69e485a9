// Reading a links file (docs/links-format.md): structure, keys, types and values into Links, and
// loadLinkedProblem. The names are resolved and checked against the world and the PDDL by
// validateLinks (links_validation.cpp).
#include "io/links_loader.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include "geometry/pose.hpp"
#include "io/world_loader.hpp"
#include "io/yaml_reader.hpp"
#include "pddl/parser.hpp"

namespace asymov::io {

namespace {

using yaml::Document;
using yaml::Map;

std::string lowerCase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

class Reader {
 public:
  Reader(const Document& doc, std::filesystem::path baseDir) : doc_(doc), base_(std::move(baseDir)) {}

  Links read() {
    Links links;
    links.file = doc_.file();
    Map top(doc_, doc_.root(), "links file",
            {"asymov_links", "world", "domain", "problem", "entities", "compositions", "positions", "effects"});
    YAML::Node version = top.require("asymov_links");
    double v = doc_.number(version, "asymov_links");
    if (v != 1.0)
      throw InputError(doc_.at(version), "links format version " + version.Scalar() + " (this asymov reads 1)", true);
    links.world = path(top.require("world"), "world");
    links.domain = path(top.require("domain"), "domain");
    links.problem = path(top.require("problem"), "problem");
    links.worldWhere = doc_.at(top.get("world"));
    links.domainWhere = doc_.at(top.get("domain"));
    links.problemWhere = doc_.at(top.get("problem"));
    if (top.has("entities")) readEntities(top.get("entities"), links);
    for (const auto& n : doc_.sequence(top.get("compositions"), "compositions", true))
      links.compositions.push_back(composition(n, links));
    for (const auto& n : doc_.sequence(top.get("positions"), "positions", true))
      links.positions.push_back(position(n, links));
    for (const auto& n : doc_.sequence(top.get("effects"), "effects", true)) links.effects.push_back(effect(n));
    return links;
  }

 private:
  std::string name(const YAML::Node& n, const std::string& what) const { return lowerCase(doc_.string(n, what)); }

  std::filesystem::path path(const YAML::Node& n, const std::string& what) const {
    std::filesystem::path p = doc_.string(n, what + " file");
    if (p.is_relative() && !base_.empty()) p = base_ / p;
    return p;
  }

  void readEntities(const YAML::Node& n, Links& links) const {
    if (n.IsNull()) return;
    if (!n.IsMap())
      doc_.fail(n, "expected a map from PDDL objects to world names for entities, got " + Document::kindOf(n));
    std::set<std::string> seen;
    for (const auto& kv : n) {
      LinksEntity e;
      e.name = name(kv.first, "a PDDL object in entities");
      if (!seen.insert(e.name).second) doc_.fail(kv.first, "duplicate entity '" + e.name + "'");
      e.worldName = doc_.string(kv.second, "the world name of '" + e.name + "'");
      e.where = doc_.at(kv.first);
      links.entities.push_back(std::move(e));
    }
  }

  LinksComposition composition(const YAML::Node& n, const Links& links) const {
    Map m(doc_, n, "composition", {"name", "robot", "object", "grasps", "reach", "carry"});
    LinksComposition c;
    c.name = name(m.require("name"), "composition name");
    c.where = doc_.at(m.keyNode("name"));
    if (links.findComposition(c.name)) doc_.fail(m.get("name"), "duplicate composition '" + c.name + "'");
    c.robot = name(m.require("robot"), "composition robot");
    c.object = name(m.require("object"), "composition object");
    for (const auto& g : doc_.sequence(m.get("grasps"), "grasps", true))
      c.graspNames.push_back(doc_.string(g, "a grasp name"));
    if (m.has("grasps") && c.graspNames.empty())
      doc_.fail(m.get("grasps"), "empty grasp list (leave `grasps` out to allow every grasp)");
    if (m.has("reach")) {
      c.reach = doc_.string(m.get("reach"), "a joint group (reach)");
      c.reachWhere = doc_.at(m.get("reach"));
    }
    if (m.has("carry")) {
      if (!m.has("reach")) doc_.fail(m.keyNode("carry"), "`carry` goes with `reach` (the group it holds still)");
      YAML::Node carry = m.get("carry");
      if (!carry.IsMap() || carry.size() == 0)
        doc_.fail(carry, "expected a map from joint names to values for carry, got " + Document::kindOf(carry));
      for (const auto& kv : carry) {
        LinksComposition::JointValue j;
        j.joint = doc_.string(kv.first, "a joint name");
        j.where = doc_.at(kv.first);
        for (const auto& o : c.carryValues)
          if (o.joint == j.joint) doc_.fail(kv.first, "duplicate joint '" + j.joint + "'");
        j.value = doc_.number(kv.second, "the value of joint " + j.joint);
        c.carryValues.push_back(std::move(j));
      }
    }
    return c;
  }

  PlanarRegion region(const YAML::Node& n) const {
    Map m(doc_, n, "region", {"min", "max", "yaw"});
    PlanarRegion r;
    auto lo = doc_.numbers(m.require("min"), "region min [x, y]", 2);
    auto hi = doc_.numbers(m.require("max"), "region max [x, y]", 2);
    r.min = {lo[0], lo[1]};
    r.max = {hi[0], hi[1]};
    if (r.min.x() > r.max.x() || r.min.y() > r.max.y()) doc_.fail(n, "empty region: min must not exceed max");
    if (m.has("yaw")) {
      auto y = doc_.numbers(m.get("yaw"), "region yaw [lo, hi]", 2);
      r.yaw = std::make_pair(y[0], y[1]);
    }
    return r;
  }

  std::vector<std::string> surfaces(const YAML::Node& n) const {
    std::vector<std::string> out;
    if (n.IsScalar()) {
      out.push_back(doc_.string(n, "a support surface"));
      return out;
    }
    for (const auto& s : doc_.sequence(n, "on (support surfaces)")) out.push_back(doc_.string(s, "a support surface"));
    if (out.empty()) doc_.fail(n, "empty list of support surfaces");
    return out;
  }

  PositionSpec spec(const YAML::Node& n) const {
    PositionSpec s;
    if (n.IsScalar()) {
      std::string word = n.Scalar();
      if (word == "initial")
        s.kind = PositionSpec::Kind::kInitial;
      else if (word == "any")
        s.kind = PositionSpec::Kind::kAny;
      else
        doc_.fail(n, "unknown position '" + word +
                         "': expected initial, any, or a map with configuration, pose, region, "
                         "on or grasp-placement");
      return s;
    }
    Map m(doc_, n, "position `at`", {"configuration", "pose", "tolerance", "region", "on", "grasp-placement"});
    int kinds = m.has("configuration") + m.has("pose") + m.has("grasp-placement") +
                (m.has("region") && !m.has("grasp-placement"));
    if (kinds > 1) doc_.fail(n, "`at` takes one of configuration, pose, region, grasp-placement");
    if (m.has("tolerance") && !m.has("pose")) doc_.fail(m.keyNode("tolerance"), "tolerance without pose");
    if (m.has("on") && (m.has("configuration") || m.has("pose")))
      doc_.fail(m.keyNode("on"), "`on` goes with region, grasp-placement or alone");
    if (m.has("on")) s.surfaceNames = surfaces(m.get("on"));
    if (m.has("configuration")) {
      s.kind = PositionSpec::Kind::kConfiguration;
      YAML::Node c = m.get("configuration");
      if (!c.IsMap() || c.size() == 0)
        doc_.fail(c, "expected a map from joint names to values for configuration, got " + Document::kindOf(c));
      for (const auto& kv : c) {
        PositionSpec::JointValues j;
        j.joint = doc_.string(kv.first, "a joint name");
        j.where = doc_.at(kv.first);
        for (const auto& o : s.joints)
          if (o.joint == j.joint) doc_.fail(kv.first, "duplicate joint '" + j.joint + "'");
        if (kv.second.IsSequence()) {
          for (const auto& v : doc_.sequence(kv.second, "values of joint " + j.joint))
            j.values.push_back(doc_.number(v, "a value of joint " + j.joint));
        } else {
          j.values.push_back(doc_.number(kv.second, "the value of joint " + j.joint));
        }
        s.joints.push_back(std::move(j));
      }
    } else if (m.has("pose")) {
      s.kind = PositionSpec::Kind::kPose;
      Map p(doc_, m.get("pose"), "pose", {"xyz", "rpy"});
      Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
      if (p.has("xyz")) {
        auto v = doc_.numbers(p.get("xyz"), "xyz", 3);
        xyz = {v[0], v[1], v[2]};
      }
      if (p.has("rpy")) {
        auto v = doc_.numbers(p.get("rpy"), "rpy", 3);
        rpy = {v[0], v[1], v[2]};
      }
      s.pose = geometry::poseFromXyzRpy(xyz, rpy);
      if (m.has("tolerance")) {
        s.tolerance = doc_.number(m.get("tolerance"), "tolerance");
        if (s.tolerance < 0) doc_.fail(m.get("tolerance"), "negative tolerance");
      }
    } else if (m.has("grasp-placement")) {
      s.kind = PositionSpec::Kind::kGraspPlacement;
      s.object = name(m.get("grasp-placement"), "the object of grasp-placement");
      if (m.has("region")) s.region = region(m.get("region"));
    } else if (m.has("region")) {
      s.kind = PositionSpec::Kind::kRegion;
      s.region = region(m.get("region"));
    } else if (m.has("on")) {
      s.kind = PositionSpec::Kind::kAny;
    } else {
      doc_.fail(n, "`at` is empty: give configuration, pose, region, on or grasp-placement");
    }
    return s;
  }

  LinksPosition position(const YAML::Node& n, const Links& links) const {
    Map m(doc_, n, "position", {"name", "entity", "road", "at"});
    LinksPosition p;
    p.name = name(m.require("name"), "position name");
    p.where = doc_.at(m.keyNode("name"));
    if (links.findPosition(p.name)) doc_.fail(m.get("name"), "duplicate position '" + p.name + "'");
    p.entity = name(m.require("entity"), "position entity");
    YAML::Node road = m.require("road");
    auto r = roadTypeFromName(lowerCase(doc_.string(road, "road type")));
    if (!r)
      doc_.fail(road,
                "unknown road type '" + road.Scalar() + "': expected transit, transfer, grasp-placement or placement");
    p.road = *r;
    p.atWhere = p.where;
    if (m.has("at")) {
      p.atWhere = doc_.at(m.get("at"));
      p.at = spec(m.get("at"));
    }
    return p;
  }

  LinksEffect effect(const YAML::Node& n) const {
    Map m(doc_, n, "effect", {"fact", "obstacle", "present-while"});
    LinksEffect e;
    e.where = doc_.at(m.keyNode("fact"));
    YAML::Node f = m.require("fact");
    std::string text = lowerCase(doc_.string(f, "fact"));
    // "(pred a b)": one ground atom.
    std::vector<std::string> words;
    std::string word;
    bool open = false, closed = false;
    for (char c : text) {
      if (c == '(') {
        if (open) doc_.fail(f, "expected one ground atom such as (door-open door-1) for fact");
        open = true;
      } else if (c == ')') {
        if (!open || closed) doc_.fail(f, "unbalanced parentheses in fact");
        closed = true;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        if (!word.empty()) words.push_back(std::move(word)), word.clear();
        continue;
      } else {
        if (!open || closed) doc_.fail(f, "expected one ground atom such as (door-open door-1) for fact");
        word += c;
        continue;
      }
      if (!word.empty()) words.push_back(std::move(word)), word.clear();
    }
    if (!open || !closed || words.empty()) doc_.fail(f, "expected one ground atom such as (door-open door-1) for fact");
    for (const auto& w : words)
      if (w.front() == '?') doc_.fail(f, "the fact must be ground: '" + w + "' is a variable");
    e.predicate = words.front();
    e.arguments.assign(words.begin() + 1, words.end());
    e.obstacle = doc_.string(m.require("obstacle"), "obstacle");
    e.presentWhile = m.has("present-while") ? doc_.boolean(m.get("present-while"), "present-while") : false;
    return e;
  }

  const Document& doc_;
  std::filesystem::path base_;
};

}  // namespace

Links loadLinks(const std::filesystem::path& file) {
  Document doc = Document::fromFile(file);
  return Reader(doc, file.parent_path()).read();
}

Links loadLinksFromString(const std::string& text, const std::string& fileName, const std::filesystem::path& baseDir) {
  Document doc = Document::fromString(text, fileName);
  return Reader(doc, baseDir).read();
}

LinkedProblem loadLinkedProblem(const std::filesystem::path& linksFile) {
  LinkedProblem out;
  out.links = loadLinks(linksFile);
  auto exists = [](const std::filesystem::path& p, const SourceLocation& where, const char* what) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec))
      throw InputError(where, std::string(what) + " file not found: " + p.string());
  };
  exists(out.links.world, out.links.worldWhere, "world");
  exists(out.links.domain, out.links.domainWhere, "domain");
  exists(out.links.problem, out.links.problemWhere, "problem");
  out.world = loadWorld(out.links.world);
  auto domain = std::make_shared<pddl::Domain>(pddl::parseDomainFile(out.links.domain.string()));
  out.problem = std::make_shared<pddl::Problem>(pddl::parseProblemFile(out.links.problem.string(), *domain));
  out.domain = domain;
  validateLinks(out.links, out.world, *out.domain, *out.problem);
  return out;
}

}  // namespace asymov::io
