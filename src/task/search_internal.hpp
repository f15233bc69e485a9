#pragma once
// Internal helpers shared by the search implementations (not part of the public API): open
// lists with deterministic first-in first-out tie-breaking, and plan tracing.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <vector>

#include "task/search.hpp"
#include "task/state_registry.hpp"

namespace asymov::task::detail {

// Min-priority queue on (key, tie, insertion order).
template <typename Entry>
class HeapOpenList {
 public:
  void push(double key, Cost tie, Entry entry) {
    items_.push_back({key, tie, counter_++, entry});
    std::push_heap(items_.begin(), items_.end(), Later{});
  }
  Entry pop() {
    std::pop_heap(items_.begin(), items_.end(), Later{});
    Entry e = items_.back().entry;
    items_.pop_back();
    return e;
  }
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  void clear() { items_.clear(); }

 private:
  struct Item {
    double key;
    Cost tie;
    std::uint64_t order;
    Entry entry;
  };
  struct Later {
    bool operator()(const Item& a, const Item& b) const {
      if (a.key != b.key) return a.key > b.key;
      if (a.tie != b.tie) return a.tie > b.tie;
      return a.order > b.order;
    }
  };
  std::vector<Item> items_;
  std::uint64_t counter_ = 0;
};

// A regular list and, when enabled, a list of entries reached by preferred operators; pops
// alternate by priority counters (Fast Downward's alternation open list), and boost() lowers
// the preferred list's counter so that it is used for the next `amount` pops.
template <typename Entry>
class AlternationOpenList {
 public:
  explicit AlternationOpenList(bool withPreferred, int boostAmount)
      : withPreferred_(withPreferred), boostAmount_(boostAmount) {}

  void push(double key, Cost tie, Entry entry, bool preferred) {
    lists_[0].push(key, tie, entry);
    if (withPreferred_ && preferred) lists_[1].push(key, tie, entry);
  }
  Entry pop() {
    int best = -1;
    for (int i = 0; i < 2; ++i)
      if (!lists_[i].empty() && (best < 0 || priority_[i] < priority_[best])) best = i;
    ++priority_[best];
    return lists_[best].pop();
  }
  bool empty() const { return lists_[0].empty() && lists_[1].empty(); }
  void boost() {
    if (withPreferred_) priority_[1] -= boostAmount_;
  }

 private:
  bool withPreferred_;
  int boostAmount_;
  HeapOpenList<Entry> lists_[2];
  std::int64_t priority_[2] = {0, 0};
};

// Per-state search data.
struct SearchNode {
  enum Status : std::uint8_t { kNew, kOpen, kClosed, kDeadEnd };
  Cost g = 0;
  Cost h = 0;
  StateId parent;
  OperatorId op;
  Status status = kNew;
};

// Follows parent pointers from `goal` back to a state without parent.
inline std::vector<OperatorId> tracePlan(const PerStateInfo<SearchNode>& nodes, StateId goal) {
  std::vector<OperatorId> plan;
  for (StateId s = goal; nodes.get(s).parent.valid(); s = nodes.get(s).parent) plan.push_back(nodes.get(s).op);
  std::reverse(plan.begin(), plan.end());
  return plan;
}

// True when sorted `ops` contains `op`.
inline bool containsSorted(const std::vector<OperatorId>& ops, OperatorId op) {
  return std::binary_search(ops.begin(), ops.end(), op);
}

inline std::string deadEndMessage(const Heuristic& h) {
  return "the initial state is a dead end (" + h.name() +
         " heuristic is infinite: the goal is "
         "unreachable even ignoring deletes)";
}

}  // namespace asymov::task::detail
