#pragma once
// Strong identifier of a search state.
//
// A StateId is a dense index handed out by whoever owns the state space (a
// StateRegistry, or a graph whose states are dense by construction, such as a
// grid whose cell index is its id). Planners keep per-state data in side
// tables indexed by StateId (PerState<T>), never in fat node structs.

#include <compare>
#include <cstdint>
#include <functional>
#include <limits>

namespace mrmha {

class StateId {
 public:
  using value_type = std::uint32_t;

  constexpr StateId() noexcept = default;  // the invalid id
  constexpr explicit StateId(value_type v) noexcept : v_(v) {}

  [[nodiscard]] constexpr value_type value() const noexcept { return v_; }
  [[nodiscard]] constexpr bool valid() const noexcept { return v_ != kInvalid; }
  [[nodiscard]] static constexpr StateId invalid() noexcept { return StateId{}; }

  constexpr auto operator<=>(const StateId&) const noexcept = default;

 private:
  static constexpr value_type kInvalid = std::numeric_limits<value_type>::max();
  value_type v_ = kInvalid;
};

/// Identifies a state-space representation (bipedal, ladder, a grid level, ...)
/// inside a multi-representation graph. Single-representation graphs use 0.
using RepresentationId = std::uint16_t;

}  // namespace mrmha

template <>
struct std::hash<mrmha::StateId> {
  std::size_t operator()(mrmha::StateId s) const noexcept { return std::hash<std::uint32_t>{}(s.value()); }
};
