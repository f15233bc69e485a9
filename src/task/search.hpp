#pragma once
// Forward state-space searches over a grounded Task.
//
// Every search advances by step() (one expansion, or the evaluation of the initial state), so
// that another loop can interleave with it; run(stop) loops until the search ends or the
// StopCondition fires (polled before each step with the number of expansions so far). A search
// borrows the Task and the Heuristic: both must outlive it.
//
//   - eager best-first search (makeEagerSearch): greedy (key h), weighted A* (key g + W*h, ties
//     by smaller h) or A* (W = 1, goal test when a state is expanded, closed states reopened
//     when a cheaper path is found, so an admissible heuristic such as h_max gives optimal
//     plans);
//   - lazy greedy best-first search with preferred operators (makeLazyGreedySearch): successors
//     are evaluated when removed from the open list, with the parent's estimate as key; an
//     alternation of a regular and a preferred-only list, the latter boosted by 1000 whenever a
//     new best estimate is found (Fast Downward's lama-first without landmarks, and FF);
//   - enforced hill-climbing (makeEnforcedHillClimbing): from the current state a breadth-first
//     (cheapest-first) search until a state with a strictly smaller estimate, using only
//     helpful actions when asked and all operators once those are exhausted; when even that
//     fails it either falls back to greedy best-first search from the initial state (as FF) or
//     reports failure.
// Ties are broken first-in first-out, and successors are generated in operator id order, so a
// search is deterministic.
//
// States with an infinite estimate are pruned. The search is "unsolvable" when the space is
// exhausted (or the initial state is a dead end) and every pruning was by a heuristic whose
// dead ends are reliable (Heuristic::deadEndsAreReliable).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/stop_condition.hpp"
#include "task/heuristic.hpp"
#include "task/task.hpp"

namespace asymov::task {

enum class SearchStatus {
  kInProgress,
  kSolved,
  kUnsolvable,    // proven: no plan exists
  kFailed,        // an incomplete search gave up (enforced hill-climbing without fallback)
  kLimitReached,  // only in a SearchResult from run(): the StopCondition fired
};
std::string_view toString(SearchStatus status);

struct SearchStatistics {
  std::uint64_t expanded = 0;   // states whose successors were generated
  std::uint64_t evaluated = 0;  // heuristic evaluations (a state evaluated again for its
                                // preferred operators when expanded counts again)
  std::uint64_t generated = 0;  // successor states produced (duplicates included)
  std::uint64_t reopened = 0;   // closed states reopened by a cheaper path
  std::uint64_t deadEnds = 0;   // states pruned for an infinite estimate
};

struct SearchResult {
  SearchStatus status = SearchStatus::kInProgress;
  // Unsolvable / failed: why; limit reached: StopCondition::reason(); solved: a note or "".
  std::string reason;
  std::vector<OperatorId> plan;
  Cost cost = 0;  // of the plan, in the task's own costs
  SearchStatistics statistics;
  std::size_t registeredStates = 0;
};

class SearchEngine {
 public:
  virtual ~SearchEngine() = default;
  SearchEngine(const SearchEngine&) = delete;
  SearchEngine& operator=(const SearchEngine&) = delete;

  virtual std::string name() const = 0;

  // One unit of work; returns the status after it. Once the search has ended, does nothing.
  SearchStatus step();
  // Steps until the search ends or `stop` fires; the search can be continued afterwards.
  SearchResult run(const StopCondition& stop);

  SearchStatus status() const { return status_; }
  const std::string& reason() const { return reason_; }
  const std::vector<OperatorId>& plan() const { return plan_; }
  Cost planCost() const { return planCost_; }
  const SearchStatistics& statistics() const { return stats_; }
  virtual std::size_t registeredStates() const = 0;
  // The current outcome (status kInProgress while running).
  SearchResult result() const;

 protected:
  explicit SearchEngine(const Task& task) : task_(task) {}
  // Called by step() while the status is kInProgress; ends the search through finish*().
  virtual void doStep() = 0;
  void finishSolved(std::vector<OperatorId> plan, std::string note = {});
  void finishUnsolvable(std::string reason);
  void finishFailed(std::string reason);

  const Task& task_;
  SearchStatistics stats_;

 private:
  SearchStatus status_ = SearchStatus::kInProgress;
  std::string reason_;
  std::vector<OperatorId> plan_;
  Cost planCost_ = 0;
};

struct EagerSearchOptions {
  bool greedy = false;                  // key h; otherwise g + weight * h
  double weight = 1.0;                  // >= 1
  bool reopenClosed = true;             // reopen closed states when a cheaper path is found
  bool usePreferred = false;            // alternate with a list of states reached by preferred operators
  int boost = 0;                        // priority boost of the preferred list on progress
  CostType costType = CostType::kUnit;  // for g

  static EagerSearchOptions greedyBestFirst(bool usePreferred, CostType costType);
  static EagerSearchOptions weightedAStar(double weight, CostType costType);
  static EagerSearchOptions aStar(CostType costType);
};
std::unique_ptr<SearchEngine> makeEagerSearch(const Task& task, Heuristic& heuristic,
                                              const EagerSearchOptions& options);

struct LazySearchOptions {
  bool usePreferred = true;
  int boost = 1000;
  CostType costType = CostType::kUnit;  // for g (reported in statistics only: greedy ignores g)
};
std::unique_ptr<SearchEngine> makeLazyGreedySearch(const Task& task, Heuristic& heuristic,
                                                   const LazySearchOptions& options);

struct EnforcedHillClimbingOptions {
  bool usePreferred = true;  // breadth-first over helpful actions first
  bool fallback = true;      // on failure, greedy best-first search from the initial state
  CostType costType = CostType::kUnit;
};
std::unique_ptr<SearchEngine> makeEnforcedHillClimbing(const Task& task, Heuristic& heuristic,
                                                       const EnforcedHillClimbingOptions& options);

// ---------------------------------------------------------------- configuration by name

struct SearchConfig {
  std::string search = "lazy-gbfs";     // a name of searchRegistry() (task/registry.hpp)
  std::string heuristic = "ff";         // a name of heuristicRegistry()
  CostType costType = CostType::kUnit;  // for heuristic and g; plans report the task's costs
  double weight = 5.0;                  // wastar only, >= 1
  // Preferred operators (helpful actions). Unset: on for lazy-gbfs, eager-gbfs and ehc with ff
  // or add, off otherwise. Explicitly on is an error with max, goalcount or astar.
  std::optional<bool> preferred;
  bool ehcFallback = true;  // ehc only
};

// "unit" or "normal"; throws std::invalid_argument otherwise.
CostType parseCostType(std::string_view name);
std::string_view toString(CostType type);

// Throws std::invalid_argument with a message naming the offending field.
void validateSearchConfig(const SearchConfig& config);
// The resolved preferred-operator setting of a valid config.
bool usesPreferredOperators(const SearchConfig& config);
// "lazy-gbfs(ff, unit cost, preferred)".
std::string describe(const SearchConfig& config);

// A search with the heuristic it owns (destroyed after the search).
struct ConfiguredSearch {
  std::unique_ptr<Heuristic> heuristic;
  std::unique_ptr<SearchEngine> engine;
};
ConfiguredSearch createSearch(const Task& task, const SearchConfig& config);
SearchResult runSearch(const Task& task, const SearchConfig& config, const StopCondition& stop);

}  // namespace asymov::task
