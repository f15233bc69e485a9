#include "io/generate.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <system_error>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/error.hpp"
#include "io/links_loader.hpp"
#include "io/world_loader.hpp"
#include "io/yaml_reader.hpp"
#include "pddl/parser.hpp"

namespace asymov::io {

namespace {

using yaml::Document;
using yaml::Map;

// One way to reach a goal: the `at` of a goal position in YAML flow style. `suffix` names the
// position (`o-goal` when empty, else `o-goal-<suffix>`, an option of `any-of`); `empty`: a region
// that no configuration satisfies (min above max), an option the generator drops.
struct GoalOption {
  std::string suffix, at;
  bool empty = false;
  std::string where;  // meta file name:line of the option, for the note on a dropped one
};

struct MetaObject {
  std::string name;
  bool movable = true;
  std::vector<GoalOption> goal;  // none: no goal; several (`any-of`): a disjunction
  std::vector<std::pair<std::string, std::string>> placements;  // extra (name, at)
  std::optional<std::string> aside;  // `aside:` instead of the default (an at; "" with `aside: false`: none)
  std::vector<std::pair<std::string, YAML::Node>> neverOn;  // objects it may not be put on (`never-on`)
  YAML::Node node;  // its entry in the meta file, for errors
};

// A static support surface that holds one object at a time (a meta file's `spots`: a peg).
struct Spot {
  int surface = -1;  // index into World::surfaces()
  std::string name;  // its PDDL name: the body's, or "<body>-<surface>" when the body has several
};

struct MetaRobot {
  std::string name;
  std::vector<GoalOption> goal;
  std::vector<std::string> hands;  // attachment frames it holds objects with (`hands`; none: every one)
  YAML::Node handsNode;
};

std::string flow(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetSeqFormat(YAML::Flow);
  out.SetMapFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

bool pddlName(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' ||
          c == '_'))
      return false;
  return true;
}

std::filesystem::path relativeTo(const std::filesystem::path& file, const std::filesystem::path& dir) {
  auto abs = std::filesystem::absolute(file).lexically_normal();
  auto base = std::filesystem::absolute(dir.empty() ? std::filesystem::path(".") : dir).lexically_normal();
  return abs.lexically_relative(base);
}

// What a meta file says, checked against its world.
struct Meta {
  std::string name;
  std::filesystem::path worldFile;
  std::shared_ptr<const geometry::World> world;
  std::vector<MetaRobot> robots;
  std::vector<MetaObject> objects;
  std::set<std::string> names;  // of the robots and objects
  bool stacking = false;         // an object of the problem may rest on another (stackDomainText)
  bool restingRules = false;     // some object has `never-on` (stackDomainText(true))
  std::vector<Spot> spots;
  // The domain with stacking facts: objects rest on each other, or there are spots.
  bool stackDomain() const { return stacking || !spots.empty(); }
};

// The support surfaces `object` may rest on, by its placements.
std::vector<int> placementSurfaces(const geometry::World& world, geometry::RobotId object) {
  std::vector<int> out;
  for (const auto& pl : world.placements(object))
    for (int s : pl.surfaces)
      if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  return out;
}

// The name at `n` is a PDDL name of a robot (or, with `object`, an object) of the world.
void checkWorldName(const Document& doc, const geometry::World& world, const YAML::Node& n, const std::string& s,
                    bool object) {
  if (!pddlName(s)) doc.fail(n, "'" + s + "' is not a lower-case PDDL name");
  auto id = world.findRobot(s);
  if (!id || world.robot(*id).isObject() != object)
    doc.fail(n, std::string("the world ") + world.source() + " has no " + (object ? "object" : "robot") + " named '" +
                    s + "'");
}

// A goal: one `at`, or `{any-of: [{name, at}, ...]}` (a disjunction: the entity ends at one of
// them). An option's region may be empty (min above max: "wholly inside" a region narrower than
// the object); such an option is dropped, and at least one must remain.
std::vector<GoalOption> readGoal(const Document& doc, const YAML::Node& n) {
  if (!n.IsMap() || !n["any-of"]) return {GoalOption{"", flow(n), false, ""}};
  Map m(doc, n, "goal", {"any-of"});
  std::vector<GoalOption> out;
  std::set<std::string> names;
  for (const auto& on : doc.sequence(m.get("any-of"), "any-of")) {
    Map om(doc, on, "goal option", {"name", "at"});
    GoalOption o;
    o.suffix = doc.string(om.require("name"), "goal option name");
    if (!pddlName(o.suffix)) doc.fail(om.get("name"), "'" + o.suffix + "' is not a lower-case PDDL name");
    if (!names.insert(o.suffix).second) doc.fail(om.get("name"), "duplicate goal option '" + o.suffix + "'");
    const YAML::Node at = om.require("at");
    o.at = flow(at);
    const SourceLocation at0 = doc.at(on);
    o.where = std::filesystem::path(at0.file).filename().string() + ":" + std::to_string(at0.line);
    if (at.IsMap() && at["region"] && at["region"].IsMap()) {
      Map rm(doc, at["region"], "region", {"min", "max", "yaw"});
      auto lo = doc.numbers(rm.require("min"), "region min [x, y]", 2);
      auto hi = doc.numbers(rm.require("max"), "region max [x, y]", 2);
      o.empty = lo[0] > hi[0] || lo[1] > hi[1];
    }
    out.push_back(std::move(o));
  }
  if (out.empty()) doc.fail(m.get("any-of"), "any-of needs at least one option");
  if (std::all_of(out.begin(), out.end(), [](const GoalOption& o) { return o.empty; }))
    doc.fail(m.get("any-of"), "every option of any-of is an empty region: the goal cannot be reached");
  return out;
}

void readRobots(const Document& doc, const Map& top, Meta& meta) {
  for (const auto& n : doc.sequence(top.require("robots"), "robots")) {
    MetaRobot r;
    YAML::Node nameNode = n;
    if (n.IsMap()) {
      Map m(doc, n, "robot", {"name", "goal", "hands"});
      nameNode = m.require("name");
      if (m.has("goal")) r.goal = readGoal(doc, m.get("goal"));
      r.handsNode = m.get("hands");
      for (const auto& h : doc.sequence(m.get("hands"), "hands", true))
        r.hands.push_back(doc.string(h, "hand (an attachment frame)"));
    }
    r.name = doc.string(nameNode, "robot name");
    checkWorldName(doc, *meta.world, nameNode, r.name, false);
    const geometry::Robot& robot = meta.world->robot(*meta.world->findRobot(r.name));
    for (std::size_t k = 0; k < r.hands.size(); ++k)
      if (std::none_of(robot.frames().begin(), robot.frames().end(),
                       [&](const geometry::AttachmentFrame& f) { return f.name == r.hands[k]; }))
        doc.fail(r.handsNode[k], "robot '" + r.name + "' has no attachment frame named '" + r.hands[k] + "'");
    if (!meta.names.insert(r.name).second) doc.fail(nameNode, "duplicate '" + r.name + "'");
    meta.robots.push_back(std::move(r));
  }
}

void readObjects(const Document& doc, const Map& top, Meta& meta) {
  for (const auto& n : doc.sequence(top.get("objects"), "objects", true)) {
    Map m(doc, n, "object", {"name", "goal", "movable", "placements", "aside", "never-on"});
    MetaObject o;
    o.node = n;
    o.name = doc.string(m.require("name"), "object name");
    checkWorldName(doc, *meta.world, m.get("name"), o.name, true);
    if (!meta.names.insert(o.name).second) doc.fail(m.get("name"), "duplicate '" + o.name + "'");
    if (m.has("movable")) o.movable = doc.boolean(m.get("movable"), "movable");
    if (m.has("goal")) o.goal = readGoal(doc, m.get("goal"));
    for (const auto& pn : doc.sequence(m.get("placements"), "placements", true)) {
      Map pm(doc, pn, "placement", {"name", "at"});
      std::string pname = doc.string(pm.require("name"), "placement name");
      if (!pddlName(pname)) doc.fail(pm.get("name"), "'" + pname + "' is not a lower-case PDDL name");
      o.placements.emplace_back(pname, flow(pm.require("at")));
    }
    if (!o.movable && !o.placements.empty())
      doc.fail(m.get("placements"), "a fixed object (movable: false) has no other placement");
    if (m.has("aside")) {
      const YAML::Node& a = m.get("aside");
      if (!o.movable) doc.fail(a, "a fixed object (movable: false) is never put aside");
      if (a.IsScalar() && a.Scalar() == "false")
        o.aside = "";
      else if (a.IsMap())
        o.aside = flow(a);
      else
        doc.fail(a, "aside: an `at` map (where the object is put out of the way) or false (nowhere)");
    }
    for (const auto& u : doc.sequence(m.get("never-on"), "never-on", true)) {
      o.neverOn.emplace_back(doc.string(u, "never-on object"), u);
      meta.restingRules = true;
    }
    meta.objects.push_back(std::move(o));
  }
}

// `spots: [surface, ...]`: static surfaces that hold one object at a time.
void readSpots(const Document& doc, const Map& top, Meta& meta) {
  const auto& surfaces = meta.world->surfaces();
  for (const auto& n : doc.sequence(top.get("spots"), "spots", true)) {
    const std::string name = doc.string(n, "spot (a support surface)");
    const std::optional<int> s = meta.world->findSurface(name);
    if (!s) doc.fail(n, "the world " + meta.world->source() + " has no support surface named '" + name + "'");
    const geometry::SupportSurface& surface = surfaces[static_cast<std::size_t>(*s)];
    if (surface.onObject()) doc.fail(n, "spot '" + name + "' is on a movable object: a spot is a static surface");
    if (std::any_of(meta.spots.begin(), meta.spots.end(), [&](const Spot& x) { return x.surface == *s; }))
      doc.fail(n, "duplicate spot '" + name + "'");
    const std::string body = name.substr(0, name.find('/'));
    const bool alone = std::count_if(surfaces.begin(), surfaces.end(), [&](const geometry::SupportSurface& f) {
                         return !f.onObject() && f.body == surface.body;
                       }) == 1;
    std::string pddl = alone ? body : body + "-" + name.substr(name.find('/') + 1);
    if (!pddlName(pddl) || meta.names.count(pddl))
      doc.fail(n, "spot '" + name + "' gives the PDDL name '" + pddl + "', which is not a free lower-case PDDL name");
    meta.names.insert(pddl);
    meta.spots.push_back({*s, pddl});
  }
}

// Reads the meta file; sets the output file names of `out`.
Meta readMeta(const Document& doc, const std::filesystem::path& metaFile, GeneratedProblem& out) {
  const auto dir = metaFile.parent_path();
  Map top(doc, doc.root(), "meta file",
          {"asymov_meta", "name", "world", "domain", "problem", "links", "robots", "objects", "spots"});
  YAML::Node version = top.require("asymov_meta");
  if (doc.number(version, "asymov_meta") != 1.0)
    throw InputError(doc.at(version), "meta format version " + version.Scalar() + " (this asymov reads 1)", true);
  Meta meta;
  meta.name = doc.string(top.require("name"), "problem name");
  if (!pddlName(meta.name)) doc.fail(top.get("name"), "problem name '" + meta.name + "' is not a lower-case PDDL name");
  auto file = [&](const char* key) {
    std::filesystem::path p = doc.string(top.require(key), std::string(key) + " file");
    return p.is_relative() ? dir / p : p;
  };
  meta.worldFile = file("world");
  out.domainFile = file("domain");
  out.problemFile = file("problem");
  out.linksFile = file("links");
  {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(meta.worldFile, ec))
      doc.fail(top.get("world"), "world file not found: " + meta.worldFile.string());
  }
  meta.world = loadWorld(meta.worldFile);
  readRobots(doc, top, meta);
  readObjects(doc, top, meta);
  readSpots(doc, top, meta);
  bool anyGoal = false;
  for (const auto& r : meta.robots) anyGoal |= !r.goal.empty();
  for (const auto& o : meta.objects) anyGoal |= !o.goal.empty();
  if (!anyGoal) doc.fail(doc.root(), "no goal: give an object a goal or a robot a goal configuration");
  for (const auto& o : meta.objects)
    for (int s : placementSurfaces(*meta.world, *meta.world->findRobot(o.name)))
      if (meta.world->surfaces()[static_cast<std::size_t>(s)].onObject()) meta.stacking = true;
  for (const auto& o : meta.objects)
    for (const auto& [u, where] : o.neverOn) {
      if (u == o.name) doc.fail(where, "never-on: '" + o.name + "' names itself");
      if (std::none_of(meta.objects.begin(), meta.objects.end(), [&](const MetaObject& x) { return x.name == u; }))
        doc.fail(where, "never-on: '" + u + "' is not an object of this meta file");
      if (!meta.stacking) doc.fail(where, "never-on: no object of this problem rests on another (no stacking)");
    }
  return meta;
}

