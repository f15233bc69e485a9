#include "hybrid/world_fingerprint.hpp"

#include <fmt/core.h>

#include <cstring>
#include <span>
#include <variant>
#include <vector>

#include "hybrid/geometric_model.hpp"
#include "hybrid/problem.hpp"

namespace asymov::hybrid {

namespace geo = asymov::geometry;

namespace {

// Bumped whenever what a kept verdict means changes (how edges are checked, what a key names):
// files of the rules before are then refused as of another world.
constexpr std::uint64_t kValidityRules = 1;

// An order-dependent 64-bit hash of a stream of words (splitmix64's finaliser on each step).
class Hasher {
 public:
  void add(std::uint64_t v) { h_ = mix(h_ ^ mix(v)); }
  void add(int v) { add(static_cast<std::uint64_t>(static_cast<std::int64_t>(v))); }
  void add(bool v) { add(std::uint64_t{v ? 1u : 0u}); }
  void add(double v) {
    if (v == 0.0) v = 0.0;  // -0 and 0 are the same value
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    add(bits);
  }
  void add(const std::string& s) {
    add(static_cast<std::uint64_t>(s.size()));
    for (char c : s) add(static_cast<std::uint64_t>(static_cast<unsigned char>(c)));
  }
  void add(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) add(v[i]);
  }
  void add(const Eigen::Isometry3d& p) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) add(p.matrix()(r, c));
  }
  void add(const geo::TriangleMesh* mesh) {
    add(mesh != nullptr);
    if (!mesh) return;
    add(static_cast<std::uint64_t>(mesh->vertices.size()));
    for (const auto& v : mesh->vertices) add(Eigen::Vector3d(v));
    add(static_cast<std::uint64_t>(mesh->triangles.size()));
    for (const auto& t : mesh->triangles)
      for (std::int32_t i : t) add(static_cast<int>(i));
  }
  void add(std::span<const geo::Shape> shapes) {
    add(static_cast<std::uint64_t>(shapes.size()));
    for (const geo::Shape& s : shapes) {
      add(static_cast<std::uint64_t>(s.kind.index()));
      add(s.pose);
      if (const auto* b = std::get_if<geo::Box>(&s.kind)) add(Eigen::Vector3d(b->size));
      if (const auto* c = std::get_if<geo::Cylinder>(&s.kind)) {
        add(c->radius);
        add(c->length);
      }
      if (const auto* sp = std::get_if<geo::Sphere>(&s.kind)) add(sp->radius);
      if (const auto* m = std::get_if<geo::Mesh>(&s.kind)) {
        add(m->mesh.get());
        add(m->searchHull.get());
      }
    }
  }
  std::uint64_t value() const { return h_; }

 private:
  static std::uint64_t mix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
  }
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

std::uint64_t staticWorldHash(const geo::World& w) {
  Hasher h;
  h.add(Eigen::Vector3d(w.workspace().min()));
  h.add(Eigen::Vector3d(w.workspace().max()));
  h.add(static_cast<std::uint64_t>(w.staticBodies().size()));
  for (const geo::StaticBody& b : w.staticBodies()) {
    h.add(b.pose);
    h.add(b.collides);
    h.add(std::span<const geo::Shape>(b.shapes));
  }
  h.add(static_cast<std::uint64_t>(w.surfaces().size()));
  for (const geo::SupportSurface& s : w.surfaces()) {
    h.add(s.body.valid() ? static_cast<int>(s.body.value()) : -1);
    h.add(s.object.valid() ? static_cast<int>(s.object.value()) : -1);
    h.add(s.pose);
    h.add(s.size.x());
    h.add(s.size.y());
  }
  return h.value();
}

void addRobotModel(Hasher& h, const geo::RobotDescription& d) {
  h.add(d.name);
  h.add(d.controlled);
  h.add(static_cast<std::uint64_t>(d.links.size()));
  for (const geo::Body& link : d.links) h.add(std::span<const geo::Shape>(link.shapes));
  h.add(static_cast<std::uint64_t>(d.joints.size()));
  for (const geo::Joint& j : d.joints) {
    h.add(static_cast<int>(j.type));
    h.add(j.parent);
    h.add(j.child);
    h.add(j.origin);
    h.add(Eigen::Vector3d(j.axis));
    h.add(static_cast<std::uint64_t>(j.limits.size()));
    for (const auto& [lo, hi] : j.limits) {
      h.add(lo);
      h.add(hi);
    }
    h.add(j.mimic.has_value());
    if (j.mimic) {
      h.add(j.mimic->joint);
      h.add(j.mimic->multiplier);
      h.add(j.mimic->offset);
    }
  }
  h.add(static_cast<std::uint64_t>(d.frames.size()));
  for (const geo::AttachmentFrame& f : d.frames) {
    h.add(f.name);
    h.add(f.link);
    h.add(f.pose);
    for (int l : f.touchLinks) h.add(l);
  }
  for (const auto& [a, b] : d.allowedCollisions) {
    h.add(a);
    h.add(b);
  }
  h.add(static_cast<std::uint64_t>(d.groups.size()));
  for (const geo::JointGroup& g : d.groups) {
    h.add(g.name);
    for (int j : g.joints) h.add(j);
  }
}

