#include "motion/roadmap.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace asymov::motion {

const char* toString(NodeRole role) {
  switch (role) {
    case NodeRole::kSpecific: return "specific";
    case NodeRole::kGuard: return "guard";
    case NodeRole::kConnector: return "connector";
    case NodeRole::kSample: return "sample";
    case NodeRole::kApproach: return "approach";
  }
  return "?";
}

Roadmap::Roadmap(std::shared_ptr<const ConfigurationSpace> space, std::string name)
    : name_(std::move(name)), space_(std::move(space)) {
  if (!space_) throw std::invalid_argument("roadmap: no configuration space");
  index_ = std::make_unique<NearestNeighborIndex>(*space_,
                                                  [this](std::int32_t i) -> const Config& { return nodes_[i].config; });
}

Roadmap::~Roadmap() = default;

void Roadmap::checkNode(NodeId n, const char* what) const {
  if (!contains(n)) failNoNode(n, what);
}

void Roadmap::failNoNode(NodeId n, const char* what) const {
  throw std::out_of_range(
      fmt::format("roadmap '{}': {}: no node {}", name_, what, n.valid() ? std::to_string(n.value()) : "(invalid)"));
}

void Roadmap::failNoEdge(EdgeId e) const {
  throw std::out_of_range(fmt::format("roadmap '{}': no edge {}", name_, e.value()));
}

NodeId Roadmap::addNode(const Config& q, NodeRole role) {
  space_->checkConfig(q, fmt::format("roadmap '{}': new node", name_));
  const NodeId id(static_cast<std::int32_t>(nodes_.size()));
  Config stored = q;
  space_->enforceBounds(stored);  // angles wrapped: one representative per configuration
  nodes_.push_back({std::move(stored), role, {}});
  adjacency_.emplace_back();
  parent_.push_back(id);
  rank_.push_back(0);
  const ComponentId c(static_cast<std::int32_t>(components_.size()));
  components_.push_back({id, {id}});
  rootComponent_.push_back(c);
  ++aliveComponents_;
  index_->add(id.value());
  // Listeners may add nodes themselves: iterate over a snapshot of the count.
  const std::size_t count = nodeListeners_.size();
  for (std::size_t i = 0; i < count && i < nodeListeners_.size(); ++i)
    if (nodeListeners_[i].second) nodeListeners_[i].second(id, c);
  return id;
}

EdgeId Roadmap::addEdge(NodeId a, NodeId b) {
  checkNode(a, "addEdge");
  checkNode(b, "addEdge");
  return addEdge(a, b, space_->distance(config(a), config(b)));
}

EdgeId Roadmap::addEdge(NodeId a, NodeId b, double cost) {
  checkNode(a, "addEdge");
  checkNode(b, "addEdge");
  if (a == b) throw std::invalid_argument(fmt::format("roadmap '{}': self loop on node {}", name_, a.value()));
  if (!std::isfinite(cost) || cost < 0.0)
    throw std::invalid_argument(
        fmt::format("roadmap '{}': edge cost {} is not a finite non-negative number", name_, cost));
  if (EdgeId existing = findEdge(a, b); existing.valid()) return existing;
  const EdgeId e(static_cast<std::int32_t>(edges_.size()));
  edges_.push_back({a, b, cost});
  adjacency_[a.index()].push_back({b, e});
  adjacency_[b.index()].push_back({a, e});

  NodeId ra = findRoot(a), rb = findRoot(b);
  if (ra == rb) return e;
  const ComponentId ca = rootComponent_[ra.index()], cb = rootComponent_[rb.index()];
  if (rank_[ra.index()] < rank_[rb.index()]) std::swap(ra, rb);
  parent_[rb.index()] = ra;
  if (rank_[ra.index()] == rank_[rb.index()]) ++rank_[ra.index()];

  const ComponentId merged(static_cast<std::int32_t>(components_.size()));
  ComponentInfo info;
  info.root = ra;
  {
    // Move the larger member list, append the smaller one.
    std::vector<NodeId>& ma = components_[ca.index()].members;
    std::vector<NodeId>& mb = components_[cb.index()].members;
    std::vector<NodeId>& big = ma.size() >= mb.size() ? ma : mb;
    std::vector<NodeId>& small = ma.size() >= mb.size() ? mb : ma;
    info.members = std::move(big);
    info.members.insert(info.members.end(), small.begin(), small.end());
    std::vector<NodeId>().swap(small);
  }
  components_[ca.index()].root = NodeId::invalid();
  components_[cb.index()].root = NodeId::invalid();
  components_.push_back(std::move(info));
  rootComponent_[ra.index()] = merged;
  --aliveComponents_;
  ++mergeCount_;
  const std::size_t count = mergeListeners_.size();
  for (std::size_t i = 0; i < count && i < mergeListeners_.size(); ++i)
    if (mergeListeners_[i].second) mergeListeners_[i].second(ca, cb, merged);
  return e;
}