// The positions, compositions and facts of a basic problem.
struct BasicFacts {
  struct Position {
    std::string name, entity, road, at;
  };
  struct Composition {
    std::string name, robot, object;
    std::vector<std::string> grasps;  // none: every usable one
  };
  std::vector<Position> positions;
  std::vector<Composition> comps;
  std::vector<std::pair<std::string, std::string>> paths, connections;
  std::vector<std::string> initial, goals, specific;
  std::vector<std::string> notes;  // comments of the problem file: goal options left out

  void bothWays(std::vector<std::pair<std::string, std::string>>& list, const std::string& a, const std::string& b) {
    list.emplace_back(a, b);
    list.emplace_back(b, a);
  }
};

// The start position of `name` (where it is at first) and its goal positions when it has a goal
// (one per option of `any-of` that is not empty: the goal is their disjunction); the positions
// it owns.
std::vector<std::string> addStartAndGoal(const std::string& name, const std::string& road,
                                         const std::vector<GoalOption>& goal, BasicFacts& f) {
  std::vector<std::string> own{name + "-start"};
  f.positions.push_back({name + "-start", name, road, "initial"});
  f.specific.push_back("(is-specific-pos " + name + "-start init)");
  f.initial.push_back("(on " + name + " " + name + "-start)");
  std::vector<std::string> atoms;
  for (const GoalOption& o : goal) {
    const std::string p = name + "-goal" + (o.suffix.empty() ? "" : "-" + o.suffix);
    if (o.empty) {
      f.notes.push_back(p + " left out: its region (" + o.where + ") is empty, no placement satisfies it");
      continue;
    }
    f.positions.push_back({p, name, road, o.at});
    f.specific.push_back("(is-specific-pos " + p + " goal)");
    atoms.push_back("(on " + name + " " + p + ")");
    own.push_back(p);
  }
  if (atoms.size() == 1) f.goals.push_back(atoms[0]);
  if (atoms.size() > 1) {
    std::string g = "(or";
    for (const auto& a : atoms) g += " " + a;
    f.goals.push_back(g + ")");
  }
  return own;
}

