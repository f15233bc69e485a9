#include "task/successor_generator.hpp"

#include <algorithm>
#include <numeric>

namespace asymov::task {

SuccessorGenerator::SuccessorGenerator(const Task& task) {
  const int numOps = task.numOperators();
  // Rank facts by decreasing frequency among preconditions (ties by id).
  std::vector<std::uint32_t> frequency(static_cast<std::size_t>(task.numFacts()), 0);
  for (int o = 0; o < numOps; ++o)
    for (FactId f : task.preconditions(OperatorId(o))) ++frequency[f.index()];
  std::vector<std::uint32_t> byRank(frequency.size());
  std::iota(byRank.begin(), byRank.end(), 0u);
  std::stable_sort(byRank.begin(), byRank.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return frequency[a] > frequency[b]; });
  std::vector<std::uint32_t> rank(frequency.size());
  for (std::size_t r = 0; r < byRank.size(); ++r) rank[byRank[r]] = static_cast<std::uint32_t>(r);

  // Preconditions as sorted rank lists; the trie is built over ranks, edges store facts.
  std::vector<std::vector<std::uint32_t>> pres(static_cast<std::size_t>(numOps));
  for (int o = 0; o < numOps; ++o) {
    auto& p = pres[static_cast<std::size_t>(o)];
    for (FactId f : task.preconditions(OperatorId(o))) p.push_back(rank[f.index()]);
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
  }
  std::vector<std::uint32_t> order(static_cast<std::size_t>(numOps));
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return pres[a] < pres[b]; });
  buildNode(pres, order, 0, order.size(), 0);
  for (std::uint32_t& f : edgeFacts_) f = byRank[f];
}

// Builds the node for order[begin, end), whose operators share their first `depth` preconditions.
// Node 0 is the root because it is allocated before its children.
std::uint32_t SuccessorGenerator::buildNode(const std::vector<std::vector<std::uint32_t>>& pres,
                                            std::vector<std::uint32_t>& order, std::size_t begin, std::size_t end,
                                            std::size_t depth) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Node node;
  node.opBegin = static_cast<std::uint32_t>(ops_.size());
  std::size_t i = begin;
  while (i < end && pres[order[i]].size() == depth) ops_.emplace_back(static_cast<OperatorId::rep>(order[i++]));
  node.opCount = static_cast<std::uint32_t>(ops_.size()) - node.opBegin;

  std::vector<Edge> edges;
  while (i < end) {
    const std::uint32_t first = pres[order[i]][depth];
    std::size_t j = i;
    while (j < end && pres[order[j]][depth] == first) ++j;
    // Extend the edge while no operator ends and all share the next precondition.
    Edge edge;
    edge.factBegin = static_cast<std::uint32_t>(edgeFacts_.size());
    edgeFacts_.push_back(first);
    std::size_t d = depth + 1;
    while (pres[order[i]].size() > d && pres[order[i]][d] == pres[order[j - 1]][d]) {
      edgeFacts_.push_back(pres[order[i]][d]);
      ++d;
    }
    edge.factCount = static_cast<std::uint32_t>(edgeFacts_.size()) - edge.factBegin;
    edge.child = buildNode(pres, order, i, j, d);
    edges.push_back(edge);
    i = j;
  }
  node.edgeBegin = static_cast<std::uint32_t>(edges_.size());
  node.edgeCount = static_cast<std::uint32_t>(edges.size());
  edges_.insert(edges_.end(), edges.begin(), edges.end());
  nodes_[index] = node;
  return index;
}

void SuccessorGenerator::visit(std::uint32_t nodeIndex, const std::uint64_t* words,
                               std::vector<OperatorId>& out) const {
  const Node& node = nodes_[nodeIndex];
  out.insert(out.end(), ops_.begin() + node.opBegin, ops_.begin() + node.opBegin + node.opCount);
  for (std::uint32_t e = node.edgeBegin; e < node.edgeBegin + node.edgeCount; ++e) {
    const Edge& edge = edges_[e];
    bool holds = true;
    for (std::uint32_t k = edge.factBegin; k < edge.factBegin + edge.factCount; ++k) {
      const std::uint32_t f = edgeFacts_[k];
      if (!((words[f >> 6] >> (f & 63)) & 1u)) {
        holds = false;
        break;
      }
    }
    if (holds) visit(edge.child, words, out);
  }
}

void SuccessorGenerator::applicableOperators(StateView state, std::vector<OperatorId>& out) const {
  const std::size_t first = out.size();
  if (!nodes_.empty()) visit(0, state.words().data(), out);
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

std::vector<OperatorId> SuccessorGenerator::applicableOperators(StateView state) const {
  std::vector<OperatorId> out;
  applicableOperators(state, out);
  return out;
}

}  // namespace asymov::task
