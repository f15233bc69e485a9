#pragma once
// Finds the operators applicable in a state without looping over every operator.
//
// The operators are arranged in a trie over their (sorted, deduplicated) precondition facts: a
// node lists the operators whose preconditions end there and edges labelled with one or more
// facts (chains without branching are merged into one edge). A query walks only the edges
// whose facts all hold in the state, so its cost grows with the applicable part of the trie,
// not with the number of operators. Facts are ordered by decreasing frequency among the
// preconditions, which makes the top of the trie narrow.
#include <cstdint>
#include <vector>

#include "task/state_registry.hpp"
#include "task/task.hpp"

namespace asymov::task {

class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const Task& task);

  // Appends the operators applicable in `state` to `out`, in increasing id order.
  void applicableOperators(StateView state, std::vector<OperatorId>& out) const;
  std::vector<OperatorId> applicableOperators(StateView state) const;

  std::size_t numNodes() const { return nodes_.size(); }
  std::size_t numEdges() const { return edges_.size(); }

 private:
  struct Node {
    std::uint32_t opBegin = 0, opCount = 0;
    std::uint32_t edgeBegin = 0, edgeCount = 0;
  };
  struct Edge {
    std::uint32_t factBegin = 0, factCount = 0;
    std::uint32_t child = 0;
  };
  std::uint32_t buildNode(const std::vector<std::vector<std::uint32_t>>& pres, std::vector<std::uint32_t>& order,
                          std::size_t begin, std::size_t end, std::size_t depth);
  void visit(std::uint32_t node, const std::uint64_t* words, std::vector<OperatorId>& out) const;

  std::vector<Node> nodes_;
  std::vector<Edge> edges_;
  std::vector<std::uint32_t> edgeFacts_;
  std::vector<OperatorId> ops_;
};

}  // namespace asymov::task