// The grasps of `o` that `r` holds with one of its hands (every one without `hands`).
std::vector<std::string> handGrasps(const Document& doc, const Meta& meta, const MetaRobot& r, const MetaObject& o) {
  std::vector<std::string> out;
  if (r.hands.empty()) return out;
  const geometry::World& w = *meta.world;
  const geometry::RobotId robot = *w.findRobot(r.name), object = *w.findRobot(o.name);
  const auto grasps = w.grasps(object);
  for (std::size_t g = 0; g < grasps.size(); ++g)
    if (w.graspFrame(robot, object, static_cast<int>(g)) &&
        std::find(r.hands.begin(), r.hands.end(), grasps[g].frame) != r.hands.end())
      out.push_back(grasps[g].name);
  if (out.empty()) doc.fail(r.handsNode, "robot '" + r.name + "' holds '" + o.name + "' with none of its hands");
  return out;
}

// A robot's start and goal, and for every movable object where it takes it and the composition.
void addRobot(const Document& doc, const Meta& meta, const MetaRobot& r, BasicFacts& f) {
  std::vector<std::string> own = addStartAndGoal(r.name, "transit", r.goal, f);
  for (const auto& o : meta.objects) {
    if (!o.movable) continue;
    std::string c = r.name + "-with-" + o.name;
    f.comps.push_back({c, r.name, o.name, handGrasps(doc, meta, r, o)});
    f.positions.push_back({r.name + "-at-" + o.name, r.name, "grasp-placement", "{grasp-placement: " + o.name + "}"});
    own.push_back(r.name + "-at-" + o.name);
    f.positions.push_back({c + "-put", c, "grasp-placement", "{grasp-placement: " + o.name + "}"});
    f.positions.push_back({c + "-carry", c, "transfer", "any"});
    f.bothWays(f.paths, c + "-put", c + "-carry");
    // pick: robot and object -> carry; place: put -> robot and object.
    f.connections.emplace_back(r.name + "-at-" + o.name, c + "-carry");
    f.connections.emplace_back(c + "-put", r.name + "-at-" + o.name);
  }
  for (std::size_t i = 0; i < own.size(); ++i)
    for (std::size_t j = i + 1; j < own.size(); ++j) f.bothWays(f.paths, own[i], own[j]);
}

