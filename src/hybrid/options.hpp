#pragma once
// The options of the hybrid planner (docs/hybrid.md): the heuristic, the learning strategy, the
// search's tunable parameters and the geometric model's (GeometricOptions). The fixed shapes of
// its formulas are in hybrid/tuning.hpp.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "hybrid/geometric_model.hpp"

namespace asymov::hybrid {

enum class HeuristicMode { kHybrid, kSymbolic, kNone };
enum class Strategy { kPlan, kUniform, kAuto };
const char* toString(HeuristicMode mode);
const char* toString(Strategy strategy);
std::optional<HeuristicMode> heuristicModeFromName(const std::string& name);
std::optional<Strategy> strategyFromName(const std::string& name);

struct PlannerOptions {
  std::uint64_t seed = 1;
  double timeLimit = 60.0;      // seconds of search (after set-up), for solve() without a stop condition
  std::uint64_t stepLimit = 0;  // search steps, likewise; 0: none
  HeuristicMode heuristic = HeuristicMode::kHybrid;
  Strategy strategy = Strategy::kAuto;
  // false: static roadmaps (grown first by staticLearning learning actions per learning unit,
  // then no learning during the search), as the paper measured its table.
  bool learning = true;
  std::size_t staticLearning = 10;
  double lastStateProbability = 0.85;      // select the last state reached
  double temperature = 0.5;                // of the softmin over cost + heuristic
  double randomFloor = 0.05;               // every option keeps at least this share / options
  double costScale = 10.0;                 // a motion costs 1 + length / costScale
  std::size_t adaptationAlternatives = 6;  // nodes tried when re-instantiating a position
  // Validation and adaptation (§5.4): a motion or a place blocked by another robot or object
  // re-instantiates that robot's or object's position and tries again. Off: blocked stays
  // blocked (progressive instantiation of the acting robot's own node still happens).
  bool adaptBlockers = true;
  double revisitPenalty = 3.0;  // added to an action that leads to a known state
  // Leaves out actions that cannot reach anything new: a robot's motion right after its own
  // motion (the parent's direct one reaches the same), and putting an object back at the start
  // pose it was just taken from, its robot having only moved (docs/hybrid.md, "Pruning").
  bool pruneNeedless = true;
  // Per search step: one applicable motion of the selected state is evaluated again towards a
  // random node of its accessibility list (new geometric choices even with static roadmaps).
  double variantProbability = 0.15;
  // Taken off the score of an action that moves a robot, or takes an object, that blocks
  // another action of the same state (a hint to clear the way; the paper's adaptation only
  // re-instantiates positions).
  double clearingBonus = 2.0;
  // After the search: drop every step whose removal (with what then no longer applies) keeps the
  // plan valid, symbolically and geometrically (the rest replayed and validated again).
  bool reducePlan = true;
  double learningChecksScale = 20000.0;  // collision checks per learning action worth 1 of cost
  // auto strategy: after this many learning actions of `plan` without a new applicable
  // action, `uniform` for as many.
  std::size_t autoSwitchAfter = 12;
  GeometricOptions geometry;
  // Called about every progressSeconds with the search's progress (for a terminal display).
  struct Progress {
    double seconds = 0.0;
    std::uint64_t steps = 0;
    std::size_t states = 0;
    std::size_t nodes = 0;
    int bestHeuristic = 0;
  };
  std::function<void(const Progress&)> progress;
  double progressSeconds = 0.25;
};

}  // namespace asymov::hybrid
