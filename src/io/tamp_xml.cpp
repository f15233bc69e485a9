// Reading the TAMP benchmark's XML format (tamp_xml.hpp); the conversion is in tamp_xml_world.cpp.
#include "io/tamp_xml.hpp"
#include "io/xml_error.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/error.hpp"

namespace asymov::io {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

std::string TampDiagnostic::str() const {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  return where + (kind == Kind::kWarning ? ": warning: " : ": note: ") + message;
}

const TampObject* TampProblem::find(const std::string& name) const {
  for (const auto& o : objects)
    if (o.name == name) return &o;
  return nullptr;
}

namespace {

class Reader {
 public:
  Reader(std::string file, fs::path baseDir, std::vector<fs::path> meshDirs)
      : file_(std::move(file)), baseDir_(std::move(baseDir)), meshDirs_(std::move(meshDirs)) {}

  TampProblem read(const std::string& text) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
      fail(doc.ErrorLineNum(), detail::xmlParseError(doc));
    const XMLElement* root = doc.RootElement();
    if (!root) fail(1, "no root element");
    if (std::string(root->Name()) != "problem")
      fail(root->GetLineNum(), std::string("the root element is <") + root->Name() + ">, expected <problem>");
    problem_.file = file_;
    for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string name = e->Name();
      if (name == "objects") {
        for (const XMLElement* o = e->FirstChildElement(); o; o = o->NextSiblingElement())
          if (known(o, "obj", "<objects>")) readObject(o);
      } else if (name == "robots") {
        for (const XMLElement* r = e->FirstChildElement(); r; r = r->NextSiblingElement())
          if (known(r, "robot", "<robots>")) readRobot(r);
      } else {
        ignored(e, "<problem>");
      }
    }
    checkAttachments();
    return std::move(problem_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& message) const {
    throw InputError(SourceLocation{file_, line, 0}, message);
  }
  void warn(int line, const std::string& message) {
    problem_.diagnostics.push_back({TampDiagnostic::Kind::kWarning, file_, line, message});
  }
  void ignored(const XMLElement* e, const std::string& parent) {
    warn(e->GetLineNum(), std::string("unknown element <") + e->Name() + "> in " + parent + ": ignored");
  }
  bool known(const XMLElement* e, const char* expected, const std::string& parent) {
    if (std::string(e->Name()) == expected) return true;
    ignored(e, parent);
    return false;
  }

  std::string text(const XMLElement* e) const {
    const char* t = e->GetText();
    std::string s = t ? t : "";
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
  }

  const XMLElement* child(const XMLElement* e, const char* name, const std::string& what) const {
    const XMLElement* c = e->FirstChildElement(name);
    if (!c) fail(e->GetLineNum(), what + " has no <" + name + ">");
    return c;
  }

  std::vector<double> numbers(const XMLElement* e, const std::string& what) const {
    std::istringstream in(text(e));
    std::vector<double> out;
    std::string word;
    while (in >> word) {
      char* end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end != '\0' || !std::isfinite(v))
        fail(e->GetLineNum(), what + ": '" + word + "' is not a number");
      out.push_back(v);
    }
    return out;
  }

  std::vector<double> numbers(const XMLElement* e, std::size_t count, const std::string& what,
                              const std::string& shape) const {
    auto v = numbers(e, what);
    if (v.size() != count)
      fail(e->GetLineNum(), what + " must be " + std::to_string(count) + " numbers (" + shape + "), got " +
                                std::to_string(v.size()));
    return v;
  }

  double number(const XMLElement* e, const std::string& what) const { return numbers(e, 1, what, "one number")[0]; }