// The surfaces and bodies an `at` names with `on` (none for any other `at`).
std::vector<std::string> onNames(const std::string& at) {
  std::vector<std::string> names;
  if (at == "initial" || at == "any") return names;
  const YAML::Node n = YAML::Load(at);
  if (!n.IsMap() || !n["on"] || n["pose"]) return names;
  if (n["on"].IsSequence())
    for (const auto& e : n["on"]) names.push_back(e.as<std::string>());
  else
    names.push_back(n["on"].as<std::string>());
  return names;
}

// The spot (index into Meta::spots) of the surface named `name`, or -1.
int spotNamed(const Meta& meta, const std::string& name) {
  for (std::size_t k = 0; k < meta.spots.size(); ++k)
    if (meta.world->surfaces()[static_cast<std::size_t>(meta.spots[k].surface)].name == name)
      return static_cast<int>(k);
  return -1;
}

// The spot an object of the world starts on, or -1.
int startSpot(const Meta& meta, geometry::RobotId object) {
  const geometry::World& w = *meta.world;
  const Eigen::Isometry3d pose = w.robot(object).basePose(w.initialConfiguration(object));
  for (std::size_t k = 0; k < meta.spots.size(); ++k) {
    const geometry::SupportSurface& s = w.surfaces()[static_cast<std::size_t>(meta.spots[k].surface)];
    for (const geometry::Placement& pl : w.placements(object))
      if (std::find(pl.surfaces.begin(), pl.surfaces.end(), meta.spots[k].surface) != pl.surfaces.end() &&
          geometry::restsOn(s.pose, s.size, pl, pose))
        return static_cast<int>(k);
  }
  return -1;
}

