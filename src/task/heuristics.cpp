#include "task/heuristics.hpp"

#include <algorithm>
#include <bit>
#include <functional>
#include <map>
#include <stdexcept>

namespace asymov::task {

namespace {

constexpr std::size_t kMaxBucketKey = std::size_t{1} << 16;

Cost saturatingAdd(Cost a, Cost b) {
  Cost sum;
  if (__builtin_add_overflow(a, b, &sum) || sum >= kInfiniteCost) return kInfiniteCost - 1;
  return sum;
}

// Inverts a relation held as CSR (row r: pool[begin[r] .. begin[r + 1]), values below
// `columns`) into the same form by column, each column's rows in increasing order.
void invertCsr(const std::vector<std::uint32_t>& begin, const std::vector<std::int32_t>& pool, std::size_t columns,
               std::vector<std::uint32_t>& outBegin, std::vector<std::int32_t>& outPool) {
  outBegin.assign(columns + 1, 0);
  for (std::int32_t c : pool) ++outBegin[static_cast<std::size_t>(c) + 1];
  for (std::size_t c = 0; c < columns; ++c) outBegin[c + 1] += outBegin[c];
  outPool.resize(pool.size());
  std::vector<std::uint32_t> at(outBegin.begin(), outBegin.end() - 1);
  for (std::size_t r = 0; r + 1 < begin.size(); ++r)
    for (std::uint32_t k = begin[r]; k < begin[r + 1]; ++k)
      outPool[at[static_cast<std::size_t>(pool[k])]++] = static_cast<std::int32_t>(r);
}

}  // namespace

// ---------------------------------------------------------------- RelaxationHeuristic

RelaxationHeuristic::RelaxationHeuristic(const Task& task, CostType costType, Combine combine)
    : Heuristic(task, costType), combine_(combine) {
  const auto numFacts = static_cast<std::size_t>(task.numFacts());
  std::vector<std::int32_t> pre;
  using UnaryKey = std::pair<std::int32_t, std::vector<std::int32_t>>;
  std::map<UnaryKey, std::int32_t> seen;
  std::vector<std::vector<std::int32_t>> others;  // per unary: the merged duplicates' operators
  for (int o = 0; o < task.numOperators(); ++o) {
    const OperatorId op(o);
    const Cost cost = adjustedCost(task, op, costType);
    for (int i = 0; i < task.numEffects(op); ++i) {
      const EffectView e = task.effect(op, i);
      if (!e.isAdd) continue;
      pre.clear();
      for (FactId f : task.preconditions(op)) pre.push_back(f.value());
      for (FactId f : e.conditions) pre.push_back(f.value());
      std::sort(pre.begin(), pre.end());
      pre.erase(std::unique(pre.begin(), pre.end()), pre.end());
      // An effect that needs its own fact never helps in the relaxation.
      if (std::binary_search(pre.begin(), pre.end(), e.fact.value())) continue;
      // An exact duplicate of an earlier unary operator that is not cheaper can never become a
      // best supporter (the earlier one triggers at the same time and wins ties): drop it.
      auto [it, inserted] =
          seen.try_emplace(UnaryKey{e.fact.value(), pre}, static_cast<std::int32_t>(unaryEffect_.size()));
      if (!inserted) {
        const auto previous = static_cast<std::size_t>(it->second);
        if (unaryBaseCost_[previous] <= cost) {
          others[previous].push_back(o);
          continue;
        }
        // Cheaper: take over the earlier slot (same effect and preconditions).
        others[previous].push_back(unaryOperator_[previous]);
        unaryOperator_[previous] = o;
        unaryBaseCost_[previous] = cost;
        continue;
      }
      others.emplace_back();
      const auto u = static_cast<std::int32_t>(unaryEffect_.size());
      unaryEffect_.push_back(e.fact.value());
      unaryOperator_.push_back(o);
      unaryBaseCost_.push_back(cost);
      unaryPreCount_.push_back(static_cast<std::int32_t>(pre.size()));
      unaryPreBegin_.push_back(static_cast<std::uint32_t>(unaryPrePool_.size()));
      unaryPrePool_.insert(unaryPrePool_.end(), pre.begin(), pre.end());
      if (pre.empty()) noPreconditionUnaries_.push_back(u);
    }
  }
  unaryPreBegin_.push_back(static_cast<std::uint32_t>(unaryPrePool_.size()));
  builtOperator_ = unaryOperator_;
  builtCost_ = unaryBaseCost_;
  // Operators of each unary (its own first), and unaries of each operator.
  const auto numOps = static_cast<std::size_t>(task.numOperators());
  unaryOpsBegin_.push_back(0);
  for (std::size_t u = 0; u < unaryEffect_.size(); ++u) {
    unaryOpsPool_.push_back(unaryOperator_[u]);
    unaryOpsPool_.insert(unaryOpsPool_.end(), others[u].begin(), others[u].end());
    unaryOpsBegin_.push_back(static_cast<std::uint32_t>(unaryOpsPool_.size()));
  }
  invertCsr(unaryOpsBegin_, unaryOpsPool_, numOps, opUnariesBegin_, opUnariesPool_);
  operatorExcluded_.assign(numOps, 0);
  unaryOff_.assign(unaryEffect_.size(), 0);

  invertCsr(unaryPreBegin_, unaryPrePool_, numFacts, triggerBegin_, triggers_);

  isGoal_.assign(numFacts, 0);
  for (FactId g : task.goal()) {
    if (!isGoal_[g.index()]) goal_.push_back(g.value());
    isGoal_[g.index()] = 1;
  }
  taskGoals_ = goal_.size();

  factData_.resize(numFacts);
  unaryData_.resize(unaryEffect_.size());
  factMark_.assign(numFacts, 0);
  opMark_.assign(static_cast<std::size_t>(task.numOperators()), 0);
  factAvailable_.assign(numFacts, -1);
  opLastPosition_.assign(static_cast<std::size_t>(task.numOperators()), -1);
  preferredMark_.assign(static_cast<std::size_t>(task.numOperators()), 0);
}

void RelaxationHeuristic::newEvaluationStamp() {
  if (++evalStamp_ == 0) {
    for (auto& d : factData_) d.stamp = 0;
    for (auto& d : unaryData_) d.stamp = 0;
    evalStamp_ = 1;
  }
}

void RelaxationHeuristic::setExcludedOperators(std::span<const OperatorId> ops) {
  for (std::int32_t u : touchedUnaries_) {
    const auto uu = static_cast<std::size_t>(u);
    unaryOperator_[uu] = builtOperator_[uu];
    unaryBaseCost_[uu] = builtCost_[uu];
    unaryOff_[uu] = 0;
  }
  touchedUnaries_.clear();
  for (std::int32_t o : excludedOperators_) operatorExcluded_[static_cast<std::size_t>(o)] = 0;
  excludedOperators_.clear();
  for (OperatorId op : ops) {
    if (op.index() >= operatorExcluded_.size()) throw std::invalid_argument("excluded operator out of range");
    operatorExcluded_[op.index()] = 1;
    excludedOperators_.push_back(op.value());
  }
  for (OperatorId op : ops)
    for (std::uint32_t k = opUnariesBegin_[op.index()]; k < opUnariesBegin_[op.index() + 1]; ++k) {
      const auto u = static_cast<std::size_t>(opUnariesPool_[k]);
      if (std::find(touchedUnaries_.begin(), touchedUnaries_.end(), static_cast<std::int32_t>(u)) !=
          touchedUnaries_.end())
        continue;
      touchedUnaries_.push_back(static_cast<std::int32_t>(u));
      // The cheapest operator of u still in, if any.
      std::int32_t best = -1;
      Cost bestCost = kInfiniteCost;
      for (std::uint32_t j = unaryOpsBegin_[u]; j < unaryOpsBegin_[u + 1]; ++j) {
        const std::int32_t o = unaryOpsPool_[j];
        if (operatorExcluded_[static_cast<std::size_t>(o)]) continue;
        const Cost c = adjustedCost(task_, OperatorId(o), costType());
        if (best < 0 || c < bestCost) {
          best = o;
          bestCost = c;
        }
      }
      if (best < 0) {
        unaryOff_[u] = 1;
      } else {
        unaryOperator_[u] = best;
        unaryBaseCost_[u] = bestCost;
      }
    }
}

void RelaxationHeuristic::setExtraGoals(std::span<const FactId> facts) {
  for (std::size_t i = taskGoals_; i < goal_.size(); ++i) isGoal_[static_cast<std::size_t>(goal_[i])] = 0;
  goal_.resize(taskGoals_);
  for (FactId f : facts) {
    if (f.index() >= isGoal_.size()) throw std::invalid_argument("extra goal out of range");
    if (isGoal_[f.index()]) continue;
    isGoal_[f.index()] = 1;
    goal_.push_back(f.value());
  }
}

Cost RelaxationHeuristic::lastFactCost(FactId f) const {
  const FactData& d = factData_.at(f.index());
  return d.stamp == evalStamp_ ? d.cost : kInfiniteCost;
}

void RelaxationHeuristic::push(Cost key, std::int32_t fact) {
  if (static_cast<std::uint64_t>(key) < kMaxBucketKey) {
    const auto k = static_cast<std::size_t>(key);
    if (k >= buckets_.size()) buckets_.resize(k + 1);
    buckets_[k].push_back(fact);
    maxUsedBucket_ = std::max(maxUsedBucket_, k);
    ++bucketed_;
  } else {
    heap_.emplace_back(key, fact);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
  }
}

// Keys are monotone (never below the last popped key) and bucket keys are below heap keys.
std::int32_t RelaxationHeuristic::pop(Cost& key) {
  if (bucketed_ > 0) {
    while (buckets_[currentBucket_].empty()) ++currentBucket_;
    --bucketed_;
    key = static_cast<Cost>(currentBucket_);
    const std::int32_t f = buckets_[currentBucket_].back();
    buckets_[currentBucket_].pop_back();
    return f;
  }
  std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
  key = heap_.back().first;
  const std::int32_t f = heap_.back().second;
  heap_.pop_back();
  return f;
}

void RelaxationHeuristic::clearQueue() {
  if (bucketed_ > 0)
    for (std::size_t b = currentBucket_; b <= maxUsedBucket_; ++b) buckets_[b].clear();
  currentBucket_ = maxUsedBucket_ = bucketed_ = 0;
  heap_.clear();
}

Cost RelaxationHeuristic::explore(StateView state) {
  newEvaluationStamp();
  const std::uint32_t stamp = evalStamp_;
  auto reach = [&](std::int32_t fact, Cost cost, std::int32_t supporter) {
    FactData& d = factData_[static_cast<std::size_t>(fact)];
    if (d.stamp != stamp || cost < d.cost) {
      d.stamp = stamp;
      d.cost = cost;
      d.supporter = supporter;
      push(cost, fact);
    }
  };

  const auto words = state.words();
  for (std::size_t w = 0; w < words.size(); ++w) {
    std::uint64_t bits = words[w];
    while (bits) {
      reach(static_cast<std::int32_t>(w * 64 + static_cast<std::size_t>(std::countr_zero(bits))), 0, -1);
      bits &= bits - 1;
    }
  }
  for (std::int32_t u : noPreconditionUnaries_)
    if (!unaryOff_[static_cast<std::size_t>(u)])
      reach(unaryEffect_[static_cast<std::size_t>(u)], unaryBaseCost_[static_cast<std::size_t>(u)], u);

  std::size_t goalsLeft = goal_.size();
  const bool sum = combine_ == Combine::kSum;
  while (goalsLeft > 0 && (bucketed_ > 0 || !heap_.empty())) {
    Cost c;
    const std::int32_t f = pop(c);
    const FactData& fd = factData_[static_cast<std::size_t>(f)];
    if (c > fd.cost) continue;  // stale entry
    if (isGoal_[static_cast<std::size_t>(f)] && --goalsLeft == 0) break;
    for (std::uint32_t k = triggerBegin_[static_cast<std::size_t>(f)];
         k < triggerBegin_[static_cast<std::size_t>(f) + 1]; ++k) {
      const auto u = static_cast<std::size_t>(triggers_[k]);
      UnaryData& ud = unaryData_[u];
      if (ud.stamp != stamp) {
        ud.stamp = stamp;
        ud.remaining = unaryPreCount_[u];
        ud.cost = unaryBaseCost_[u];
      }
      if (sum)
        ud.cost = saturatingAdd(ud.cost, c);
      else
        ud.cost = std::max(ud.cost, saturatingAdd(unaryBaseCost_[u], c));
      if (--ud.remaining == 0 && !unaryOff_[u]) reach(unaryEffect_[u], ud.cost, static_cast<std::int32_t>(u));
    }
  }
  clearQueue();
  if (goalsLeft > 0) return kInfiniteCost;

  Cost h = 0;
  for (std::int32_t g : goal_) {
    const Cost c = factData_[static_cast<std::size_t>(g)].cost;
    h = sum ? saturatingAdd(h, c) : std::max(h, c);
  }
  return h;
}

Cost RelaxationHeuristic::extractRelaxedPlan(StateView state, std::vector<OperatorId>& plan,
                                             std::vector<OperatorId>* preferred) {
  if (++stamp_ == 0) {
    std::fill(factMark_.begin(), factMark_.end(), 0);
    std::fill(opMark_.begin(), opMark_.end(), 0);
    std::fill(preferredMark_.begin(), preferredMark_.end(), 0);
    stamp_ = 1;
  }
  plan.clear();
  Cost cost = 0;
  // Post-order walk over best supporters: a fact f is pushed as f (enter) and ~f (leave).
  stack_.assign(goal_.rbegin(), goal_.rend());
  while (!stack_.empty()) {
    const std::int32_t x = stack_.back();
    stack_.pop_back();
    if (x >= 0) {
      const auto f = static_cast<std::size_t>(x);
      if (factMark_[f] == stamp_) continue;
      factMark_[f] = stamp_;
      factAvailable_[f] = -1;
      const std::int32_t u = factData_[f].supporter;
      if (u < 0) continue;
      stack_.push_back(~x);
      const auto uu = static_cast<std::size_t>(u);
      for (std::uint32_t k = unaryPreBegin_[uu + 1]; k-- > unaryPreBegin_[uu];)
        if (factMark_[static_cast<std::size_t>(unaryPrePool_[k])] != stamp_) stack_.push_back(unaryPrePool_[k]);
      continue;
    }
    const auto f = static_cast<std::size_t>(~x);
    const auto u = static_cast<std::size_t>(factData_[f].supporter);
    const std::int32_t op = unaryOperator_[u];
    // The plan position after which all preconditions of u hold in the relaxed replay.
    std::int32_t ready = -1;
    for (std::uint32_t k = unaryPreBegin_[u]; k < unaryPreBegin_[u + 1]; ++k)
      ready = std::max(ready, factAvailable_[static_cast<std::size_t>(unaryPrePool_[k])]);
    if (opMark_[static_cast<std::size_t>(op)] == stamp_ && opLastPosition_[static_cast<std::size_t>(op)] > ready) {
      factAvailable_[f] = opLastPosition_[static_cast<std::size_t>(op)];
    } else {
      // First use of op, or a conditional effect whose conditions arise only after op's last
      // position: op is (re)applied here.
      const auto position = static_cast<std::int32_t>(plan.size());
      opMark_[static_cast<std::size_t>(op)] = stamp_;
      opLastPosition_[static_cast<std::size_t>(op)] = position;
      factAvailable_[f] = position;
      plan.emplace_back(op);
      cost = saturatingAdd(cost, unaryBaseCost_[u]);
    }
    if (preferred && preferredMark_[static_cast<std::size_t>(op)] != stamp_) {
      bool applicable = true;
      for (std::uint32_t k = unaryPreBegin_[u]; k < unaryPreBegin_[u + 1] && applicable; ++k)
        applicable = state.contains(FactId(unaryPrePool_[k]));
      if (applicable) {
        preferredMark_[static_cast<std::size_t>(op)] = stamp_;
        preferred->emplace_back(op);
      }
    }
  }
  return cost;
}

// ---------------------------------------------------------------- concrete heuristics

MaxHeuristic::MaxHeuristic(const Task& task, CostType costType) : RelaxationHeuristic(task, costType, Combine::kMax) {}

Cost MaxHeuristic::compute(StateView state, std::vector<OperatorId>*) { return explore(state); }

AdditiveHeuristic::AdditiveHeuristic(const Task& task, CostType costType)
    : RelaxationHeuristic(task, costType, Combine::kSum) {}

Cost AdditiveHeuristic::compute(StateView state, std::vector<OperatorId>* preferred) {
  const Cost h = explore(state);
  if (h != kInfiniteCost && preferred) extractRelaxedPlan(state, plan_, preferred);
  return h;
}

FFHeuristic::FFHeuristic(const Task& task, CostType costType)
    : RelaxationHeuristic(task, costType, Combine::kSum), scratchFacts_(task) {}

Cost FFHeuristic::compute(StateView state, std::vector<OperatorId>* preferred) {
  if (explore(state) == kInfiniteCost) return kInfiniteCost;
  return extractRelaxedPlan(state, plan_, preferred);
}

std::optional<std::vector<OperatorId>> FFHeuristic::relaxedPlan(StateView state) {
  if (state.words().size() != static_cast<std::size_t>(factWords(task_)))
    throw std::invalid_argument("ff heuristic: state of another task (word count differs)");
  if (explore(state) == kInfiniteCost) return std::nullopt;
  extractRelaxedPlan(state, plan_, nullptr);
  return plan_;
}

std::optional<std::vector<OperatorId>> FFHeuristic::relaxedPlan(std::span<const FactId> trueFacts) {
  scratchFacts_.assign(trueFacts);
  return relaxedPlan(scratchFacts_.view());
}

}  // namespace asymov::task
