#pragma once
// Whether this test binary is built with a sanitizer (gcc's __SANITIZE_ADDRESS__ / __SANITIZE_THREAD__):
// cases that take minutes under one run in Release only (CI time), and say so when they skip.

namespace mrmha::test {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

#if defined(__SANITIZE_THREAD__)
inline constexpr bool kThreadSanitized = true;
#else
inline constexpr bool kThreadSanitized = false;
#endif

}  // namespace mrmha::test
