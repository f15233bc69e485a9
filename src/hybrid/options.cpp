#include "hybrid/options.hpp"

#include "hybrid/registry.hpp"

namespace asymov::hybrid {

const char* toString(HeuristicMode mode) {
  switch (mode) {
    case HeuristicMode::kHybrid: return "hybrid";
    case HeuristicMode::kSymbolic: return "symbolic";
    case HeuristicMode::kNone: return "none";
  }
  return "?";
}

const char* toString(Strategy strategy) {
  switch (strategy) {
    case Strategy::kPlan: return "plan";
    case Strategy::kUniform: return "uniform";
    case Strategy::kAuto: return "auto";
  }
  return "?";
}

// The registries (hybrid/registry.hpp) hold the one list of each.
std::optional<HeuristicMode> heuristicModeFromName(const std::string& name) {
  const auto* entry = heuristicModeRegistry().find(name);
  return entry ? std::optional(entry->value) : std::nullopt;
}

std::optional<Strategy> strategyFromName(const std::string& name) {
  const auto* entry = strategyRegistry().find(name);
  return entry ? std::optional(entry->value) : std::nullopt;
}

}  // namespace asymov::hybrid
