#pragma once
// idx(): a std::size_t as an Eigen::Index, shared by the library's sources (one definition for the unity build).

#include <cstddef>

#include <Eigen/Core>

namespace mrmha::macro::detail {
[[nodiscard]] inline Eigen::Index idx(std::size_t i) noexcept { return static_cast<Eigen::Index>(i); }
}  // namespace mrmha::macro::detail
