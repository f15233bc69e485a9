// Lazy greedy best-first search with preferred operators (see search.hpp).
#include <stdexcept>

#include "task/search.hpp"
#include "task/search_internal.hpp"
#include "task/successor_generator.hpp"

namespace asymov::task {

namespace {

using detail::SearchNode;

struct Pending {
  StateId parent;
  OperatorId op;
};

class LazyGreedySearch final : public SearchEngine {
 public:
  LazyGreedySearch(const Task& task, Heuristic& heuristic, const LazySearchOptions& options)
      : SearchEngine(task),
        heuristic_(heuristic),
        options_(options),
        registry_(task),
        generator_(task),
        open_(options.usePreferred, options.boost) {
    if (options.usePreferred && !heuristic.providesPreferredOperators())
      throw std::invalid_argument("lazy search: the " + heuristic.name() +
                                  " heuristic provides no preferred operators");
  }

  std::string name() const override { return "lazy-gbfs"; }
  std::size_t registeredStates() const override { return registry_.size(); }

 protected:
  // Expands the current state if it is new, then fetches the next one from the open list.
  void doStep() override {
    if (!current_.valid()) current_ = registry_.initialState();
    SearchNode& node = nodes_[current_];
    if (node.status == SearchNode::kNew) {
      ++stats_.evaluated;
      const StateView state = registry_.lookup(current_);
      const Cost h = options_.usePreferred ? heuristic_.evaluate(state, preferred_) : heuristic_.evaluate(state);
      if (h == kInfiniteCost) {
        node.status = SearchNode::kDeadEnd;
        ++stats_.deadEnds;
        if (!heuristic_.deadEndsAreReliable()) prunedUnreliably_ = true;
        if (!currentParent_.valid()) {
          if (heuristic_.deadEndsAreReliable())
            finishUnsolvable(detail::deadEndMessage(heuristic_));
          else
            finishFailed("the initial state was pruned by the " + heuristic_.name() + " heuristic");
          return;
        }
      } else {
        node = {currentG_, h, currentParent_, currentOp_, SearchNode::kClosed};
        if (registry_.isGoal(state)) {
          finishSolved(detail::tracePlan(nodes_, current_));
          return;
        }
        if (h < bestH_) {
          bestH_ = h;
          open_.boost();
        }
        applicable_.clear();
        generator_.applicableOperators(state, applicable_);
        for (OperatorId op : applicable_) {
          const bool preferred = options_.usePreferred && detail::containsSorted(preferred_, op);
          open_.push(static_cast<double>(h), 0, Pending{current_, op}, preferred);
        }
        ++stats_.expanded;
      }
    }
    if (open_.empty()) {
      if (prunedUnreliably_)
        finishFailed("search space exhausted, but states were pruned by the " + heuristic_.name() +
                     " heuristic, whose dead ends are not reliable");
      else
        finishUnsolvable("search space exhausted");
      return;
    }
    const Pending next = open_.pop();
    currentParent_ = next.parent;
    currentOp_ = next.op;
    currentG_ = nodes_[next.parent].g + adjustedCost(task_, next.op, options_.costType);
    current_ = registry_.successor(next.parent, next.op).first;
    ++stats_.generated;
  }

 private:
  Heuristic& heuristic_;
  LazySearchOptions options_;
  StateRegistry registry_;
  SuccessorGenerator generator_;
  PerStateInfo<SearchNode> nodes_;
  detail::AlternationOpenList<Pending> open_;
  std::vector<OperatorId> applicable_, preferred_;
  StateId current_, currentParent_;
  OperatorId currentOp_;
  Cost currentG_ = 0;
  Cost bestH_ = kInfiniteCost;
  bool prunedUnreliably_ = false;
};

}  // namespace

std::unique_ptr<SearchEngine> makeLazyGreedySearch(const Task& task, Heuristic& heuristic,
                                                   const LazySearchOptions& options) {
  return std::make_unique<LazyGreedySearch>(task, heuristic, options);
}

}  // namespace asymov::task