  // 12 numbers: [R | t] row by row.
  void matrix34(const XMLElement* e, const std::string& what, Eigen::Matrix3d& R, Eigen::Vector3d& t) const {
    auto v = numbers(e, 12, what, "a 3 x 4 matrix [R | t], row by row");
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) R(r, c) = v[static_cast<std::size_t>(4 * r + c)];
      t(r) = v[static_cast<std::size_t>(4 * r + 3)];
    }
  }

  Eigen::Vector3d axis(const XMLElement* e, const std::string& what) const {
    auto v = numbers(e, 3, what, "x y z");
    Eigen::Vector3d a(v[0], v[1], v[2]);
    if (a.norm() < 1e-9) fail(e->GetLineNum(), what + " is zero");
    return a.normalized();
  }

  bool boolean(const XMLElement* e, const std::string& what) const {
    std::string s = text(e);
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    if (s == "true" || s == "1") return true;
    if (s == "false" || s == "0") return false;
    fail(e->GetLineNum(), what + " must be true or false, got '" + text(e) + "'");
  }

  fs::path findMesh(const XMLElement* geom, const std::string& name) const {
    std::vector<fs::path> dirs{baseDir_};
    std::error_code ec;
    if (!baseDir_.empty() && fs::is_directory(baseDir_.parent_path(), ec)) {
      std::vector<fs::path> siblings;
      for (const auto& entry : fs::directory_iterator(baseDir_.parent_path(), ec)) {
        const std::string n = entry.path().filename().string();
        if (entry.is_directory() && n.size() >= 7 && n.compare(n.size() - 7, 7, "_meshes") == 0)
          siblings.push_back(entry.path());
      }
      std::sort(siblings.begin(), siblings.end());
      dirs.insert(dirs.end(), siblings.begin(), siblings.end());
    }
    dirs.insert(dirs.end(), meshDirs_.begin(), meshDirs_.end());
    std::string looked;
    for (const auto& d : dirs) {
      const fs::path p = d / name;
      if (fs::is_regular_file(p, ec)) return p;
      looked += (looked.empty() ? "" : ", ") + (d.empty() ? std::string(".") : d.string());
    }
    fail(geom->GetLineNum(), "mesh file '" + name + "' not found (looked in " + looked + ")");
  }

  void readObject(const XMLElement* e) {
    TampObject o;
    o.line = e->GetLineNum();
    const XMLElement* n = child(e, "name", "an <obj>");
    o.name = text(n);
    o.nameLine = n->GetLineNum();
    if (o.name.empty()) fail(n->GetLineNum(), "an <obj> has an empty <name>");
    if (o.name.find('/') != std::string::npos || o.name == "world")
      fail(n->GetLineNum(), "object name '" + o.name + "' cannot be used in asymov ('world' is reserved, '/' separates)");
    if (const TampObject* other = problem_.find(o.name))
      fail(n->GetLineNum(), "two objects are named '" + o.name + "' (the other at line " + std::to_string(other->line) + ")");
    const std::string what = "object '" + o.name + "'";
    const XMLElement* geom = child(e, "geom", what);
    o.geom = text(geom);
    o.geomLine = geom->GetLineNum();
    if (o.geom.empty()) fail(o.geomLine, what + ": <geom> is empty");
    o.mesh = findMesh(geom, o.geom);
    const XMLElement* pose = child(e, "pose", what);
    o.poseLine = pose->GetLineNum();
    matrix34(pose, what + " <pose>", o.R, o.t);
    o.movable = boolean(child(e, "moveable", what), what + " <moveable>");
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string name = c->Name();
      if (name == "name" || name == "geom" || name == "pose" || name == "moveable") continue;
      if (name == "grasps")
        readGrasps(c, what, o);
      else if (name == "sssp")
        o.supports.push_back(readSupport(c, what));
      else if (name == "sop")
        o.stablePoses.push_back(readStablePose(c, what));
      else if (name == "attachments")
        for (const XMLElement* a = c->FirstChildElement(); a; a = a->NextSiblingElement()) {
          if (!known(a, "name", what + " <attachments>")) continue;
          if (text(a).empty()) fail(a->GetLineNum(), what + ": an attachment <name> is empty");
          o.attachments.emplace_back(text(a), a->GetLineNum());
        }
      else
        ignored(c, what);
    }
    problem_.objects.push_back(std::move(o));
  }

  void readGrasps(const XMLElement* e, const std::string& what, TampObject& o) {
    for (const XMLElement* g = e->FirstChildElement(); g; g = g->NextSiblingElement()) {
      const std::string kind = g->Name();
      if (kind != "gc" && kind != "gf") {
        ignored(g, what + " <grasps>");
        continue;
      }
      TampGrasp grasp;
      grasp.continuous = kind == "gc";
      grasp.line = g->GetLineNum();
      if (const char* type = g->Attribute("type")) grasp.type = type;
      const std::string gwhat = what + " <" + kind + ">";
      const XMLElement* tmpl = child(g, "template", gwhat);
      grasp.templateLine = tmpl->GetLineNum();
      matrix34(tmpl, gwhat + " <template>", grasp.R, grasp.t);
      if (grasp.continuous) grasp.axis = axis(child(g, "axis", gwhat), gwhat + " <axis>");
      for (const XMLElement* c = g->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string name = c->Name();
        if (name != "template" && !(grasp.continuous && name == "axis")) ignored(c, gwhat);
      }
      o.grasps.push_back(grasp);
    }
  }

  TampSupport readSupport(const XMLElement* e, const std::string& what) {
    TampSupport s;
    s.line = e->GetLineNum();
    const std::string swhat = what + " <sssp>";
    double* fields[] = {&s.xmin, &s.xmax, &s.ymin, &s.ymax, &s.zmin, &s.zmax};
    const char* names[] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
    for (int i = 0; i < 6; ++i) *fields[i] = number(child(e, names[i], swhat), swhat + " <" + names[i] + ">");
    for (int i = 0; i < 6; i += 2)
      if (*fields[i] > *fields[i + 1])
        fail(e->GetLineNum(), swhat + ": <" + names[i] + "> is above <" + names[i + 1] + ">");
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
      if (std::find_if(std::begin(names), std::end(names), [&](const char* n) { return c->Name() == std::string(n); }) ==
          std::end(names))
        ignored(c, swhat);
    return s;
  }

  TampStablePose readStablePose(const XMLElement* e, const std::string& what) {
    TampStablePose s;
    s.line = e->GetLineNum();
    const std::string swhat = what + " <sop>";
    const XMLElement* tmpl = child(e, "template", swhat);
    s.templateLine = tmpl->GetLineNum();
    auto v = numbers(tmpl, 9, swhat + " <template>", "a 3 x 3 rotation, row by row");
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) s.R(r, c) = v[static_cast<std::size_t>(3 * r + c)];
    s.axis = axis(child(e, "axis", swhat), swhat + " <axis>");
    if (const XMLElement* d = e->FirstChildElement("distance")) s.distance = number(d, swhat + " <distance>");
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string name = c->Name();
      if (name != "template" && name != "axis" && name != "distance") ignored(c, swhat);
    }
    return s;
  }

  std::vector<double> arm(const XMLElement* e, const std::string& what) const {
    return numbers(e, 7, what, "the arm's 7 joint values, shoulder to wrist");
  }

  void readRobot(const XMLElement* e) {
    TampRobot r;
    r.line = e->GetLineNum();
    const XMLElement* n = child(e, "name", "a <robot>");
    r.name = text(n);
    if (r.name.empty() || r.name.find('/') != std::string::npos || r.name == "world")
      fail(n->GetLineNum(), "robot name '" + r.name + "' cannot be used in asymov");
    for (const auto& other : problem_.robots)
      if (other.name == r.name) fail(n->GetLineNum(), "two robots are named '" + r.name + "'");
    if (problem_.find(r.name)) fail(n->GetLineNum(), "robot '" + r.name + "' has the name of an object");
    const std::string what = "robot '" + r.name + "'";
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string name = c->Name();
      if (name == "name") continue;
      if (name == "urdf") {
        r.urdf = text(c);
        r.urdfLine = c->GetLineNum();
      } else if (name == "basepose") {
        r.baseLine = c->GetLineNum();
        matrix34(c, what + " <basepose>", r.baseR, r.baseT);
      } else if (name == "movebase") {
        r.moveBaseLine = c->GetLineNum();
        r.moveBase = boolean(c, what + " <movebase>");
      } else if (name == "torso") {
        r.torsoLine = c->GetLineNum();
        r.torso = number(c, what + " <torso>");
      } else if (name == "left_arm") {
        r.leftLine = c->GetLineNum();
        r.leftArm = arm(c, what + " <left_arm>");
      } else if (name == "right_arm") {
        r.rightLine = c->GetLineNum();
        r.rightArm = arm(c, what + " <right_arm>");
      } else {
        ignored(c, what);
      }
    }
    problem_.robots.push_back(std::move(r));
  }

  // Every attachment names another object, and no object rests on two.
  void checkAttachments() const {
    std::map<std::string, std::pair<std::string, int>> support;  // child -> (parent, line)
    for (const auto& o : problem_.objects)
      for (const auto& [name, line] : o.attachments) {
        if (name == o.name) fail(line, "object '" + o.name + "' lists itself in its <attachments>");
        if (!problem_.find(name))
          fail(line, "object '" + o.name + "' lists '" + name + "' in its <attachments>, which is no object of the file");
        auto [it, inserted] = support.emplace(name, std::make_pair(o.name, line));
        if (!inserted)
          fail(line, "object '" + name + "' is attached to both '" + it->second.first + "' (line " +
                         std::to_string(it->second.second) + ") and '" + o.name + "'");
      }
  }

  std::string file_;
  fs::path baseDir_;
  std::vector<fs::path> meshDirs_;
  TampProblem problem_;
};

}  // namespace

