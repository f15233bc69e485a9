#pragma once
// The whole classical planning pipeline in one call: parse, ground, search, format the plan.
// `asymov plan` and `asymov bench-pddl` are thin shells over it.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "task/search.hpp"

namespace asymov::task {

struct PipelineOptions {
  SearchConfig search;                                         // default: lazy GBFS, h_FF, preferred ops
  double timeLimit = std::numeric_limits<double>::infinity();  // seconds, for the search
  std::uint64_t expansionLimit = std::numeric_limits<std::uint64_t>::max();
};

enum class PipelineStatus { kSolved, kUnsolvable, kLimitReached };

struct PipelineResult {
  PipelineStatus status = PipelineStatus::kLimitReached;
  std::string reason;    // why unsolvable or which limit, for the user
  std::string planText;  // IPC format, with the "; cost = ..." line
  std::vector<OperatorId> plan;
  Cost cost = 0;
  bool generalCost = false;
  // Sizes and statistics.
  int facts = 0;
  int operators = 0;
  std::int64_t reachableAtoms = 0;
  std::uint64_t expanded = 0, evaluated = 0, generated = 0;
  double parseSeconds = 0, groundSeconds = 0, searchSeconds = 0;
  std::size_t peakRssBytes = 0;
  double totalSeconds() const { return parseSeconds + groundSeconds + searchSeconds; }
};

// Throws InputError for problems in the files; everything else is reported in the result.
PipelineResult runPipeline(const std::string& domainPath, const std::string& problemPath,
                           const PipelineOptions& options);

}  // namespace asymov::task
