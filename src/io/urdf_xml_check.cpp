#include "io/urdf_xml_check.hpp"
#include "io/xml_error.hpp"

#include <tinyxml2.h>

#include <cmath>
#include <set>
#include <sstream>

#include "core/log.hpp"
#include "io/urdf_loader.hpp"

namespace asymov::io::detail {

namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

const std::set<std::string> kJointTypes{"fixed", "revolute", "continuous", "prismatic", "floating", "planar"};

class XmlChecker {
 public:
  XmlChecker(std::string fileName, const fs::path& baseDir, std::span<const fs::path> packagePaths)
      : file_(std::move(fileName)), baseDir_(baseDir), packagePaths_(packagePaths) {}

  UrdfXmlIndex check(const std::string& text) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
      fail(doc.ErrorLineNum(), detail::xmlParseError(doc));
    const XMLElement* robot = doc.RootElement();
    if (!robot) fail(1, "no root element");
    if (std::string(robot->Name()) != "robot")
      fail(robot->GetLineNum(), std::string("the root element is <") + robot->Name() + ">, expected <robot>");
    const char* name = robot->Attribute("name");
    if (!name || !*name) fail(robot->GetLineNum(), "<robot> has no name");
    index_.robotName = name;
    for (const XMLElement* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) readLink(e);
    if (index_.links.empty()) fail(robot->GetLineNum(), "the robot has no <link>");
    for (const XMLElement* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) readJoint(e);
    for (const auto& [joint, leader] : mimicLeaders_)
      if (!index_.jointLine.count(leader))
        fail(index_.mimicLine.at(joint),
             "joint '" + joint + "' mimics '" + leader + "', which is no joint of the robot");
    checkRoot();
    return index_;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& message) const {
    throw InputError(SourceLocation{file_, line, 0}, message);
  }

  std::string attribute(const XMLElement* e, const char* key, const std::string& what) const {
    const char* v = e->Attribute(key);
    if (!v || !*v) fail(e->GetLineNum(), what + ": <" + e->Name() + "> has no " + key + " attribute");
    return v;
  }

  // "x y z": three finite numbers.
  Eigen::Vector3d vector3(const XMLElement* e, const char* key, const std::string& what) const {
    std::istringstream in(attribute(e, key, what));
    Eigen::Vector3d v;
    std::string extra;
    if (!(in >> v.x() >> v.y() >> v.z()) || (in >> extra) || !v.allFinite())
      fail(e->GetLineNum(), what + ": " + key + " must be three numbers, got '" + e->Attribute(key) + "'");
    return v;
  }

  double number(const XMLElement* e, const char* key, double fallback, const std::string& what) const {
    if (!e->Attribute(key)) return fallback;
    double v = 0.0;
    if (e->QueryDoubleAttribute(key, &v) != tinyxml2::XML_SUCCESS || !std::isfinite(v))
      fail(e->GetLineNum(), what + ": " + key + " must be a number, got '" + e->Attribute(key) + "'");
    return v;
  }

  void readLink(const XMLElement* e) {
    const std::string name = attribute(e, "name", "a link");
    auto [it, inserted] = index_.linkLine.emplace(name, e->GetLineNum());
    if (!inserted)
      fail(e->GetLineNum(),
           "two links are named '" + name + "' (the other at line " + std::to_string(it->second) + ")");
    index_.links.push_back(name);
    auto& collisions = index_.collisionLines[name];
    auto& visuals = index_.visualLines[name];
    for (const char* kind : {"collision", "visual"})
      for (const XMLElement* c = e->FirstChildElement(kind); c; c = c->NextSiblingElement(kind)) {
        const std::string what = "link '" + name + "' " + kind;
        checkOrigin(c, what);
        const XMLElement* geometry = c->FirstChildElement("geometry");
        if (!geometry) fail(c->GetLineNum(), what + " has no <geometry>");
        const XMLElement* shape = geometry->FirstChildElement();
        if (!shape) fail(geometry->GetLineNum(), what + ": <geometry> is empty");
        (std::string(kind) == "collision" ? collisions : visuals).push_back(shape->GetLineNum());
        checkShape(shape, what, std::string(kind) == "collision");
      }
  }

  // <origin xyz rpy>: three numbers each, when given.
  void checkOrigin(const XMLElement* owner, const std::string& what) const {
    const XMLElement* origin = owner->FirstChildElement("origin");
    if (!origin) return;
    for (const char* key : {"xyz", "rpy"})
      if (origin->Attribute(key)) vector3(origin, key, what + " origin");
  }

  // box size, cylinder radius and length, sphere radius: positive; a mesh file that exists.
  void checkShape(const XMLElement* shape, const std::string& what, bool collision) const {
    const std::string kind = shape->Name();
    auto positive = [&](const char* key) {
      if (!shape->Attribute(key)) fail(shape->GetLineNum(), what + ": <" + kind + "> has no " + key + " attribute");
      if (number(shape, key, 0.0, what + " " + kind) <= 0.0)
        fail(shape->GetLineNum(), what + ": the " + kind + " " + key + " must be positive");
    };
    if (kind == "box") {
      if (!shape->Attribute("size")) fail(shape->GetLineNum(), what + ": <box> has no size attribute");
      if ((vector3(shape, "size", what + " box").array() <= 0.0).any())
        fail(shape->GetLineNum(), what + ": the box size must be positive");
    } else if (kind == "cylinder") {
      positive("radius");
      positive("length");
    } else if (kind == "sphere") {
      positive("radius");
    } else if (kind == "mesh") {
      checkMesh(shape, what, collision);
    } else {
      fail(shape->GetLineNum(), what + ": unknown geometry <" + kind + ">; expected box, cylinder, sphere or mesh");
    }
  }