// The spot of object position `name` (at `at`) of `o`, or -1; a position that names a spot
// and anything else is an error (a spot holds one object: its position is that spot alone).
int spotOf(const Document& doc, const Meta& meta, const MetaObject& o, const std::string& name,
           const std::string& at) {
  if (at == "initial") return startSpot(meta, *meta.world->findRobot(o.name));
  const std::vector<std::string> names = onNames(at);
  for (const std::string& s : names)
    if (const int k = spotNamed(meta, s); k >= 0) {
      if (names.size() == 1) return k;
      doc.fail(o.node, "position '" + name + "' of '" + o.name + "' is on spot " + s +
                           " and elsewhere: a position on a spot names that spot alone (a goal may be any-of)");
    }
  return -1;
}

// Whether `object` starts resting on a static surface that `at`, a plain `{on: ...}`, names (a
// surface, or every surface of a body). Not on a movable object: its start position is where it
// is only while that object has not moved (a disc on the disc below at its start is not the goal
// "on that disc" once that disc has gone to its own goal).
bool startsOn(const Meta& meta, const std::string& object, const std::string& at) {
  const YAML::Node n = YAML::Load(at);
  if (!n.IsMap() || n.size() != 1 || !n["on"]) return false;
  const geometry::World& w = *meta.world;
  const geometry::RobotId id = *w.findRobot(object);
  const Eigen::Isometry3d pose = w.robot(id).basePose(w.initialConfiguration(id));
  const auto surfaces = w.surfaces();
  for (const std::string& name : onNames(at))
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
      const geometry::SupportSurface& s = surfaces[i];
      if (s.onObject() || (s.name != name && s.name.rfind(name + "/", 0) != 0)) continue;
      for (const geometry::Placement& pl : w.placements(id))
        if (std::find(pl.surfaces.begin(), pl.surfaces.end(), static_cast<int>(i)) != pl.surfaces.end() &&
            geometry::restsOn(s.pose, s.size, pl, pose))
          return true;
    }
  return false;
}

