// Enforced hill-climbing with helpful actions (see search.hpp).
#include <stdexcept>

#include "task/search.hpp"
#include "task/search_internal.hpp"
#include "task/successor_generator.hpp"

namespace asymov::task {

namespace {

struct Pending {
  StateId parent;
  OperatorId op;
};

// Per-state data; parent pointers are only meaningful within the phase that set them.
struct PhaseNode {
  std::uint32_t phase = 0;
  Cost g = 0;  // from the phase's start state
  StateId parent;
  OperatorId op;
};

constexpr Cost kUnknown = -1;

class EnforcedHillClimbing final : public SearchEngine {
 public:
  EnforcedHillClimbing(const Task& task, Heuristic& heuristic, const EnforcedHillClimbingOptions& options)
      : SearchEngine(task),
        heuristic_(heuristic),
        options_(options),
        registry_(task),
        generator_(task),
        hCache_(kUnknown) {
    if (options.usePreferred && !heuristic.providesPreferredOperators())
      throw std::invalid_argument("enforced hill-climbing: the " + heuristic.name() +
                                  " heuristic provides no preferred operators");
  }

  std::string name() const override { return "ehc"; }
  std::size_t registeredStates() const override {
    return registry_.size() + (fallback_ ? fallback_->registeredStates() : 0);
  }

 protected:
  void doStep() override {
    if (fallback_) {
      stepFallback();
      return;
    }
    if (!current_.valid()) {
      initialize();
      return;
    }
    if (open_.empty()) {
      phaseExhausted();
      return;
    }
    const Pending next = open_.pop();
    const auto [succ, isNew] = registry_.successor(next.parent, next.op);
    ++stats_.generated;
    const Cost g = phaseNodes_[next.parent].g + adjustedCost(task_, next.op, options_.costType);
    PhaseNode& pn = phaseNodes_[succ];
    if (pn.phase == phase_) return;
    pn = {phase_, g, next.parent, next.op};
    const bool needPreferred = preferredOnly_;
    const Cost h = evaluate(succ, needPreferred);
    if (h == kInfiniteCost) return;
    if (registry_.isGoal(succ)) {
      appendPathTo(succ);
      finishSolved(std::move(plan_));
      return;
    }
    if (h < currentH_) {
      appendPathTo(succ);
      current_ = succ;
      currentH_ = h;
      startPhase(options_.usePreferred);
      return;
    }
    expand(succ, g);
  }

 private:
  Cost evaluate(StateId s, bool withPreferred) {
    Cost& cached = hCache_[s];
    if (cached != kUnknown && !withPreferred) return cached;
    ++stats_.evaluated;
    const StateView state = registry_.lookup(s);
    const bool firstTime = cached == kUnknown;
    cached = withPreferred ? heuristic_.evaluate(state, preferred_) : heuristic_.evaluate(state);
    preferredOf_ = withPreferred ? s : StateId();
    if (cached == kInfiniteCost && firstTime) {
      ++stats_.deadEnds;
      if (!heuristic_.deadEndsAreReliable()) prunedUnreliably_ = true;
    }
    return cached;
  }

  void initialize() {
    initial_ = registry_.initialState();
    const Cost h = evaluate(initial_, options_.usePreferred);
    if (h == kInfiniteCost) {
      current_ = initial_;
      if (heuristic_.deadEndsAreReliable())
        finishUnsolvable(detail::deadEndMessage(heuristic_));
      else
        finishFailed("the initial state was pruned by the " + heuristic_.name() + " heuristic");
      return;
    }
    current_ = initial_;
    currentH_ = h;
    startPhase(options_.usePreferred);
  }

  void startPhase(bool preferredOnly) {
    ++phase_;
    preferredOnly_ = preferredOnly;
    open_.clear();
    phaseNodes_[current_] = {phase_, 0, StateId(), OperatorId()};
    if (registry_.isGoal(current_)) {
      finishSolved(std::move(plan_));
      return;
    }
    expand(current_, 0);
  }

  void expand(StateId s, Cost g) {
    applicable_.clear();
    generator_.applicableOperators(registry_.lookup(s), applicable_);
    if (preferredOnly_ && preferredOf_ != s) evaluate(s, true);
    for (OperatorId op : applicable_) {
      if (preferredOnly_ && !detail::containsSorted(preferred_, op)) continue;
      open_.push(static_cast<double>(g + adjustedCost(task_, op, options_.costType)), 0, Pending{s, op});
    }
    ++stats_.expanded;
  }

  void phaseExhausted() {
    if (preferredOnly_) {
      startPhase(false);  // the helpful actions led nowhere better: retry with every operator
      return;
    }
    if (current_ == initial_ && !prunedUnreliably_) {
      finishUnsolvable("search space exhausted");
      return;
    }
    const std::string why = "enforced hill-climbing found no state with an estimate below " +
                            std::to_string(currentH_) + " reachable from its current state";
    if (!options_.fallback) {
      finishFailed(why);
      return;
    }
    fallbackNote_ = why + "; solved by the greedy best-first fallback";
    baseStats_ = stats_;
    fallback_ = makeEagerSearch(task_, heuristic_,
                                EagerSearchOptions::greedyBestFirst(options_.usePreferred, options_.costType));
  }

  void stepFallback() {
    fallback_->step();
    const SearchStatistics& f = fallback_->statistics();
    stats_.expanded = baseStats_.expanded + f.expanded;
    stats_.evaluated = baseStats_.evaluated + f.evaluated;
    stats_.generated = baseStats_.generated + f.generated;
    stats_.reopened = baseStats_.reopened + f.reopened;
    stats_.deadEnds = baseStats_.deadEnds + f.deadEnds;
    switch (fallback_->status()) {
      case SearchStatus::kSolved: finishSolved(fallback_->plan(), fallbackNote_); break;
      case SearchStatus::kUnsolvable: finishUnsolvable(fallback_->reason()); break;
      case SearchStatus::kFailed: finishFailed(fallback_->reason()); break;
      default: break;
    }
  }

  // Appends the operators from the phase's start state to `s` to the plan.
  void appendPathTo(StateId s) {
    std::vector<OperatorId> path;
    for (StateId x = s; phaseNodes_[x].parent.valid(); x = phaseNodes_[x].parent) path.push_back(phaseNodes_[x].op);
    plan_.insert(plan_.end(), path.rbegin(), path.rend());
  }

  Heuristic& heuristic_;
  EnforcedHillClimbingOptions options_;
  StateRegistry registry_;
  SuccessorGenerator generator_;
  PerStateInfo<PhaseNode> phaseNodes_;
  PerStateInfo<Cost> hCache_;
  detail::HeapOpenList<Pending> open_;
  std::vector<OperatorId> applicable_, preferred_;
  StateId preferredOf_;  // the state `preferred_` belongs to
  StateId initial_, current_;
  Cost currentH_ = kInfiniteCost;
  std::uint32_t phase_ = 0;
  bool preferredOnly_ = false;
  bool prunedUnreliably_ = false;
  std::vector<OperatorId> plan_;
  std::unique_ptr<SearchEngine> fallback_;
  SearchStatistics baseStats_;
  std::string fallbackNote_;
};

}  // namespace

std::unique_ptr<SearchEngine> makeEnforcedHillClimbing(const Task& task, Heuristic& heuristic,
                                                       const EnforcedHillClimbingOptions& options) {
  return std::make_unique<EnforcedHillClimbing>(task, heuristic, options);
}

}  // namespace asymov::task
