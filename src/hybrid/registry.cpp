#include "hybrid/registry.hpp"

namespace asymov::hybrid {

const Registry<HeuristicMode>& heuristicModeRegistry() {
  static const Registry<HeuristicMode> registry = [] {
    Registry<HeuristicMode> r("heuristic");
    r.add(toString(HeuristicMode::kHybrid), "relaxed plan + roadmap connectivity", HeuristicMode::kHybrid);
    r.add(toString(HeuristicMode::kSymbolic), "relaxed plan", HeuristicMode::kSymbolic);
    r.add(toString(HeuristicMode::kNone), "no heuristic", HeuristicMode::kNone);
    return r;
  }();
  return registry;
}

const Registry<Strategy>& strategyRegistry() {
  static const Registry<Strategy> registry = [] {
    Registry<Strategy> r("learning strategy");
    r.add(toString(Strategy::kPlan), "grow the roadmaps of the relaxed plan's geometric steps", Strategy::kPlan);
    r.add(toString(Strategy::kUniform), "grow the roadmaps of every applicable geometric action", Strategy::kUniform);
    r.add(toString(Strategy::kAuto), "plan, and uniform for a while after learning that led nowhere", Strategy::kAuto);
    return r;
  }();
  return registry;
}

}  // namespace asymov::hybrid