EdgeId Roadmap::findEdge(NodeId a, NodeId b) const {
  checkNode(a, "findEdge");
  checkNode(b, "findEdge");
  const auto& la = adjacency_[a.index()];
  const auto& lb = adjacency_[b.index()];
  const bool scanA = la.size() <= lb.size();
  const NodeId target = scanA ? b : a;
  for (const Neighbor& nb : scanA ? la : lb)
    if (nb.node == target) return nb.edge;
  return EdgeId::invalid();
}

NodeId Roadmap::findRoot(NodeId n) const {
  NodeId root = n;
  while (parent_[root.index()] != root) root = parent_[root.index()];
  // Path compression.
  while (parent_[n.index()] != root) {
    NodeId next = parent_[n.index()];
    parent_[n.index()] = root;
    n = next;
  }
  return root;
}

ComponentId Roadmap::componentOf(NodeId n) const {
  checkNode(n, "componentOf");
  return rootComponent_[findRoot(n).index()];
}

bool Roadmap::isComponentAlive(ComponentId c) const {
  return c.valid() && c.index() < components_.size() && components_[c.index()].root.valid();
}

std::vector<ComponentId> Roadmap::components() const {
  std::vector<ComponentId> out;
  out.reserve(aliveComponents_);
  for (std::size_t i = 0; i < components_.size(); ++i)
    if (components_[i].root.valid()) out.emplace_back(static_cast<std::int32_t>(i));
  return out;
}

std::span<const NodeId> Roadmap::componentNodes(ComponentId c) const {
  if (!isComponentAlive(c))
    throw std::out_of_range(fmt::format("roadmap '{}': component {} does not exist (any more)", name_, c.value()));
  return components_[c.index()].members;
}

ListenerId Roadmap::addMergeListener(MergeListener listener) {
  const ListenerId id(nextListener_++);
  mergeListeners_.emplace_back(id, std::move(listener));
  return id;
}

ListenerId Roadmap::addNodeListener(NodeListener listener) {
  const ListenerId id(nextListener_++);
  nodeListeners_.emplace_back(id, std::move(listener));
  return id;
}

void Roadmap::removeListener(ListenerId id) {
  // Emptied, not erased: removal from inside a callback must not shift the list being walked.
  for (auto& [lid, fn] : mergeListeners_)
    if (lid == id) fn = nullptr;
  for (auto& [lid, fn] : nodeListeners_)
    if (lid == id) fn = nullptr;
}

LabelId Roadmap::label(std::string_view name) {
  if (LabelId l = findLabel(name); l.valid()) return l;
  const LabelId l(static_cast<std::int32_t>(labelNames_.size()));
  labelNames_.emplace_back(name);
  labelIds_.emplace(std::string(name), l);
  labelNodes_.emplace_back();
  return l;
}

LabelId Roadmap::findLabel(std::string_view name) const {
  auto it = labelIds_.find(std::string(name));
  return it == labelIds_.end() ? LabelId::invalid() : it->second;
}

const std::string& Roadmap::labelName(LabelId l) const {
  if (!l.valid() || l.index() >= labelNames_.size())
    throw std::out_of_range(fmt::format("roadmap '{}': no label {}", name_, l.value()));
  return labelNames_[l.index()];
}

void Roadmap::addLabel(NodeId n, LabelId l) {
  checkNode(n, "addLabel");
  labelName(l);  // checks the id
  auto& labels = nodes_[n.index()].labels;
  if (std::find(labels.begin(), labels.end(), l) != labels.end()) return;
  labels.push_back(l);
  labelNodes_[l.index()].push_back(n);
}

bool Roadmap::hasLabel(NodeId n, LabelId l) const {
  const auto& labels = node(n).labels;
  return std::find(labels.begin(), labels.end(), l) != labels.end();
}

std::span<const NodeId> Roadmap::nodesWithLabel(LabelId l) const {
  labelName(l);
  return labelNodes_[l.index()];
}

std::vector<Roadmap::NearNode> Roadmap::nearestNodes(const Config& q, std::size_t k) const {
  std::vector<NearNode> out;
  for (const auto& h : index_->nearestK(q, k)) out.push_back({NodeId(h.item), h.distance});
  return out;
}

std::vector<Roadmap::NearNode> Roadmap::nodesWithin(const Config& q, double radius) const {
  std::vector<NearNode> out;
  for (const auto& h : index_->withinRadius(q, radius)) out.push_back({NodeId(h.item), h.distance});
  return out;
}

std::vector<Roadmap::NearNode> Roadmap::nearestInComponent(const Config& q, ComponentId c, std::size_t count) const {
  std::vector<NearNode> all;
  for (NodeId n : componentNodes(c)) all.push_back({n, space_->distance(q, nodes_[n.index()].config)});
  auto less = [](const NearNode& a, const NearNode& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.node < b.node;
  };
  if (all.size() > count) {
    std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(count), all.end(), less);
    all.resize(count);
  } else {
    std::sort(all.begin(), all.end(), less);
  }
  return all;
}

}  // namespace asymov::motion
