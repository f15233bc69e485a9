// The import checked on the written world (tamp_xml.hpp): rule 'mesh-model'.
#include <algorithm>
#include <set>

#include "geometry/collision.hpp"
#include "io/tamp_xml.hpp"
#include "io/world_loader.hpp"

namespace asymov::io {

namespace fs = std::filesystem;

namespace {

// The static body's or object's name of a part, or "" for a robot's link.
std::string bodyName(const geometry::World& world, const geometry::CollisionPart& part) {
  using K = geometry::CollisionPart::Kind;
  if (part.kind == K::kStatic) return world.staticBodies()[static_cast<std::size_t>(part.owner)].name;
  if (part.kind == K::kObject) return world.robot(part.robot()).name();
  return "";
}

struct Checked {
  geometry::CollisionReport fine, search;
};

Checked checkWorld(const std::shared_ptr<const geometry::World>& world) {
  geometry::CollisionChecker fine(world), search(world, geometry::CollisionDetail::kSearch);
  return {fine.checkState(world->initialState()), search.checkState(world->initialState())};
}

}  // namespace

TampImport importAndWriteTampXml(const fs::path& file, const fs::path& outDir, TampImportOptions options,
                                 TampCheck* check) {
  TampImport import = importTampXml(file, outDir, options);
  writeTampImport(import, outDir);
  auto world = loadWorld(outDir / "world.yaml");
  Checked c = checkWorld(world);
  if (options.meshCollisionBodies.empty() && options.objectCollisionModel.empty() && !c.search.empty()) {
    // The pairs between objects and static bodies where only the hulls touch.
    std::set<std::string> bodies;
    bool robotInvolved = false;
    for (const auto& pair : c.search.pairs) {
      const bool meshesToo = std::any_of(c.fine.pairs.begin(), c.fine.pairs.end(), [&](const auto& f) {
        return (f.a == pair.a && f.b == pair.b) || (f.a == pair.b && f.b == pair.a);
      });
      if (meshesToo) continue;
      const std::string a = bodyName(*world, pair.a), b = bodyName(*world, pair.b);
      if (a.empty() || b.empty()) {
        robotInvolved = true;
        continue;
      }
      bodies.insert(a);
      bodies.insert(b);
    }
    if (!bodies.empty()) {
      options.meshCollisionBodies.assign(bodies.begin(), bodies.end());
      std::string names;
      for (const auto& n : bodies) names += (names.empty() ? "" : ", ") + n;
      import = importTampXml(file, outDir, options);
      import.diagnostics.push_back(
          {TampDiagnostic::Kind::kNote, file.string(), 0,
           "the convex hulls of " + names +
               " collide in the initial state where their meshes do not: rule 'mesh-model': their meshes get "
               "collision_model: mesh (the search checks the triangles)" +
               (robotInvolved ? "; the robot's hull collisions are left as they are" : "")});
      writeTampImport(import, outDir);
      world = loadWorld(outDir / "world.yaml");
      c = checkWorld(world);
    }
  }
  if (check) {
    const bool fineCollides = !c.fine.empty();
    check->hullsOnly = !fineCollides && !c.search.empty();
    check->collisions = (fineCollides ? c.fine : c.search).describe(*world);
  }
  return import;
}

}  // namespace asymov::io
