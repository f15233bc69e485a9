#pragma once
// The geometric kind of an action (derived from its `on` effects, hybrid/action_kinds.hpp) and
// its one name, shared by the search, the post-processing and the result file.
namespace asymov::hybrid {

enum class ActionKind { kSymbolic, kMotion, kComposition, kDecomposition };

constexpr const char* toString(ActionKind kind) {
  switch (kind) {
    case ActionKind::kSymbolic: return "symbolic";
    case ActionKind::kMotion: return "motion";
    case ActionKind::kComposition: return "composition";
    case ActionKind::kDecomposition: return "decomposition";
  }
  return "?";
}

}  // namespace asymov::hybrid
