#include "hybrid/options.hpp"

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

std::optional<HeuristicMode> heuristicModeFromName(const std::string& name) {
  for (auto m : {HeuristicMode::kHybrid, HeuristicMode::kSymbolic, HeuristicMode::kNone})
    if (name == toString(m)) return m;
  return std::nullopt;
}

std::optional<Strategy> strategyFromName(const std::string& name) {
  for (auto s : {Strategy::kPlan, Strategy::kUniform, Strategy::kAuto})
    if (name == toString(s)) return s;
  return std::nullopt;
}

}  // namespace asymov::hybrid