TampProblem readTampXmlFromString(const std::string& text, const std::string& fileName, const fs::path& baseDir,
                                  const std::vector<fs::path>& meshDirs) {
  return Reader(fileName, baseDir, meshDirs).read(text);
}

TampProblem readTampXml(const fs::path& file, const std::vector<fs::path>& meshDirs) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(SourceLocation{file.string(), 0, 0}, "file not found or not readable");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return readTampXmlFromString(buffer.str(), file.string(), file.parent_path(), meshDirs);
}

namespace detail {

RotationCheck checkRotation(const Eigen::Matrix3d& m) {
  RotationCheck out;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d s = svd.singularValues();
  out.degenerate = s(2) < 1e-6 * std::max(1.0, s(0));
  Eigen::Matrix3d U = svd.matrixU();
  const Eigen::Matrix3d V = svd.matrixV();
  out.reflection = m.determinant() < 0;
  if ((U * V.transpose()).determinant() < 0) U.col(2) *= -1;
  out.nearest = U * V.transpose();
  out.deviation = (m.transpose() * m - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  return out;
}

std::optional<Eigen::Matrix3d> canonicalGraspRotation(const std::string& type, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d a = axis.normalized();
  // A unit vector perpendicular to the axis: the object's x, else y, made perpendicular.
  Eigen::Vector3d p = Eigen::Vector3d::UnitX() - a.x() * a;
  if (p.norm() < 0.1) p = Eigen::Vector3d::UnitY() - a.y() * a;
  p.normalize();
  Eigen::Matrix3d R;
  if (type == "top") {
    // x (into the gripper) down along -axis, y along p, z = x cross y.
    R.col(0) = -a;
    R.col(1) = a.cross(p).normalized();
    R.col(2) = R.col(0).cross(R.col(1));
    return R;
  }
  if (type == "side") {
    R.col(0) = p;
    R.col(2) = a;
    R.col(1) = a.cross(p);
    return R;
  }
  return std::nullopt;
}

}  // namespace detail

}  // namespace asymov::io