void addGraspsAndPlacements(Hasher& h, const geo::World& w, geo::RobotId id) {
  h.add(static_cast<std::uint64_t>(w.grasps(id).size()));
  for (const geo::Grasp& g : w.grasps(id)) {
    h.add(g.frame);
    h.add(g.robot.valid() ? static_cast<int>(g.robot.value()) : -1);
    h.add(g.frameToObject);
    h.add(g.approach.has_value());
    if (g.approach) {
      h.add(Eigen::Vector3d(g.approach->direction));
      h.add(g.approach->distance);
      h.add(g.approach->touchLinks.has_value());
      if (g.approach->touchLinks)
        for (const std::string& l : *g.approach->touchLinks) h.add(l);
      h.add(g.approach->radius);
      h.add(g.approach->maxAngle);
    }
    for (const auto& [joint, value] : g.fingers) {
      h.add(joint);
      h.add(value);
    }
  }
  h.add(static_cast<std::uint64_t>(w.placements(id).size()));
  for (const geo::Placement& p : w.placements(id)) {
    for (int s : p.surfaces) h.add(s);
    h.add(p.offset);
    h.add(p.lift);
  }
}

std::uint64_t robotsHash(const geo::World& w) {
  Hasher h;
  h.add(w.robotCount());
  for (int i = 0; i < w.robotCount(); ++i) {
    const geo::RobotId id(i);
    const geo::Robot& robot = w.robot(id);
    addRobotModel(h, robot.description());
    // What the motions never move keeps its initial value in every roadmap (and the held values
    // of reach groups are initial values too); what they move is sampled.
    if (robot.controlled()) {
      const std::vector<bool> moving = w.movingVariables(id);
      const std::vector<double>& q0 = w.initialConfiguration(id);
      for (std::size_t k = 0; k < moving.size(); ++k) {
        h.add(moving[k]);
        if (!moving[k]) h.add(q0[k]);
      }
    }
    addGraspsAndPlacements(h, w, id);
  }
  return h.value();
}

std::uint64_t compositionsHash(const HybridProblem& problem) {
  Hasher h;
  h.add(static_cast<std::uint64_t>(problem.entities.size()));
  for (const EntityInfo& e : problem.entities) {
    h.add(e.name);
    h.add(static_cast<int>(e.kind));
    h.add(e.robot.valid() ? static_cast<int>(e.robot.value()) : -1);
    if (e.kind != io::EntityKind::kComposition) continue;
    h.add(e.load.valid() ? static_cast<int>(e.load.value()) : -1);
    for (int g : e.grasps) h.add(g);
    h.add(e.inner.valid() ? static_cast<int>(e.inner.value()) : -1);
    h.add(e.reachGroup);
    for (const auto& [v, value] : e.carry) {
      h.add(v);
      h.add(value);
    }
  }
  return h.value();
}

}  // namespace

WorldFingerprint fingerprintOf(const HybridProblem& problem, const GeometricOptions& options) {
  WorldFingerprint f;
  f.staticWorld = staticWorldHash(problem.world());
  f.robots = robotsHash(problem.world());
  f.compositions = compositionsHash(problem);
  Hasher v;
  v.add(kValidityRules);
  v.add(options.resolution);
  v.add(options.fineResolution);
  v.add(options.certify);
  f.validity = v.value();
  return f;
}

std::string fingerprintDifference(const WorldFingerprint& kept, const WorldFingerprint& now) {
  std::string out;
  auto part = [&out](bool differs, const char* what) {
    if (!differs) return;
    if (!out.empty()) out += "; ";
    out += what;
  };
  part(kept.staticWorld != now.staticWorld,
       "the static world differs (workspace, static bodies, their shapes and poses, or support surfaces)");
  part(kept.robots != now.robots,
       "the robots or objects differ (links, shapes, joints and limits, groups, what moves and the values of what "
       "does not, grasps or placements)");
  part(kept.compositions != now.compositions,
       "the robots and compositions of the links file differ (names, loads, grasps, reach or carry)");
  part(kept.validity != now.validity, "the validity options differ (--resolution, --fine-resolution or --certify)");
  return out;
}

std::string toHex(std::uint64_t value) { return fmt::format("{:016x}", value); }

std::optional<std::uint64_t> fromHex(const std::string& text) {
  if (text.size() != 16) return std::nullopt;
  std::uint64_t v = 0;
  for (char c : text) {
    int d = -1;
    if (c >= '0' && c <= '9') d = c - '0';
    if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
    if (d < 0) return std::nullopt;
    v = v << 4 | static_cast<std::uint64_t>(d);
  }
  return v;
}

}  // namespace asymov::hybrid