// A plain `{on: [...]}` aside split by what it names: a position per spot (`o-at-SPOT`) and per
// surface of a movable object (`o-on-OBJECT`: stacking, what rests on what stated symbolically),
// but those a goal option names alone (positions already); `aside` keeps the rest, or becomes
// empty. An aside with a region or a pose is kept whole.
void splitAside(const Document& doc, const Meta& meta, const MetaObject& o, std::string& aside, BasicFacts& f,
                std::vector<std::string>& own) {
  const YAML::Node n = YAML::Load(aside);
  if (!n.IsMap() || n.size() != 1 || !n["on"]) return;
  std::vector<std::string> goals;  // what a goal option names alone
  for (const GoalOption& g : o.goal)
    if (!g.empty) {
      spotOf(doc, meta, o, o.name + "-goal", g.at);  // a goal naming a spot among others is an error
      if (const auto names = onNames(g.at); names.size() == 1) goals.push_back(names[0]);
    }
  const geometry::World& w = *meta.world;
  std::vector<std::string> rest;
  const std::vector<std::string> names = onNames(aside);
  for (const std::string& s : names) {
    const int k = spotNamed(meta, s);
    const std::optional<int> surface = w.findSurface(s);
    std::string object;
    if (surface && w.surfaces()[static_cast<std::size_t>(*surface)].onObject())
      object = w.robot(w.surfaces()[static_cast<std::size_t>(*surface)].object).name();
    else if (const auto id = w.findRobot(s); id && w.robot(*id).isObject())
      object = s;
    if (k < 0 && object.empty()) {
      rest.push_back(s);
      continue;
    }
    if (std::find(goals.begin(), goals.end(), s) != goals.end()) continue;
    const std::string p = o.name + (k >= 0 ? "-at-" + meta.spots[static_cast<std::size_t>(k)].name : "-on-" + object);
    f.positions.push_back({p, o.name, "placement", "{on: " + s + "}"});
    own.push_back(p);
  }
  if (rest.size() == names.size()) return;
  aside.clear();
  for (const std::string& s : rest) aside += (aside.empty() ? "" : ", ") + s;
  if (!aside.empty()) aside = "{on: [" + aside + "]}";
}

// An object's start, goal, aside and extra placements, each joined to every composition of it.
void addObject(const Document& doc, const MetaObject& o, const Meta& meta, BasicFacts& f) {
  const std::size_t goals = f.goals.size();
  std::vector<std::string> own = addStartAndGoal(o.name, "placement", o.goal, f);
  // A goal the object meets where it starts (blocksworld C's block a, anywhere on the table or a
  // tray, starts on the table): its start position is one more option of the goal.
  if (f.goals.size() > goals &&
      std::any_of(o.goal.begin(), o.goal.end(),
                  [&](const GoalOption& g) { return !g.empty && startsOn(meta, o.name, g.at); })) {
    std::string& g = f.goals.back();
    const std::string start = "(on " + o.name + " " + o.name + "-start)";
    g = g.rfind("(or", 0) == 0 ? "(or " + start + g.substr(3) : "(or " + start + " " + g + ")";
  }
  if (o.movable) {
    // With stacking, out of the way is on the static world (so that it is not put on what has
    // to be taken next).
    std::string aside = "any";
    if (o.aside) {
      aside = *o.aside;
    } else if (meta.stacking) {
      std::string names;
      for (int s : placementSurfaces(*meta.world, *meta.world->findRobot(o.name))) {
        const geometry::SupportSurface& surface = meta.world->surfaces()[static_cast<std::size_t>(s)];
        if (!surface.onObject()) names += (names.empty() ? "" : ", ") + surface.name;
      }
      if (!names.empty()) aside = "{on: [" + names + "]}";
    }
    splitAside(doc, meta, o, aside, f, own);
    if (!aside.empty()) {
      f.positions.push_back({o.name + "-aside", o.name, "placement", aside});
      own.push_back(o.name + "-aside");
    }
  }
  for (const auto& [pname, at] : o.placements) {
    f.positions.push_back({pname, o.name, "placement", at});
    own.push_back(pname);
  }
  for (const auto& c : f.comps)
    if (c.object == o.name)
      for (const auto& p : own) {
        f.connections.emplace_back(p, c.name + "-carry");
        f.connections.emplace_back(c.name + "-put", p);
      }
}

// What an object position's `at` rests on: the static world, one movable object (its name), or
// either (mixed: "any" over surfaces of both, or surfaces of several objects).
struct Support {
  bool onStatic = false;
  std::set<std::string> objects;
};

