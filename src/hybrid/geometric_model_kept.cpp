// Roadmaps kept across problems (kept_roadmaps.hpp, docs/roadmaps-format.md): what the model
// hands over at the end of a run, and how a new model of the same world starts from it. Only
// what holds whatever the problem is kept: the roadmaps (built against the static world alone),
// the verdicts of lazy validation (each names a body at a pose by its key), the edges proven free
// of the static world or condemned, and the placements on static surfaces; the placements where
// objects start, or on other objects, belong to one problem.
#include <fmt/core.h>

#include <algorithm>
#include <stdexcept>

#include "core/error.hpp"
#include "hybrid/geometric_model.hpp"

namespace asymov::hybrid {

namespace geo = asymov::geometry;
using motion::Config;
using motion::NodeId;

namespace {

Eigen::Isometry3d poseOf(const std::array<double, 12>& rows) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) pose.matrix()(r, c) = rows[static_cast<std::size_t>(4 * r + c)];
  return pose;
}

std::array<double, 12> rowsOf(const Eigen::Isometry3d& pose) {
  std::array<double, 12> rows{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) rows[static_cast<std::size_t>(4 * r + c)] = pose.matrix()(r, c);
  return rows;
}

std::vector<std::int32_t> sortedEdges(const std::unordered_set<std::int32_t>& edges) {
  std::vector<std::int32_t> out(edges.begin(), edges.end());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

void GeometricModel::failKept(const std::string& message, bool mismatch) const {
  const KeptRoadmaps& k = *options_.kept;
  const SourceLocation where{k.source.empty() ? std::string("kept roadmaps") : k.source};
  if (mismatch) throw InputError(where, message, ExitCode::kRoadmapsMismatch);
  throw InputError(where, message);
}

void GeometricModel::checkKept() const {
  const KeptRoadmaps& k = *options_.kept;
  const std::string difference = fingerprintDifference(k.fingerprint, fingerprintOf(*problem_, options_));
  if (!difference.empty())
    failKept(fmt::format("these roadmaps were learnt in another world ('{}'; this problem's is '{}'): {}. They are "
                         "used only where they were learnt: name another file, or delete this one to start afresh",
                         k.world, world().name(), difference),
             true);
}

void GeometricModel::restoreRoadmap(int u) {
  const KeptRoadmaps& k = *options_.kept;
  Unit& un = unit(u);
  if (static_cast<std::size_t>(u) >= k.roadmaps.size() || k.roadmaps[static_cast<std::size_t>(u)].name != un.name)
    failKept(fmt::format("roadmap {} should be '{}' here, the file has {}", u, un.name,
                         static_cast<std::size_t>(u) < k.roadmaps.size()
                             ? "'" + k.roadmaps[static_cast<std::size_t>(u)].name + "'"
                             : fmt::format("{} roadmaps only", k.roadmaps.size())),
             true);
  const KeptRoadmap& r = k.roadmaps[static_cast<std::size_t>(u)];
  if (r.dimension != static_cast<std::size_t>(un.space->dimension()))
    failKept(
        fmt::format("roadmap '{}' has {} values per node, this robot {}", r.name, r.dimension, un.space->dimension()),
        true);
  try {
    for (std::size_t n = 0; n < r.nodes.size(); ++n) {
      const Config q = Eigen::Map<const Eigen::VectorXd>(r.nodes[n].data(), static_cast<Eigen::Index>(r.dimension));
      un.roadmap->addNode(q, r.roles[n]);
    }
    for (std::size_t e = 0; e < r.edges.size(); ++e) {
      const KeptRoadmap::Edge& edge = r.edges[e];
      if (un.roadmap->addEdge(NodeId(edge.a), NodeId(edge.b), edge.cost).index() != e)
        failKept(fmt::format("roadmap '{}': edge {} joins nodes {} and {} again", r.name, e, edge.a, edge.b), false);
    }
    for (const KeptVerdicts& v : r.verdicts) un.lazy->restore(v.key, v.verdicts);
  } catch (const std::invalid_argument& e) {
    failKept(fmt::format("roadmap '{}': {}", r.name, e.what()), false);
  }
  for (std::int32_t e : r.certified) un.certifiedEdges.insert(e);
  for (std::int32_t e : r.condemned) condemn(u, motion::EdgeId(e));
}

void GeometricModel::restorePlacements() {
  const KeptRoadmaps& k = *options_.kept;
  if (k.roadmaps.size() != units_.size())
    failKept(fmt::format("the file has {} roadmaps, this problem {}", k.roadmaps.size(), units_.size()), true);
  const auto surfaces = world().surfaces();
  std::vector<int> index;
  for (const KeptPlacement& kp : k.placements) {
    if (static_cast<std::size_t>(kp.objectIndex) >= world().objectIds().size() ||
        static_cast<std::size_t>(kp.surface) >= surfaces.size() ||
        surfaces[static_cast<std::size_t>(kp.surface)].onObject())
      failKept(fmt::format("placement {}: no such object, or not a static surface", index.size()), true);
    PlacementRecord rec;
    rec.object = world().objectIds()[static_cast<std::size_t>(kp.objectIndex)];
    rec.objectIndex = kp.objectIndex;
    rec.pose = poseOf(kp.pose);
    rec.surface = kp.surface;
    rec.config = world().robot(rec.object).configurationForBasePose(rec.pose, 1e-3);
    rec.lift = liftOf(rec);
    placements_.push_back(std::move(rec));
    index.push_back(static_cast<int>(placements_.size()) - 1);
  }
  for (const KeptGrasp& kg : k.grasps) {
    const Unit& transfer = unit(kg.transferUnit);
    if (transfer.grasp != kg.grasp || transfer.inner != kg.transitUnit || transfer.robotIndex != kg.robotIndex ||
        transfer.object != placements_[static_cast<std::size_t>(index[static_cast<std::size_t>(kg.placement)])].object)
      failKept(fmt::format("grasp record {} does not fit the roadmaps it joins", grasps_.size()), true);
    const int gi = static_cast<int>(grasps_.size());
    const int p = index[static_cast<std::size_t>(kg.placement)];
    grasps_.push_back(
        {p, kg.robotIndex, kg.grasp, kg.transitUnit, NodeId(kg.transitNode), kg.transferUnit, NodeId(kg.transferNode)});
    placements_[static_cast<std::size_t>(p)].grasps.push_back(gi);
    for (const auto& [u, n] :
         {std::pair{kg.transitUnit, kg.transitNode}, std::pair{kg.transferUnit, kg.transferNode}}) {
      Unit& un = unit(u);
      if (un.nodeGrasp.size() <= static_cast<std::size_t>(n)) un.nodeGrasp.resize(static_cast<std::size_t>(n) + 1, -1);
      un.nodeGrasp[static_cast<std::size_t>(n)] = gi;
      un.graspNodes.push_back(gi);
    }
  }
}

motion::AddResult GeometricModel::addSpecific(Unit& un, const Config& q) {
  if (options_.kept && un.roadmap->nodeCount() > 0 && un.space->satisfiesBounds(q)) {
    Config stored = q;
    un.space->enforceBounds(stored);
    const auto near = un.roadmap->nearestNodes(stored, 1);
    if (!near.empty() && near[0].distance == 0.0 && un.roadmap->node(near[0].node).role != motion::NodeRole::kApproach)
      return motion::AddResult{near[0].node, 0, {}};
  }
  return un.grower->addConfiguration(q);
}

KeptRoadmaps GeometricModel::kept() const {
  KeptRoadmaps k;
  k.fingerprint = fingerprintOf(*problem_, options_);
  k.world = world().name();
  for (const auto& un : units_) {
    KeptRoadmap& r = k.roadmaps.emplace_back();
    r.name = un->name;
    r.dimension = static_cast<std::size_t>(un->space->dimension());
    const motion::Roadmap& map = *un->roadmap;
    for (std::size_t n = 0; n < map.nodeCount(); ++n) {
      const motion::RoadmapNode& node = map.node(NodeId(static_cast<std::int32_t>(n)));
      r.nodes.emplace_back(node.config.data(), node.config.data() + node.config.size());
      r.roles.push_back(node.role);
    }
    for (std::size_t e = 0; e < map.edgeCount(); ++e) {
      const motion::RoadmapEdge& edge = map.edge(motion::EdgeId(static_cast<std::int32_t>(e)));
      r.edges.push_back({edge.a.value(), edge.b.value(), edge.cost});
    }
    for (std::uint64_t key : un->lazy->keys()) r.verdicts.push_back({key, un->lazy->verdicts(key)});
    r.certified = sortedEdges(un->certifiedEdges);
    r.condemned = sortedEdges(un->condemnedEdges);
  }
  const auto surfaces = world().surfaces();
  std::vector<int> index(placements_.size(), -1);
  for (std::size_t p = 0; p < placements_.size(); ++p) {
    const PlacementRecord& rec = placements_[p];
    if (rec.support >= 0 || rec.surface < 0 || surfaces[static_cast<std::size_t>(rec.surface)].onObject()) continue;
    index[p] = static_cast<int>(k.placements.size());
    k.placements.push_back({rec.objectIndex, rowsOf(rec.pose), rec.surface});
  }
  for (const GraspRecord& g : grasps_) {
    const int p = index[static_cast<std::size_t>(g.placement)];
    if (p < 0) continue;
    k.grasps.push_back(
        {p, g.robotIndex, g.grasp, g.transitUnit, g.transitNode.value(), g.transferUnit, g.transferNode.value()});
  }
  return k;
}

}  // namespace asymov::hybrid
