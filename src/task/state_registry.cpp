#include "task/state_registry.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace asymov::task {

int factWords(const Task& task) { return std::max(1, (task.numFacts() + 63) / 64); }

bool StateView::containsAll(std::span<const FactId> facts) const {
  for (FactId f : facts)
    if (!contains(f)) return false;
  return true;
}

std::vector<FactId> StateView::facts() const {
  std::vector<FactId> out;
  for (std::size_t w = 0; w < words_.size(); ++w) {
    std::uint64_t bits = words_[w];
    while (bits) {
      int b = std::countr_zero(bits);
      out.emplace_back(static_cast<FactId::rep>(w * 64 + static_cast<std::size_t>(b)));
      bits &= bits - 1;
    }
  }
  return out;
}

bool operator==(StateView a, StateView b) {
  return a.words_.size() == b.words_.size() && std::equal(a.words_.begin(), a.words_.end(), b.words_.begin());
}

FactSet::FactSet(const Task& task) : words_(static_cast<std::size_t>(factWords(task)), 0) {}

FactSet::FactSet(const Task& task, std::span<const FactId> facts) : FactSet(task) { assign(facts); }

void FactSet::clear() { std::fill(words_.begin(), words_.end(), 0); }

void FactSet::assign(std::span<const FactId> facts) {
  clear();
  for (FactId f : facts) {
    if (!f.valid() || (f.index() >> 6) >= words_.size()) throw std::invalid_argument("FactSet: fact id out of range");
    insert(f);
  }
}

void FactSet::assign(StateView state) {
  if (state.words().size() != words_.size())
    throw std::invalid_argument("FactSet::assign: state of another task (word count differs)");
  std::copy(state.words().begin(), state.words().end(), words_.begin());
}

bool isApplicable(const Task& task, OperatorId op, StateView state) {
  return state.containsAll(task.preconditions(op));
}

void applyOperator(const Task& task, OperatorId op, StateView from, std::span<std::uint64_t> to) {
  std::copy(from.words().begin(), from.words().end(), to.begin());
  const int n = task.numEffects(op);
  // Conditions are read from `from`, which is left untouched: deletes first, then adds.
  for (int pass = 0; pass < 2; ++pass) {
    const bool adds = pass == 1;
    for (int i = 0; i < n; ++i) {
      EffectView e = task.effect(op, i);
      if (e.isAdd != adds || !from.containsAll(e.conditions)) continue;
      const std::uint64_t bit = std::uint64_t{1} << (e.fact.index() & 63);
      if (adds)
        to[e.fact.index() >> 6] |= bit;
      else
        to[e.fact.index() >> 6] &= ~bit;
    }
  }
}

namespace {

std::uint64_t hashWords(const std::uint64_t* w, int n) {
  std::uint64_t h = 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(n);
  for (int i = 0; i < n; ++i) {
    h ^= w[i] * 0xBF58476D1CE4E5B9ull;
    h = std::rotl(h, 29) * 0x94D049BB133111EBull;
  }
  h ^= h >> 32;
  return h;
}

constexpr std::size_t kSegmentWords = std::size_t{1} << 16;  // 512 KiB per segment

}  // namespace

StateRegistry::StateRegistry(const Task& task)
    : task_(task),
      numWords_(factWords(task)),
      statesPerSegment_(std::max<std::size_t>(1, kSegmentWords / static_cast<std::size_t>(numWords_))),
      table_(1024, 0),
      tableMask_(1023),
      scratch_(static_cast<std::size_t>(numWords_), 0),
      goalMask_(static_cast<std::size_t>(numWords_), 0) {
  for (FactId g : task.goal()) goalMask_[g.index() >> 6] |= std::uint64_t{1} << (g.index() & 63);
}

std::uint64_t* StateRegistry::slotOf(std::size_t index) const {
  return segments_[index / statesPerSegment_].get() + (index % statesPerSegment_) * static_cast<std::size_t>(numWords_);
}

StateView StateRegistry::lookup(StateId s) const {
  if (!s.valid() || s.index() >= size()) throw std::out_of_range("StateRegistry::lookup: unknown state id");
  return StateView({slotOf(s.index()), static_cast<std::size_t>(numWords_)});
}

bool StateRegistry::isGoal(StateView state) const {
  const std::uint64_t* w = state.words().data();
  for (int i = 0; i < numWords_; ++i)
    if ((w[i] & goalMask_[i]) != goalMask_[i]) return false;
  return true;
}

StateId StateRegistry::initialState() {
  if (!initial_.valid()) {
    std::fill(scratch_.begin(), scratch_.end(), 0);
    for (FactId f : task_.initialFacts()) scratch_[f.index() >> 6] |= std::uint64_t{1} << (f.index() & 63);
    initial_ = insertScratch().first;
  }
  return initial_;
}

std::pair<StateId, bool> StateRegistry::insert(StateView state) {
  if (state.words().size() != static_cast<std::size_t>(numWords_))
    throw std::invalid_argument("StateRegistry::insert: state of another task (word count differs)");
  std::copy(state.words().begin(), state.words().end(), scratch_.begin());
  return insertScratch();
}

std::pair<StateId, bool> StateRegistry::successor(StateId s, OperatorId op) {
  applyOperator(task_, op, lookup(s), scratch_);
  return insertScratch();
}

void StateRegistry::growTable() {
  std::vector<std::uint64_t> bigger(table_.size() * 2, 0);
  const std::size_t mask = bigger.size() - 1;
  for (std::uint64_t entry : table_) {
    if (entry == 0) continue;
    std::size_t pos = (entry >> 32) & mask;
    while (bigger[pos] != 0) pos = (pos + 1) & mask;
    bigger[pos] = entry;
  }
  table_ = std::move(bigger);
  tableMask_ = mask;
}

std::pair<StateId, bool> StateRegistry::insertScratch() {
  const auto hash = static_cast<std::uint32_t>(hashWords(scratch_.data(), numWords_));
  const std::uint64_t* candidate = scratch_.data();
  std::size_t pos = hash & tableMask_;
  while (table_[pos] != 0) {
    const std::uint64_t entry = table_[pos];
    if ((entry >> 32) == hash) {
      const std::size_t id = (entry & 0xffffffffu) - 1;
      const std::uint64_t* stored = slotOf(id);
      int w = 0;
      while (w < numWords_ && stored[w] == candidate[w]) ++w;
      if (w == numWords_) return {StateId(static_cast<StateId::rep>(id)), false};
    }
    pos = (pos + 1) & tableMask_;
  }
  const std::size_t id = count_;
  if (id >= 0x7ffffffeu) throw std::length_error("StateRegistry: too many states");
  if (id / statesPerSegment_ >= segments_.size())
    segments_.push_back(std::make_unique<std::uint64_t[]>(statesPerSegment_ * static_cast<std::size_t>(numWords_)));
  std::copy(candidate, candidate + numWords_, slotOf(id));
  ++count_;
  table_[pos] = (std::uint64_t{hash} << 32) | static_cast<std::uint64_t>(id + 1);
  if (count_ * 2 > table_.size()) growTable();
  return {StateId(static_cast<StateId::rep>(id)), true};
}

std::size_t StateRegistry::memoryBytes() const {
  return segments_.size() * statesPerSegment_ * static_cast<std::size_t>(numWords_) * sizeof(std::uint64_t) +
         table_.capacity() * sizeof(std::uint64_t);
}

}  // namespace asymov::task
