// Eager best-first search: greedy, weighted A* and A* (see search.hpp).
#include <cmath>
#include <stdexcept>

#include "task/search.hpp"
#include "task/search_internal.hpp"
#include "task/successor_generator.hpp"

namespace asymov::task {

EagerSearchOptions EagerSearchOptions::greedyBestFirst(bool usePreferred, CostType costType) {
  EagerSearchOptions o;
  o.greedy = true;
  o.reopenClosed = false;
  o.usePreferred = usePreferred;
  o.costType = costType;
  return o;
}

EagerSearchOptions EagerSearchOptions::weightedAStar(double weight, CostType costType) {
  EagerSearchOptions o;
  o.weight = weight;
  o.costType = costType;
  return o;
}

EagerSearchOptions EagerSearchOptions::aStar(CostType costType) { return weightedAStar(1.0, costType); }

namespace {

using detail::SearchNode;

class EagerSearch final : public SearchEngine {
 public:
  EagerSearch(const Task& task, Heuristic& heuristic, const EagerSearchOptions& options)
      : SearchEngine(task),
        heuristic_(heuristic),
        options_(options),
        registry_(task),
        generator_(task),
        open_(options.usePreferred, options.boost) {
    if (!options.greedy && (!std::isfinite(options.weight) || options.weight < 1.0))
      throw std::invalid_argument("eager search: weight must be a finite number >= 1");
    if (options.usePreferred && !heuristic.providesPreferredOperators())
      throw std::invalid_argument("eager search: the " + heuristic.name() +
                                  " heuristic provides no preferred operators");
  }

  std::string name() const override {
    if (options_.greedy) return "eager-gbfs";
    return options_.weight == 1.0 ? "astar" : "wastar";
  }
  std::size_t registeredStates() const override { return registry_.size(); }

 protected:
  void doStep() override {
    if (!initialized_) {
      initialize();
      return;
    }
    StateId s;
    for (;;) {
      if (open_.empty()) {
        if (prunedUnreliably_)
          finishFailed("search space exhausted, but states were pruned by the " + heuristic_.name() +
                       " heuristic, whose dead ends are not reliable");
        else
          finishUnsolvable("search space exhausted");
        return;
      }
      s = open_.pop();
      if (nodes_[s].status != SearchNode::kClosed) break;
    }
    SearchNode& node = nodes_[s];
    node.status = SearchNode::kClosed;
    const Cost g = node.g;
    if (registry_.isGoal(s)) {
      finishSolved(detail::tracePlan(nodes_, s));
      return;
    }
    ++stats_.expanded;
    const StateView state = registry_.lookup(s);
    applicable_.clear();
    generator_.applicableOperators(state, applicable_);
    if (options_.usePreferred) {
      ++stats_.evaluated;  // again, for its preferred operators
      heuristic_.evaluate(state, preferred_);
    }
    for (OperatorId op : applicable_) {
      const auto [succ, isNew] = registry_.successor(s, op);
      ++stats_.generated;
      const Cost newG = g + adjustedCost(task_, op, options_.costType);
      const bool preferred = options_.usePreferred && detail::containsSorted(preferred_, op);
      SearchNode& sn = nodes_[succ];
      if (isNew) {
        const Cost h = evaluate(registry_.lookup(succ));
        if (h == kInfiniteCost) {
          sn.status = SearchNode::kDeadEnd;
          continue;
        }
        sn = {newG, h, s, op, SearchNode::kOpen};
        open_.push(key(newG, h), h, succ, preferred);
        if (h < bestH_) {
          bestH_ = h;
          open_.boost();
        }
      } else if (sn.status != SearchNode::kDeadEnd && newG < sn.g) {
        if (options_.reopenClosed) {
          if (sn.status == SearchNode::kClosed) ++stats_.reopened;
          sn.g = newG;
          sn.parent = s;
          sn.op = op;
          sn.status = SearchNode::kOpen;
          open_.push(key(newG, sn.h), sn.h, succ, preferred);
        } else if (sn.status == SearchNode::kOpen) {
          sn.g = newG;
          sn.parent = s;
          sn.op = op;
        }
      }
    }
  }

 private:
  double key(Cost g, Cost h) const {
    if (options_.greedy) return static_cast<double>(h);
    if (options_.weight == 1.0) return static_cast<double>(g + h);
    return static_cast<double>(g) + options_.weight * static_cast<double>(h);
  }

  Cost evaluate(StateView state) {
    ++stats_.evaluated;
    const Cost h = heuristic_.evaluate(state);
    if (h == kInfiniteCost) {
      ++stats_.deadEnds;
      if (!heuristic_.deadEndsAreReliable()) prunedUnreliably_ = true;
    }
    return h;
  }

  void initialize() {
    initialized_ = true;
    const StateId s0 = registry_.initialState();
    const Cost h = evaluate(registry_.lookup(s0));
    if (h == kInfiniteCost) {
      nodes_[s0].status = SearchNode::kDeadEnd;
      if (heuristic_.deadEndsAreReliable())
        finishUnsolvable(detail::deadEndMessage(heuristic_));
      else
        finishFailed("the initial state was pruned by the " + heuristic_.name() + " heuristic");
      return;
    }
    nodes_[s0] = {0, h, StateId(), OperatorId(), SearchNode::kOpen};
    bestH_ = h;
    open_.push(key(0, h), h, s0, false);
  }

  Heuristic& heuristic_;
  EagerSearchOptions options_;
  StateRegistry registry_;
  SuccessorGenerator generator_;
  PerStateInfo<SearchNode> nodes_;
  detail::AlternationOpenList<StateId> open_;
  std::vector<OperatorId> applicable_, preferred_;
  Cost bestH_ = kInfiniteCost;
  bool initialized_ = false;
  bool prunedUnreliably_ = false;
};

}  // namespace

std::unique_ptr<SearchEngine> makeEagerSearch(const Task& task, Heuristic& heuristic,
                                              const EagerSearchOptions& options) {
  return std::make_unique<EagerSearch>(task, heuristic, options);
}

}  // namespace asymov::task
