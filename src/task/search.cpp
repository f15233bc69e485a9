#include "task/search.hpp"

#include "task/plan.hpp"

namespace asymov::task {

std::string_view toString(SearchStatus status) {
  switch (status) {
    case SearchStatus::kInProgress: return "in progress";
    case SearchStatus::kSolved: return "solved";
    case SearchStatus::kUnsolvable: return "unsolvable";
    case SearchStatus::kFailed: return "failed";
    case SearchStatus::kLimitReached: return "limit reached";
  }
  return "?";
}

SearchStatus SearchEngine::step() {
  if (status_ == SearchStatus::kInProgress) doStep();
  return status_;
}

SearchResult SearchEngine::run(const StopCondition& stop) {
  while (status_ == SearchStatus::kInProgress) {
    if (stop(stats_.expanded)) {
      SearchResult r = result();
      r.status = SearchStatus::kLimitReached;
      r.reason = stop.reason();
      return r;
    }
    doStep();
  }
  return result();
}

SearchResult SearchEngine::result() const {
  SearchResult r;
  r.status = status_;
  r.reason = reason_;
  r.plan = plan_;
  r.cost = planCost_;
  r.statistics = stats_;
  r.registeredStates = registeredStates();
  return r;
}

void SearchEngine::finishSolved(std::vector<OperatorId> plan, std::string note) {
  status_ = SearchStatus::kSolved;
  planCost_ = task::planCost(task_, plan);
  plan_ = std::move(plan);
  reason_ = std::move(note);
}

void SearchEngine::finishUnsolvable(std::string reason) {
  status_ = SearchStatus::kUnsolvable;
  reason_ = std::move(reason);
}

void SearchEngine::finishFailed(std::string reason) {
  status_ = SearchStatus::kFailed;
  reason_ = std::move(reason);
}

}  // namespace asymov::task
