#pragma once
// Type-safe integer ids: StrongId<struct RobotTag> and StrongId<struct NodeTag> do not mix.
#include <cstdint>
#include <functional>
#include <limits>

namespace asymov {

template <typename Tag, typename Rep = std::int32_t>
class StrongId {
 public:
  using rep = Rep;
  constexpr StrongId() = default;
  constexpr explicit StrongId(Rep value) : value_(value) {}

  static constexpr StrongId invalid() { return StrongId(); }
  constexpr bool valid() const { return value_ != kInvalid; }
  constexpr Rep value() const { return value_; }
  // For indexing into vectors.
  constexpr std::size_t index() const { return static_cast<std::size_t>(value_); }

  friend constexpr bool operator==(StrongId a, StrongId b) = default;
  friend constexpr auto operator<=>(StrongId a, StrongId b) = default;

 private:
  static constexpr Rep kInvalid = std::numeric_limits<Rep>::max();
  Rep value_ = kInvalid;
};

}  // namespace asymov

template <typename Tag, typename Rep>
struct std::hash<asymov::StrongId<Tag, Rep>> {
  std::size_t operator()(asymov::StrongId<Tag, Rep> id) const noexcept { return std::hash<Rep>()(id.value()); }
};