  void checkMesh(const XMLElement* mesh, const std::string& what, bool required) const {
    const std::string uri = attribute(mesh, "filename", what);
    if (mesh->Attribute("scale")) {
      Eigen::Vector3d s = vector3(mesh, "scale", what + " mesh");
      if ((s.array() <= 0.0).any()) fail(mesh->GetLineNum(), what + ": the mesh scale must be positive");
    }
    if (resolveUrdfUri(uri, baseDir_, packagePaths_)) return;
    std::string looked = uri.rfind("package://", 0) == 0 ? " on the package path (" + packagePathText() + ")"
                                                         : " (looked in " + baseDir_.string() + ")";
    if (required) fail(mesh->GetLineNum(), what + ": mesh file '" + uri + "' not found" + looked);
    log::warn("{}:{}: warning: {}: mesh file '{}' not found{} (a visual: ignored)", file_, mesh->GetLineNum(), what,
              uri, looked);
  }

  std::string packagePathText() const {
    std::string out;
    for (const fs::path& p : packagePaths_) out += (out.empty() ? "" : ", ") + p.string();
    return out.empty() ? "empty" : out;
  }

  void readJoint(const XMLElement* e) {
    const std::string name = attribute(e, "name", "a joint");
    const int line = e->GetLineNum();
    auto [it, inserted] = index_.jointLine.emplace(name, line);
    if (!inserted)
      fail(line, "two joints are named '" + name + "' (the other at line " + std::to_string(it->second) + ")");
    index_.joints.push_back(name);
    const std::string what = "joint '" + name + "'";
    const std::string type = attribute(e, "type", what);
    if (!kJointTypes.count(type))
      fail(line,
           what + ": unknown type '" + type + "'; expected fixed, revolute, continuous, prismatic, floating or planar");
    checkOrigin(e, what);
    const std::string parent = linkOf(e, "parent", what);
    const std::string child = linkOf(e, "child", what);
    if (parent == child) fail(line, what + " joins link '" + child + "' to itself");
    auto [c, first] = childOf_.emplace(child, name);
    if (!first) fail(line, what + ": link '" + child + "' is already the child of joint '" + c->second + "'");
    const bool axial = type == "revolute" || type == "continuous" || type == "prismatic" || type == "planar";
    if (const XMLElement* axis = e->FirstChildElement("axis"); axis && axial)
      if (vector3(axis, "xyz", what + " axis").norm() < 1e-12) fail(axis->GetLineNum(), what + ": the axis is zero");
    checkLimit(e, type, what);
    if (const XMLElement* mimic = e->FirstChildElement("mimic")) {
      index_.mimicLine[name] = mimic->GetLineNum();
      mimicLeaders_.emplace_back(name, attribute(mimic, "joint", what + " mimic"));
      number(mimic, "multiplier", 1.0, what + " mimic");
      number(mimic, "offset", 0.0, what + " mimic");
    }
  }

  std::string linkOf(const XMLElement* joint, const char* role, const std::string& what) const {
    const XMLElement* e = joint->FirstChildElement(role);
    if (!e) fail(joint->GetLineNum(), what + " has no <" + role + ">");
    const std::string link = attribute(e, "link", what + " " + role);
    if (!index_.linkLine.count(link))
      fail(e->GetLineNum(), what + ": " + role + " link '" + link + "' is no link of the robot");
    return link;
  }

  void checkLimit(const XMLElement* joint, const std::string& type, const std::string& what) const {
    const XMLElement* limit = joint->FirstChildElement("limit");
    if (!limit) {
      if (type == "revolute" || type == "prismatic")
        fail(joint->GetLineNum(), what + " (" + type + ") has no <limit lower upper effort velocity>");
      return;
    }
    const double lower = number(limit, "lower", 0.0, what + " limit");
    const double upper = number(limit, "upper", 0.0, what + " limit");
    number(limit, "effort", 0.0, what + " limit");
    number(limit, "velocity", 0.0, what + " limit");
    if ((type == "revolute" || type == "prismatic") && lower > upper)
      fail(limit->GetLineNum(),
           what + ": lower limit " + limit->Attribute("lower") + " > upper limit " + limit->Attribute("upper"));
  }

  // Exactly one link is no joint's child.
  void checkRoot() const {
    std::vector<std::string> roots;
    for (const std::string& link : index_.links)
      if (!childOf_.count(link)) roots.push_back(link);
    if (roots.empty()) fail(index_.linkLine.at(index_.links.front()), "no root link: the joints form a cycle");
    if (roots.size() > 1)
      fail(index_.linkLine.at(roots[1]), "two root links (no joint's child): '" + roots[0] + "' (line " +
                                             std::to_string(index_.linkLine.at(roots[0])) + ") and '" + roots[1] +
                                             "'; every link but one needs a parent joint");
  }

  std::string file_;
  fs::path baseDir_;
  std::span<const fs::path> packagePaths_;
  UrdfXmlIndex index_;
  std::map<std::string, std::string> childOf_;                     // link -> its parent joint
  std::vector<std::pair<std::string, std::string>> mimicLeaders_;  // joint, leader
};

}  // namespace

UrdfXmlIndex checkUrdfXml(const std::string& text, const std::string& fileName, const fs::path& baseDir,
                          std::span<const fs::path> packagePaths) {
  return XmlChecker(fileName, baseDir, packagePaths).check(text);
}

}  // namespace asymov::io::detail
