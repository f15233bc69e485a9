// The robot of a TAMP benchmark problem (tamp_xml_detail.hpp): the format's keys name the PR2's
// parts (<torso>, <left_arm>, <right_arm>, its base), mapped here on the URDF's joints.
#include <fmt/core.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/error.hpp"
#include "geometry/pose.hpp"
#include "io/tamp_xml_detail.hpp"
#include "io/urdf_loader.hpp"

namespace asymov::io::detail {

namespace fs = std::filesystem;
using Kind = TampDiagnostic::Kind;

namespace {

// The PR2's arm joints in the order of the format's 7 values (shoulder to wrist).
const char* const kArmJoints[] = {"shoulder_pan_joint", "shoulder_lift_joint", "upper_arm_roll_joint",
                                  "elbow_flex_joint",   "forearm_roll_joint",  "wrist_flex_joint",
                                  "wrist_roll_joint"};
const char* const kTorso = "torso_lift_joint";
const char* const kBase[] = {"x", "y", "theta"};  // the URDF's mobile base: prismatic x, y, revolute theta
const char* const kHead[] = {"head_pan_joint", "head_tilt_joint"};

struct Gripper {
  const char* frame;   // the attachment frame the grasps name
  const char* prefix;  // the PR2's link and joint prefix
};
const Gripper kGrippers[] = {{"r_gripper", "r_"}, {"l_gripper", "l_"}};

std::string num(double v) {
  if (std::abs(v) < 1e-12) v = 0.0;
  return fmt::format("{:.10g}", v);
}

std::string list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return "[" + out + "]";
}

struct Template {
  std::vector<std::pair<std::string, std::string>> disabled;
  std::string collisionModel;
};

// The robot of `file` that loads `urdf`: its disabled_collisions and collision_model.
Template readTemplate(const fs::path& file, const fs::path& urdf) {
  Template out;
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw InputError(SourceLocation{file.string(), 0, 0}, "file not found or not readable (--robot-template)");
  } catch (const YAML::Exception& e) {
    throw InputError(SourceLocation{file.string(), e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  std::error_code ec;
  try {
    for (const auto& robot : root["robots"]) {
      if (!robot["urdf"]) continue;
      const fs::path path = file.parent_path() / robot["urdf"].as<std::string>();
      if (!fs::equivalent(path, urdf, ec)) continue;
      for (const auto& pair : robot["disabled_collisions"])
        if (pair.IsSequence() && pair.size() == 2)
          out.disabled.emplace_back(pair[0].as<std::string>(), pair[1].as<std::string>());
      if (robot["collision_model"]) out.collisionModel = robot["collision_model"].as<std::string>();
      return out;
    }
  } catch (const YAML::Exception& e) {
    throw InputError(SourceLocation{file.string(), e.mark.line + 1, e.mark.column + 1},
                     "not the robots of a world file (--robot-template): " + e.msg);
  }
  throw InputError(SourceLocation{file.string(), 0, 0},
                   "no robot of this world file loads the URDF '" + urdf.string() + "' (--robot-template)");
}

class RobotWriter {
 public:
  RobotWriter(const TampProblem& p, const TampScene& scene, const fs::path& outDir, const TampImportOptions& o,
              std::vector<TampDiagnostic>& d)
      : p_(p), scene_(scene), outDir_(outDir), o_(o), d_(d) {
    description_ = loadUrdf(o.robotUrdf);
    for (const auto& j : description_.joints) joints_[j.name] = &j;
    for (const auto& l : description_.links) links_.insert(l.name);
    if (o.robotTemplate) template_ = readTemplate(*o.robotTemplate, o.robotUrdf);
  }

  TampRobotYaml run() {
    TampRobotYaml out;
    for (const auto& r : p_.robots) out.yaml += robot(r, out.bases);
    return out;
  }

 private:
  void warn(int line, const std::string& m) { d_.push_back({Kind::kWarning, p_.file, line, m}); }
  void note(int line, const std::string& m) { d_.push_back({Kind::kNote, p_.file, line, m}); }

  const geometry::Joint& joint(const TampRobot& r, const std::string& name, int line, const std::string& why) const {
    auto it = joints_.find(name);
    if (it == joints_.end())
      throw InputError(SourceLocation{p_.file, line, 0}, "robot '" + r.name + "': the URDF '" + o_.robotUrdf.string() +
                                                             "' has no joint '" + name + "' (" + why + ")");
    return *it->second;
  }

  // `name: value`, the value moved into the joint's limits (with a warning) when outside.
  std::string initial(const TampRobot& r, const std::string& name, double value, int line, const std::string& why) {
    const geometry::Joint& j = joint(r, name, line, why);
    if (!j.limits.empty() && (value < j.limits[0].first || value > j.limits[0].second)) {
      const double clamped = std::clamp(value, j.limits[0].first, j.limits[0].second);
      warn(line, fmt::format("robot '{}': {} = {} is outside the joint's limits [{}, {}]: rule 'clamp': {}", r.name,
                             name, num(value), num(j.limits[0].first), num(j.limits[0].second), num(clamped)));
      value = clamped;
    }
    return name + ": " + num(value);
  }

  bool hasBase() const {
    for (const char* n : kBase)
      if (!joints_.count(n)) return false;
    return joints_.at("x")->type == geometry::JointType::kPrismatic &&
           joints_.at("y")->type == geometry::JointType::kPrismatic &&
           joints_.at("theta")->type == geometry::JointType::kRevolute;
  }

  std::string robot(const TampRobot& r, std::vector<Eigen::Vector3d>& bases);
  std::string baseYaml(const TampRobot& r, std::vector<std::string>& initial, std::vector<Eigen::Vector3d>& bases);

  const TampProblem& p_;
  const TampScene& scene_;
  fs::path outDir_;
  const TampImportOptions& o_;
  std::vector<TampDiagnostic>& d_;
  geometry::RobotDescription description_;
  std::map<std::string, const geometry::Joint*> joints_;
  std::set<std::string> links_;
  Template template_;
};

// `base:` and the base joints' initial values; the base height checked against the floor.
std::string RobotWriter::baseYaml(const TampRobot& r, std::vector<std::string>& init,
                                  std::vector<Eigen::Vector3d>& bases) {
  const auto check = checkRotation(r.baseR);
  if (check.deviation > 1e-2 || check.reflection || check.degenerate)
    throw InputError(SourceLocation{p_.file, r.baseLine, 0},
                     "robot '" + r.name + "' <basepose>: its 3 x 3 block is not a rotation");
  Eigen::Vector3d t = r.baseT;
  if (scene_.hasStatic && std::abs(t.z() - scene_.floor) > o_.baseTolerance) {
    std::string m = fmt::format(
        "robot '{}': its base is at z = {}, {:.3f} m {} the lowest point of the static bodies (z = {:.4g}, the floor "
        "they stand on; the format states no frame convention for the base)",
        r.name, num(t.z()), std::abs(t.z() - scene_.floor), t.z() < scene_.floor ? "below" : "above", scene_.floor);
    if (o_.baseHeight == TampBaseHeight::kFloor) {
      t.z() = scene_.floor;
      warn(r.baseLine, m + fmt::format(": rule 'floor' (--base-height floor): the base is put on that floor, z = {:.4g}",
                                       scene_.floor));
    } else {
      warn(r.baseLine, m + ": kept as written (--base-height floor puts it on that floor)");
    }
  }
  bases.push_back(t);
  const Eigen::Matrix3d R = check.nearest;
  const bool upright = std::abs(R(2, 2) - 1.0) < 1e-9;
  if (hasBase() && upright) {
    // The base joints carry the planar part; the URDF's root stays at the base's height.
    init.push_back("x: " + num(t.x()));
    init.push_back("y: " + num(t.y()));
    init.push_back("theta: " + num(std::atan2(R(1, 0), R(0, 0))));
    return "{xyz: [0, 0, " + num(t.z()) + "]}";
  }
  if (hasBase())
    warn(r.baseLine, "robot '" + r.name + "': the base pose is tilted: it is the URDF root's pose, and the base joints "
                                          "x, y, theta start at 0 (they move in the tilted plane)");
  const Eigen::Vector3d rpy = geometry::rpyFromRotation(R);
  return "{xyz: [" + num(t.x()) + ", " + num(t.y()) + ", " + num(t.z()) + "], rpy: [" + num(rpy.x()) + ", " +
         num(rpy.y()) + ", " + num(rpy.z()) + "]}";
}

std::string RobotWriter::robot(const TampRobot& r, std::vector<Eigen::Vector3d>& bases) {
  const std::string urdf = fs::weakly_canonical(fs::absolute(o_.robotUrdf))
                               .lexically_relative(fs::weakly_canonical(fs::absolute(outDir_)))
                               .generic_string();
  if (!r.urdf.empty())
    note(r.urdfLine, "robot '" + r.name + "' names the model '" + r.urdf + "': the import uses '" +
                         o_.robotUrdf.string() + "' (--robot)");
  std::vector<std::string> init, moving;
  const std::string base = baseYaml(r, init, bases);
  std::string groups;
  std::vector<std::string> groupNames;
  auto group = [&](const std::string& name, const std::vector<std::string>& joints) {
    groups += "      " + name + ": " + list(joints) + "\n";
    groupNames.push_back(name);
  };
  if (hasBase()) group("base", {"x", "y", "theta"});
  if (r.moveBase && hasBase()) moving.insert(moving.end(), {"x", "y", "theta"});
  if (!r.moveBase)
    note(r.moveBaseLine, "robot '" + r.name + "': <movebase> false: the base joints x, y, theta are left out of the "
                                              "groups it moves (torso-arms, or what --moves names): they keep their initial values");
  else if (!hasBase())
    warn(r.moveBaseLine ? r.moveBaseLine : r.line,
         "robot '" + r.name + "': <movebase> true, but the URDF has no mobile base (joints x, y, theta): the base "
                              "stays where <basepose> puts it");
  joint(r, kTorso, r.line, "the format's <torso> is the PR2's torso lift");
  group("torso", {kTorso});
  moving.push_back(kTorso);
  if (r.torso) init.push_back(initial(r, kTorso, *r.torso, r.torsoLine, "the format's <torso>"));
  for (const char* side : {"r", "l"}) {
    std::vector<std::string> arm;
    const auto& values = side[0] == 'r' ? r.rightArm : r.leftArm;
    const int line = side[0] == 'r' ? r.rightLine : r.leftLine;
    for (std::size_t k = 0; k < 7; ++k) {
      const std::string name = std::string(side) + "_" + kArmJoints[k];
      joint(r, name, line ? line : r.line, "the format's arms are the PR2's seven arm joints");
      arm.push_back(name);
      if (values) init.push_back(initial(r, name, (*values)[k], line, "the format's arm values"));
    }
    group(side[0] == 'r' ? "right_arm" : "left_arm", arm);
    moving.insert(moving.end(), arm.begin(), arm.end());
  }
  // One arm with the torso: its reach up and down (a disc at the edge of the reach).
  for (const char* side : {"right", "left"}) {
    std::vector<std::string> joints{kTorso};
    for (std::size_t k = 0; k < 7; ++k) joints.push_back(std::string(1, side[0]) + "_" + kArmJoints[k]);
    group(std::string("torso-") + side + "_arm", joints);
  }
  if (joints_.count(kHead[0]) && joints_.count(kHead[1])) group("head", {kHead[0], kHead[1]});
  const std::string allName = r.moveBase && hasBase() ? "base-torso-arms" : "torso-arms";
  group(allName, moving);
  const std::string movingName = o_.moves.empty() ? allName : o_.moves;
  if (!o_.moves.empty()) {
    if (std::find(groupNames.begin(), groupNames.end(), o_.moves) == groupNames.end())
      throw InputError(SourceLocation{p_.file, r.line, 0},
                       "robot '" + r.name + "': --moves " + o_.moves + ": no such group (the groups: " +
                           fmt::format("{}", fmt::join(groupNames, ", ")) + ")");
    note(r.line, "robot '" + r.name + "': moves: " + o_.moves + " (--moves): the joints outside it keep their "
                                                              "initial values");
  }
  std::string frames;
  for (const Gripper& g : kGrippers) {
    const std::string link = std::string(g.prefix) + "gripper_tool_frame";
    if (!links_.count(link))
      throw InputError(SourceLocation{p_.file, r.line, 0}, "robot '" + r.name + "': the URDF has no link '" + link +
                                                               "' (the gripper's tool frame, where grasps hold)");
    std::vector<std::string> touch;
    for (const char* l : {"l_finger_link", "r_finger_link", "l_finger_tip_link", "r_finger_tip_link"})
      if (links_.count(std::string(g.prefix) + "gripper_" + l)) touch.push_back(std::string(g.prefix) + "gripper_" + l);
    frames += std::string("      - {name: ") + g.frame + ", link: " + link + ", touch_links: " + list(touch) + "}\n";
    // The fingers stay open (the format says nothing of them): the finger joint's upper limit.
    const std::string finger = std::string(g.prefix) + "gripper_l_finger_joint";
    if (joints_.count(finger) && !joints_.at(finger)->limits.empty())
      init.push_back(finger + ": " + num(joints_.at(finger)->limits[0].second));
  }
  std::string y = "  - name: " + r.name + "\n    urdf: " + urdf + "\n    base: " + base + "\n";
  if (!template_.collisionModel.empty()) y += "    collision_model: " + template_.collisionModel + "\n";
  y += "    groups:\n" + groups + "    moves: " + movingName + "\n    frames:\n" + frames;
  std::string disabled;
  for (const auto& [a, b] : template_.disabled) {
    if (!links_.count(a) || !links_.count(b)) {
      warn(0, "--robot-template: the pair [" + a + ", " + b + "] names a link the URDF does not have: left out");
      continue;
    }
    disabled += "      - [" + a + ", " + b + "]\n";
  }
  if (!disabled.empty()) y += "    disabled_collisions:\n" + disabled;
  y += "    initial:\n";
  for (const auto& i : init) y += "      " + i + "\n";
  return y;
}

}  // namespace

std::vector<std::string> tampGripperFrames() {
  std::vector<std::string> out;
  for (const Gripper& g : kGrippers) out.push_back(g.frame);
  return out;
}

TampRobotYaml tampRobotsYaml(const TampProblem& problem, const TampScene& scene, const fs::path& outDir,
                             const TampImportOptions& options, std::vector<TampDiagnostic>& diagnostics) {
  if (problem.robots.empty()) return {};
  return RobotWriter(problem, scene, outDir, options, diagnostics).run();
}

}  // namespace asymov::io::detail
