#pragma once
// Packed states over a grounded Task (Fast Downward style).
//
// A state is the set of its true facts, stored as a bitset of numWords() 64-bit words.
//   - StateView: a cheap read-only view of such a bitset (a registered state, or any bitset the
//     caller keeps, e.g. the hybrid layer's own symbolic states);
//   - FactSet: an owning bitset, built from a list of facts;
//   - StateRegistry: stores every distinct state once in large segments (never moved, so views
//     stay valid), addressed by a dense integer StateId, with hash-based duplicate detection;
//   - PerStateInfo<T>: a side table indexed by StateId (g, parent, creating operator, ...).
// applyOperator() implements the Task's semantics: every effect condition is evaluated in the
// old state, then the deletes are applied, then the adds.
#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "core/strong_id.hpp"
#include "task/task.hpp"

namespace asymov::task {

using StateId = StrongId<struct StateTag>;

// Number of 64-bit words for a bitset over the task's facts (at least 1).
int factWords(const Task& task);

class StateView {
 public:
  StateView() = default;
  explicit StateView(std::span<const std::uint64_t> words) : words_(words) {}

  bool contains(FactId f) const { return (words_[f.index() >> 6] >> (f.index() & 63)) & 1u; }
  // True when every fact of `facts` is in the state.
  bool containsAll(std::span<const FactId> facts) const;
  std::span<const std::uint64_t> words() const { return words_; }
  // The true facts in increasing order.
  std::vector<FactId> facts() const;

  friend bool operator==(StateView a, StateView b);

 private:
  std::span<const std::uint64_t> words_;
};

// An owning bitset of facts of one task.
class FactSet {
 public:
  explicit FactSet(const Task& task);
  FactSet(const Task& task, std::span<const FactId> facts);

  void insert(FactId f) { words_[f.index() >> 6] |= std::uint64_t{1} << (f.index() & 63); }
  void erase(FactId f) { words_[f.index() >> 6] &= ~(std::uint64_t{1} << (f.index() & 63)); }
  bool contains(FactId f) const { return view().contains(f); }
  void clear();
  void assign(std::span<const FactId> facts);
  void assign(StateView state);
  StateView view() const { return StateView(words_); }
  std::span<std::uint64_t> words() { return words_; }

 private:
  std::vector<std::uint64_t> words_;
};

// True when every precondition of `op` holds in `state`.
bool isApplicable(const Task& task, OperatorId op, StateView state);

// Writes into `to` (numWords words, may not alias `from`) the state reached by applying `op` to
// `from`. Does not check the preconditions.
void applyOperator(const Task& task, OperatorId op, StateView from, std::span<std::uint64_t> to);

class StateRegistry {
 public:
  explicit StateRegistry(const Task& task);
  StateRegistry(const StateRegistry&) = delete;
  StateRegistry& operator=(const StateRegistry&) = delete;

  const Task& task() const { return task_; }
  int numWords() const { return numWords_; }
  // Number of registered states; ids are 0..size()-1 in order of registration.
  std::size_t size() const { return count_; }

  // Registers the task's initial state (once) and returns its id.
  StateId initialState();
  // Registers `state` (numWords() words) if it is new. Returns its id and whether it was new.
  std::pair<StateId, bool> insert(StateView state);
  // Registers the result of applying `op` (assumed applicable) to state `s`.
  std::pair<StateId, bool> successor(StateId s, OperatorId op);

  // The stored bits of a registered state; the view stays valid as long as the registry lives.
  StateView lookup(StateId s) const;
  bool isGoal(StateId s) const { return isGoal(lookup(s)); }
  bool isGoal(StateView state) const;

  // Bytes held by the state storage and the hash table.
  std::size_t memoryBytes() const;

 private:
  std::uint64_t* slotOf(std::size_t index) const;
  std::pair<StateId, bool> insertScratch();
  void growTable();

  const Task& task_;
  int numWords_;
  std::size_t statesPerSegment_;
  std::vector<std::unique_ptr<std::uint64_t[]>> segments_;
  std::size_t count_ = 0;
  // Open addressing with linear probing; an entry is (hash << 32) | (state id + 1), 0 = empty,
  // so that probing compares hashes without touching the states.
  std::vector<std::uint64_t> table_;
  std::size_t tableMask_ = 0;
  std::vector<std::uint64_t> scratch_;
  std::vector<std::uint64_t> goalMask_;
  StateId initial_;
};

// A side table from StateId to T, growing on demand; unset entries read as the default value.
template <typename T>
class PerStateInfo {
 public:
  explicit PerStateInfo(T defaultValue = T{}) : default_(std::move(defaultValue)) {}

  T& operator[](StateId s) {
    if (s.index() >= values_.size()) values_.resize(s.index() + 1 + values_.size() / 2, default_);
    return values_[s.index()];
  }
  const T& get(StateId s) const { return s.index() < values_.size() ? values_[s.index()] : default_; }
  void clear() { values_.clear(); }

 private:
  T default_;
  std::vector<T> values_;
};

}  // namespace asymov::task
