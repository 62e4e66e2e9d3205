#pragma once
// Constants the tests of several programs spell the same way (one definition, so unity builds merge them).
#include <limits>
#include <numbers>

namespace mrmha::test {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kSqrt2 = std::numbers::sqrt2;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace mrmha::test