Support supportOf(const geometry::World& world, const std::string& object, const std::string& at) {
  const geometry::RobotId id = *world.findRobot(object);
  Support out;
  auto add = [&](int surface) {
    const geometry::SupportSurface& s = world.surfaces()[static_cast<std::size_t>(surface)];
    if (s.onObject())
      out.objects.insert(world.robot(s.object).name());
    else
      out.onStatic = true;
  };
  if (at == "initial") {
    if (auto under = world.initialSupport(id))
      out.objects.insert(world.robot(*under).name());
    else
      out.onStatic = true;
    return out;
  }
  const std::vector<std::string> names = onNames(at);
  if (names.empty()) {
    // Any placement (or a pose: where it is, not known here).
    for (int s : placementSurfaces(world, id)) add(s);
    return out;
  }
  for (const auto& name : names) {
    if (auto s = world.findSurface(name)) {
      add(*s);
    } else if (auto r = world.findRobot(name); r && world.robot(*r).isObject()) {
      out.objects.insert(name);
    } else {
      out.onStatic = true;  // a static body (the links validation checks the name)
    }
  }
  return out;
}

// Stacking (stackDomainText): what each object position rests on, and the objects clear at first.
// A mixed position counts as on the static world: the symbolic facts are then a relaxation,
// the geometric layer still refuses to take an object with something on it.
void addStackingFacts(const Document& doc, const Meta& meta, BasicFacts& f) {
  std::set<std::string> covered;
  for (const auto& p : f.positions) {
    if (p.road != "placement") continue;
    const auto o =
        std::find_if(meta.objects.begin(), meta.objects.end(), [&](const MetaObject& x) { return x.name == p.entity; });
    if (const int k = spotOf(doc, meta, *o, p.name, p.at); k >= 0) {
      f.specific.push_back("(at-spot " + p.name + " " + meta.spots[static_cast<std::size_t>(k)].name + ")");
      continue;
    }
    const Support s = supportOf(*meta.world, p.entity, p.at);
    if (s.objects.size() == 1 && !s.onStatic) {
      if (*s.objects.begin() == p.entity) doc.fail(doc.root(), "position '" + p.name + "' rests on its own object");
      f.specific.push_back("(under " + p.name + " " + *s.objects.begin() + ")");
      if (p.at == "initial") covered.insert(*s.objects.begin());
    } else {
      f.specific.push_back("(on-static " + p.name + ")");
    }
  }
  for (const auto& o : meta.objects)
    if (!covered.count(o.name)) f.initial.push_back("(clear " + o.name + ")");
  // A spot is free when no object of the world starts on it.
  std::vector<bool> taken(meta.spots.size(), false);
  for (geometry::RobotId id : meta.world->objectIds())
    if (const int k = startSpot(meta, id); k >= 0) taken[static_cast<std::size_t>(k)] = true;
  for (std::size_t k = 0; k < meta.spots.size(); ++k)
    if (!taken[k]) f.initial.push_back("(spot-free " + meta.spots[k].name + ")");
  // `never-on`: every other pair may rest on each other (stackDomainText(true)).
  if (!meta.restingRules) return;
  for (const auto& o : meta.objects)
    for (const auto& u : meta.objects) {
      const bool never = std::any_of(o.neverOn.begin(), o.neverOn.end(), [&](const auto& n) { return n.first == u.name; });
      if (o.movable && u.name != o.name && !never) f.specific.push_back("(may-rest-on " + o.name + " " + u.name + ")");
    }
}

BasicFacts basicFacts(const Document& doc, const Meta& meta) {
  BasicFacts f;
  for (const auto& r : meta.robots) addRobot(doc, meta, r, f);
  for (const auto& o : meta.objects) addObject(doc, o, meta, f);
  if (meta.stackDomain()) addStackingFacts(doc, meta, f);
  std::set<std::string> names(meta.names);
  for (const auto& c : f.comps)
    if (!names.insert(c.name).second) doc.fail(doc.root(), "generated name '" + c.name + "' is taken");
  for (const auto& p : f.positions)
    if (!names.insert(p.name).second) doc.fail(doc.root(), "generated name '" + p.name + "' is taken");
  return f;
}

