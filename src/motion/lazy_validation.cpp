#include "motion/lazy_validation.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <stdexcept>

namespace asymov::motion {

std::string Blockage::describe(const Roadmap& roadmap, std::span<const Obstacle> obstacles) const {
  const std::string who = obstacle < obstacles.size() && !obstacles[obstacle].name.empty()
                              ? obstacles[obstacle].name
                              : fmt::format("obstacle {}", obstacle);
  if (node.valid())
    return fmt::format("node {} ({}) collides with {}", node.value(), roadmap.space().format(roadmap.config(node)),
                       who);
  const RoadmapEdge& e = roadmap.edge(edge);
  return fmt::format("edge {} (node {} to node {}) is blocked by {}", edge.value(), e.a.value(), e.b.value(), who);
}

LazyValidator::LazyValidator(const Roadmap& roadmap, double resolution)
    : roadmap_(&roadmap),
      unused_([](const Config&) { return true; }),
      validator_(roadmap.space(), unused_, resolution) {}

void LazyValidator::SlotVerdicts::put(std::uint32_t slot, bool free) {
  if (!slots.emplace(slot, free).second || free) return;
  block(slot);
}

void LazyValidator::SlotVerdicts::block(std::uint32_t slot) {
  slots[slot] = false;
  std::vector<std::uint64_t>& bits = isEdgeSlot(slot) ? blockedEdges : blockedNodes;
  const std::uint32_t i = slotIndex(slot);
  if (bits.size() <= i / 64) bits.resize(i / 64 + 1, 0);
  bits[i / 64] |= std::uint64_t{1} << (i % 64);
}

void LazyValidator::condemn(EdgeId e, std::uint64_t key) {
  cache_[key].block(edgeSlot(e));
  namings_.clear();  // they were computed with the edge free
}

std::vector<std::uint64_t> LazyValidator::keys() const {
  std::vector<std::uint64_t> out;
  for (const auto& [key, v] : cache_)
    if (v.size() > 0) out.push_back(key);
  std::sort(out.begin(), out.end());
  return out;
}

KnownVerdicts LazyValidator::verdicts(std::uint64_t key) const {
  KnownVerdicts out;
  auto it = cache_.find(key);
  if (it == cache_.end()) return out;
  for (const auto& [slot, free] : it->second.slots) {
    const auto i = static_cast<std::int32_t>(slotIndex(slot));
    if (isEdgeSlot(slot))
      (free ? out.freeEdges : out.blockedEdges).emplace_back(i);
    else
      (free ? out.freeNodes : out.blockedNodes).emplace_back(i);
  }
  for (auto* v : {&out.freeNodes, &out.blockedNodes}) std::sort(v->begin(), v->end());
  for (auto* v : {&out.freeEdges, &out.blockedEdges}) std::sort(v->begin(), v->end());
  return out;
}

void LazyValidator::restore(std::uint64_t key, const KnownVerdicts& known) {
  for (const auto* v : {&known.freeNodes, &known.blockedNodes})
    for (NodeId n : *v)
      if (!roadmap_->contains(n))
        throw std::invalid_argument(fmt::format("lazy validation: no node {} to restore a verdict of", n.value()));
  for (const auto* v : {&known.freeEdges, &known.blockedEdges})
    for (EdgeId e : *v)
      if (!roadmap_->contains(e))
        throw std::invalid_argument(fmt::format("lazy validation: no edge {} to restore a verdict of", e.value()));
  SlotVerdicts& verdicts = cache_[key];
  for (NodeId n : known.freeNodes) verdicts.put(nodeSlot(n), true);
  for (NodeId n : known.blockedNodes) verdicts.put(nodeSlot(n), false);
  for (EdgeId e : known.freeEdges) verdicts.put(edgeSlot(e), true);
  for (EdgeId e : known.blockedEdges) verdicts.put(edgeSlot(e), false);
  namings_.clear();
}

std::optional<bool> LazyValidator::known(std::uint64_t key, std::uint32_t slot) const {
  auto it = cache_.find(key);
  if (it == cache_.end()) return std::nullopt;
  return it->second.get(slot);
}

std::optional<bool> LazyValidator::knownNode(NodeId n, std::uint64_t key) const { return known(key, nodeSlot(n)); }

std::optional<bool> LazyValidator::knownEdge(EdgeId e, std::uint64_t key) const { return known(key, edgeSlot(e)); }

bool LazyValidator::nodeValid(NodeId n, const Obstacle& obstacle) {
  if (!obstacle.checker) throw std::invalid_argument("lazy validation: obstacle without checker");
  const Config& q = roadmap_->config(n);
  auto& verdicts = cache_[obstacle.key];
  if (auto v = verdicts.get(nodeSlot(n))) {
    ++stats_.cacheHits;
    return *v;
  }
  ++stats_.nodeChecks;
  ++stats_.stateChecks;
  const bool free = obstacle.checker->isValid(q);
  verdicts.put(nodeSlot(n), free);
  return free;
}

bool LazyValidator::edgeValid(EdgeId e, const Obstacle& obstacle) {
  if (!obstacle.checker) throw std::invalid_argument("lazy validation: obstacle without checker");
  const RoadmapEdge& edge = roadmap_->edge(e);
  {
    if (auto v = cache_[obstacle.key].get(edgeSlot(e))) {
      ++stats_.cacheHits;
      return *v;
    }
  }
  // An edge is free when both its ends and its interior are.
  bool free = nodeValid(edge.a, obstacle) && nodeValid(edge.b, obstacle);
  if (free) {
    ++stats_.edgeChecks;
    const std::uint64_t before = validator_.stateChecks();
    free = validator_.checkMotionWith(*obstacle.checker, roadmap_->config(edge.a), roadmap_->config(edge.b),
                                      resolutionFor(obstacle));
    stats_.stateChecks += validator_.stateChecks() - before;
  }
  cache_[obstacle.key].put(edgeSlot(e), free);
  return free;
}

std::optional<Blockage> LazyValidator::checkPath(const RoadmapPath& path, std::span<const Obstacle> obstacles) {
  // Nodes first: one check each, and a blocked node rules out two edges.
  for (NodeId n : path.nodes)
    for (std::size_t o = 0; o < obstacles.size(); ++o)
      if (!nodeValid(n, obstacles[o])) return Blockage{o, n, EdgeId::invalid()};
  for (EdgeId e : path.edges)
    for (std::size_t o = 0; o < obstacles.size(); ++o)
      if (!edgeValid(e, obstacles[o])) return Blockage{o, NodeId::invalid(), e};
  return std::nullopt;
}

std::optional<std::pair<std::size_t, std::size_t>> LazyValidator::checkPath(const Path& path,
                                                                            std::span<const Obstacle> obstacles) {
  const auto& w = path.waypoints();
  for (std::size_t i = 0; i < w.size(); ++i)
    for (std::size_t o = 0; o < obstacles.size(); ++o) {
      ++stats_.stateChecks;
      if (!obstacles[o].checker->isValid(w[i])) return std::pair{i, o};
    }
  for (std::size_t i = 0; i + 1 < w.size(); ++i)
    for (std::size_t o = 0; o < obstacles.size(); ++o) {
      const std::uint64_t before = validator_.stateChecks();
      const bool free = validator_.checkMotionWith(*obstacles[o].checker, w[i], w[i + 1], resolutionFor(obstacles[o]));
      stats_.stateChecks += validator_.stateChecks() - before;
      if (!free) return std::pair{i, o};
    }
  return std::nullopt;
}

// No path with what earlier searches found blocked: name the obstacles whose earlier verdicts
// alone cut every path (a path exists when only that obstacle's verdicts are ignored), each
// with the first of its blocked nodes or edges on that path.
SearchOptions LazyValidator::avoiding(const std::vector<const SlotVerdicts*>& verdicts, std::size_t skip) {
  SearchOptions options;
  options.nodeAllowed = [&verdicts, skip](NodeId n) {
    for (std::size_t o = 0; o < verdicts.size(); ++o)
      if (o != skip && isBlocked(verdicts[o], nodeSlot(n))) return false;
    return true;
  };
  options.edgeAllowed = [&verdicts, skip](EdgeId e) {
    for (std::size_t o = 0; o < verdicts.size(); ++o)
      if (o != skip && isBlocked(verdicts[o], edgeSlot(e))) return false;
    return true;
  };
  return options;
}

std::vector<std::uint64_t> LazyValidator::queryKey(std::span<const NodeId> from, std::span<const NodeId> to,
                                                   std::span<const Obstacle> obstacles,
                                                   const std::vector<const SlotVerdicts*>& verdicts) const {
  std::vector<std::uint64_t> query{roadmap_->nodeCount(), roadmap_->edgeCount(), from.size()};
  for (NodeId n : from) query.push_back(static_cast<std::uint64_t>(n.value()));
  for (NodeId n : to) query.push_back(static_cast<std::uint64_t>(n.value()));
  for (std::size_t o = 0; o < obstacles.size(); ++o) {
    query.push_back(obstacles[o].key);
    query.push_back(verdicts[o] ? verdicts[o]->size() : 0);
  }
  return query;
}

void LazyValidator::nameKnownBlockages(std::vector<std::uint64_t> query, std::span<const NodeId> from,
                                       std::span<const NodeId> to, std::span<const Obstacle> obstacles,
                                       const std::vector<const SlotVerdicts*>& verdicts, LazyPathResult& result) {
  if (auto it = namings_.find(query); it != namings_.end()) {
    ++stats_.namingHits;
    result.blockages.insert(result.blockages.end(), it->second.begin(), it->second.end());
    return;
  }
  const std::size_t first = result.blockages.size();
  for (std::size_t skip = 0; skip < obstacles.size(); ++skip) {
    SearchOptions options = avoiding(verdicts, skip);
    // Most of these searches fail (the skipped obstacle is not alone in the way) and explore
    // the whole component: the A* heuristic would only add its cost.
    options.useHeuristic = false;
    std::optional<RoadmapPath> path = shortestPath(*roadmap_, from, to, options);
    if (!path) continue;
    Blockage b;
    b.obstacle = skip;
    for (NodeId n : path->nodes)
      if (isBlocked(verdicts[skip], nodeSlot(n))) {
        b.node = n;
        break;
      }
    if (!b.node.valid())
      for (EdgeId e : path->edges)
        if (isBlocked(verdicts[skip], edgeSlot(e))) {
          b.edge = e;
          break;
        }
    if (b.node.valid() || b.edge.valid()) result.blockages.push_back(b);
  }
  // A cache, not a record: bounded (a long search stuck among blocked motions asks many
  // different queries), everything is computed again after it is emptied.
  if (namings_.size() >= kMaxNamings) namings_.clear();
  namings_.emplace(
      std::move(query),
      std::vector<Blockage>(result.blockages.begin() + static_cast<std::ptrdiff_t>(first), result.blockages.end()));
}

LazyPathResult LazyValidator::findPath(std::span<const NodeId> from, std::span<const NodeId> to,
                                       std::span<const Obstacle> obstacles, const StopCondition& stop) {
  LazyPathResult result;
  // Each obstacle's verdicts, looked up once; made here when there are none yet, so that the
  // checks below add to the same maps (elements of an unordered_map never move).
  std::vector<const SlotVerdicts*> verdicts;
  verdicts.reserve(obstacles.size());
  for (const Obstacle& o : obstacles) verdicts.push_back(&cache_[o.key]);
  const SearchOptions options = avoiding(verdicts);
  // The query with the verdicts known now. When it was asked before with as many verdicts and
  // its first search failed (its blockages were named then), that search fails again: the
  // verdicts it avoids are the same, and the roadmap has not grown. Skipping it changes no
  // answer; it saves a search of the whole component.
  std::vector<std::uint64_t> query = queryKey(from, to, obstacles, verdicts);
  while (true) {
    if (stop(result.searches)) {
      result.stopped = true;
      result.failure = fmt::format("{} after {} searches", stop.reason(), result.searches);
      return result;
    }
    ++result.searches;
    std::optional<RoadmapPath> candidate;
    if (result.searches > 1 || !namings_.contains(query))
      candidate = shortestPath(*roadmap_, from, to, options);
    else
      ++stats_.knownFailures;
    if (!candidate) {
      if (result.blockages.empty()) nameKnownBlockages(std::move(query), from, to, obstacles, verdicts, result);
      result.failure =
          result.blockages.empty()
              ? "the start and goal nodes are not connected in the roadmap"
              : fmt::format("every roadmap path is blocked ({} blockages found, first: {})", result.blockages.size(),
                            result.blockages.front().describe(*roadmap_, obstacles));
      return result;
    }
    std::optional<Blockage> blocked = checkPath(*candidate, obstacles);
    if (!blocked) {
      result.path = std::move(candidate);
      return result;
    }
    result.blockages.push_back(*blocked);
  }
}

}  // namespace asymov::motion
