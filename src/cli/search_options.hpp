#pragma once
// Command-line options shared by the subcommands that run the classical planner.
#include <string>

#include "task/pipeline.hpp"

namespace CLI {
class App;
}

namespace asymov::cli {

struct SearchOptions {
  std::string search = "lazy-gbfs";
  std::string heuristic = "ff";
  std::string costType = "auto";
  double weight = 5.0;
  bool noPreferred = false;
  double timeLimit = 0;                   // 0 = none
  unsigned long long expansionLimit = 0;  // 0 = none
};

void addSearchOptions(CLI::App& cmd, SearchOptions& options);

// Checks the names and builds the pipeline options; throws CLI::ValidationError on bad values.
task::PipelineOptions toPipelineOptions(const SearchOptions& options);

}  // namespace asymov::cli
