#pragma once
// Hash tables of integer tuples used by the grounder (grounder.hpp).
//
// TupleTable interns (key, values...) tuples and numbers them densely in insertion order: ground
// atoms are (predicate, objects), action instances (action, objects), and so on. JoinIndex groups
// the atoms of one predicate by the values at some argument positions, keeping each group in
// insertion order, which the semi-naive join of the relaxed exploration relies on.
#include <cstdint>
#include <span>
#include <vector>

namespace asymov::task::grounding {

std::uint64_t hashTuple(std::int32_t key, std::span<const std::int32_t> values);

class TupleTable {
 public:
  TupleTable();

  // Id of the tuple, or -1 when it was never interned.
  std::int32_t find(std::int32_t key, std::span<const std::int32_t> values) const;
  // Id of the tuple, interning it when new; `isNew` tells which.
  std::int32_t intern(std::int32_t key, std::span<const std::int32_t> values, bool* isNew = nullptr);

  int size() const { return static_cast<int>(entries_.size()); }
  std::int32_t key(std::int32_t id) const { return entries_[static_cast<std::size_t>(id)].key; }
  std::span<const std::int32_t> values(std::int32_t id) const {
    const Entry& e = entries_[static_cast<std::size_t>(id)];
    return {pool_.data() + e.begin, e.length};
  }

 private:
  struct Entry {
    std::int32_t key;
    std::uint32_t begin, length;
    std::uint64_t hash;
  };
  bool equal(const Entry& e, std::int32_t key, std::span<const std::int32_t> values) const;
  void grow();

  std::vector<Entry> entries_;
  std::vector<std::int32_t> pool_;
  std::vector<std::int32_t> slots_;  // entry ids, -1 when free; size is a power of two
};

// The atoms of one predicate grouped by their values at `positions` (possibly none: a single
// group holding every atom). Groups are chains of entries in insertion order.
class JoinIndex {
 public:
  explicit JoinIndex(std::vector<std::int32_t> positions);

  const std::vector<std::int32_t>& positions() const { return positions_; }
  void add(std::int32_t atom, std::span<const std::int32_t> arguments);
  // First entry of the group whose values at positions() are `key`, or -1.
  std::int32_t first(std::span<const std::int32_t> key) const;
  std::int32_t atom(std::int32_t entry) const { return entries_[static_cast<std::size_t>(entry)].atom; }
  std::int32_t next(std::int32_t entry) const { return entries_[static_cast<std::size_t>(entry)].next; }

 private:
  struct Entry {
    std::int32_t atom, next;
  };
  struct Group {
    std::uint64_t hash;
    std::uint32_t keyBegin;
    std::int32_t head, tail;
  };
  std::int32_t findGroup(std::uint64_t hash, std::span<const std::int32_t> key) const;
  void grow();

  std::vector<std::int32_t> positions_;
  std::vector<Entry> entries_;
  std::vector<Group> groups_;
  std::vector<std::int32_t> keyPool_;
  std::vector<std::int32_t> slots_;  // group ids, -1 when free
  std::vector<std::int32_t> scratch_;
};

}  // namespace asymov::task::grounding
