#include "task/ground_tables.hpp"

#include <algorithm>

namespace asymov::task::grounding {

namespace {
constexpr std::uint64_t mix(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ULL;
  h ^= h >> 33;
  return h;
}
}  // namespace

std::uint64_t hashTuple(std::int32_t key, std::span<const std::int32_t> values) {
  std::uint64_t h = 0x9e3779b97f4a7c15ULL ^ static_cast<std::uint32_t>(key);
  h = mix(h + values.size());
  for (std::int32_t v : values) h = mix(h ^ (static_cast<std::uint32_t>(v) + 0x632be59bd9b4e019ULL));
  return h;
}

// ---- TupleTable

TupleTable::TupleTable() : slots_(64, -1) {}

bool TupleTable::equal(const Entry& e, std::int32_t key, std::span<const std::int32_t> values) const {
  if (e.key != key || e.length != values.size()) return false;
  return std::equal(values.begin(), values.end(), pool_.begin() + e.begin);
}

std::int32_t TupleTable::find(std::int32_t key, std::span<const std::int32_t> values) const {
  const std::uint64_t h = hashTuple(key, values);
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t s = h & mask;; s = (s + 1) & mask) {
    const std::int32_t id = slots_[s];
    if (id < 0) return -1;
    const Entry& e = entries_[static_cast<std::size_t>(id)];
    if (e.hash == h && equal(e, key, values)) return id;
  }
}

std::int32_t TupleTable::intern(std::int32_t key, std::span<const std::int32_t> values, bool* isNew) {
  const std::uint64_t h = hashTuple(key, values);
  std::size_t mask = slots_.size() - 1;
  std::size_t s = h & mask;
  for (;; s = (s + 1) & mask) {
    const std::int32_t id = slots_[s];
    if (id < 0) break;
    const Entry& e = entries_[static_cast<std::size_t>(id)];
    if (e.hash == h && equal(e, key, values)) {
      if (isNew) *isNew = false;
      return id;
    }
  }
  const auto id = static_cast<std::int32_t>(entries_.size());
  entries_.push_back({key, static_cast<std::uint32_t>(pool_.size()), static_cast<std::uint32_t>(values.size()), h});
  pool_.insert(pool_.end(), values.begin(), values.end());
  slots_[s] = id;
  if (entries_.size() * 2 > slots_.size()) grow();
  if (isNew) *isNew = true;
  return id;
}

void TupleTable::grow() {
  std::vector<std::int32_t> slots(slots_.size() * 2, -1);
  const std::size_t mask = slots.size() - 1;
  for (std::size_t id = 0; id < entries_.size(); ++id) {
    std::size_t s = entries_[id].hash & mask;
    while (slots[s] >= 0) s = (s + 1) & mask;
    slots[s] = static_cast<std::int32_t>(id);
  }
  slots_ = std::move(slots);
}

// ---- JoinIndex

JoinIndex::JoinIndex(std::vector<std::int32_t> positions) : positions_(std::move(positions)), slots_(16, -1) {
  scratch_.resize(positions_.size());
}

std::int32_t JoinIndex::findGroup(std::uint64_t hash, std::span<const std::int32_t> key) const {
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t s = hash & mask;; s = (s + 1) & mask) {
    const std::int32_t g = slots_[s];
    if (g < 0) return -1;
    const Group& group = groups_[static_cast<std::size_t>(g)];
    if (group.hash == hash && std::equal(key.begin(), key.end(), keyPool_.begin() + group.keyBegin)) return g;
  }
}

std::int32_t JoinIndex::first(std::span<const std::int32_t> key) const {
  const std::int32_t g = findGroup(hashTuple(0, key), key);
  return g < 0 ? -1 : groups_[static_cast<std::size_t>(g)].head;
}

void JoinIndex::add(std::int32_t atom, std::span<const std::int32_t> arguments) {
  for (std::size_t i = 0; i < positions_.size(); ++i) scratch_[i] = arguments[static_cast<std::size_t>(positions_[i])];
  const std::uint64_t h = hashTuple(0, scratch_);
  const auto entry = static_cast<std::int32_t>(entries_.size());
  entries_.push_back({atom, -1});
  std::int32_t g = findGroup(h, scratch_);
  if (g >= 0) {
    Group& group = groups_[static_cast<std::size_t>(g)];
    entries_[static_cast<std::size_t>(group.tail)].next = entry;
    group.tail = entry;
    return;
  }
  g = static_cast<std::int32_t>(groups_.size());
  groups_.push_back({h, static_cast<std::uint32_t>(keyPool_.size()), entry, entry});
  keyPool_.insert(keyPool_.end(), scratch_.begin(), scratch_.end());
  const std::size_t mask = slots_.size() - 1;
  std::size_t s = h & mask;
  while (slots_[s] >= 0) s = (s + 1) & mask;
  slots_[s] = g;
  if (groups_.size() * 2 > slots_.size()) grow();
}

void JoinIndex::grow() {
  std::vector<std::int32_t> slots(slots_.size() * 2, -1);
  const std::size_t mask = slots.size() - 1;
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    std::size_t s = groups_[g].hash & mask;
    while (slots[s] >= 0) s = (s + 1) & mask;
    slots[s] = static_cast<std::int32_t>(g);
  }
  slots_ = std::move(slots);
}

}  // namespace asymov::task::grounding