std::string problemText(const std::filesystem::path& metaFile, const GeneratedProblem& out, const Meta& meta,
                        const BasicFacts& f) {
  std::ostringstream pr;
  pr << "; Generated by asymov generate from " << metaFile.filename().string() << "; links in "
     << out.linksFile.filename().string() << ".\n";
  for (const auto& n : f.notes) pr << "; " << n << ".\n";
  pr << "(define (problem " << meta.name << ")\n  (:domain " << (meta.stackDomain() ? "asymov-stack" : "asymov-basic")
     << ")\n  (:objects\n   ";
  for (const auto& r : meta.robots) pr << " " << r.name;
  for (const auto& c : f.comps) pr << " " << c.name;
  pr << " - robot\n   ";
  for (const auto& o : meta.objects) pr << " " << o.name;
  pr << " - obj\n";
  if (!meta.spots.empty()) {
    pr << "   ";
    for (const auto& sp : meta.spots) pr << " " << sp.name;
    pr << " - spot\n";
  }
  for (const auto& p : f.positions) pr << "    " << p.name << " - position\n";
  pr << "  )\n  (:init\n";
  for (const auto& c : f.comps) pr << "    (compose " << c.robot << " " << c.object << " " << c.name << ")\n";
  for (const auto& p : f.positions) pr << "    (belongs-to " << p.name << " " << p.entity << " " << p.road << ")\n";
  for (const auto& s : f.specific) pr << "    " << s << "\n";
  for (const auto& [a, b] : f.paths) pr << "    (path " << a << " " << b << ")\n";
  for (const auto& [a, b] : f.connections) pr << "    (connection " << a << " " << b << ")\n";
  for (const auto& s : f.initial) pr << "    " << s << "\n";
  pr << "  )\n  (:goal (and";
  for (const auto& g : f.goals) pr << "\n    " << g;
  pr << ")))\n";
  return pr.str();
}

std::string linksText(const std::filesystem::path& metaFile, const GeneratedProblem& out, const Meta& meta,
                      const BasicFacts& f) {
  const auto linksDir = out.linksFile.parent_path();
  std::ostringstream lk;
  lk << "# Generated by asymov generate from " << metaFile.filename().string() << " (format: docs/links-format.md).\n";
  lk << "asymov_links: 1\n";
  lk << "world: " << relativeTo(meta.worldFile, linksDir).string() << "\n";
  lk << "domain: " << relativeTo(out.domainFile, linksDir).string() << "\n";
  lk << "problem: " << relativeTo(out.problemFile, linksDir).string() << "\n";
  if (!f.comps.empty()) {
    lk << "compositions:\n";
    for (const auto& c : f.comps) {
      lk << "  - {name: " << c.name << ", robot: " << c.robot << ", object: " << c.object;
      if (!c.grasps.empty()) {
        lk << ", grasps: [";
        for (std::size_t k = 0; k < c.grasps.size(); ++k) lk << (k ? ", " : "") << c.grasps[k];
        lk << "]";
      }
      lk << "}\n";
    }
  }
  lk << "positions:\n";
  for (const auto& p : f.positions)
    lk << "  - {name: " << p.name << ", entity: " << p.entity << ", road: " << p.road << ", at: " << p.at << "}\n";
  return lk.str();
}

}  // namespace

GeneratedProblem generateBasicProblem(const std::filesystem::path& metaFile) {
  Document doc = Document::fromFile(metaFile);
  GeneratedProblem out;
  const Meta meta = readMeta(doc, metaFile, out);
  const BasicFacts facts = basicFacts(doc, meta);
  out.domain = meta.stackDomain() ? stackDomainText(meta.restingRules, !meta.spots.empty()) : basicDomainText();
  out.problem = problemText(metaFile, out, meta, facts);
  out.links = linksText(metaFile, out, meta, facts);

  // Check the result as the planner will read it.
  auto domain = pddl::parseDomain(out.domain, out.domainFile.string());
  auto problem = pddl::parseProblem(out.problem, out.problemFile.string(), domain);
  Links links = loadLinksFromString(out.links, out.linksFile.string(), out.linksFile.parent_path());
  validateLinks(links, meta.world, domain, problem);
  return out;
}

void writeGeneratedProblem(const GeneratedProblem& generated) {
  auto write = [](const std::filesystem::path& file, const std::string& text) {
    std::error_code ec;
    if (!file.parent_path().empty()) std::filesystem::create_directories(file.parent_path(), ec);
    if (ec) throw InputError(SourceLocation{file.string()}, "cannot create its folder: " + ec.message());
    std::ofstream out(file, std::ios::binary);
    if (!out) throw InputError(SourceLocation{file.string()}, "cannot write the file");
    out << text;
    if (!out) throw InputError(SourceLocation{file.string()}, "cannot write the file");
  };
  write(generated.domainFile, generated.domain);
  write(generated.problemFile, generated.problem);
  write(generated.linksFile, generated.links);
}

}  // namespace asymov::io
