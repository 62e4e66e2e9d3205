#pragma once
// Shared by the libFuzzer targets: the input as text, and "an InputError is a
// correct answer" (every parser must either return or throw InputError; any
// other exception, a crash, a leak or a sanitizer report is a finding).

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "mrmha/engine/input_error.h"

namespace mrmha::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Runs `parse`; InputError is the expected way to refuse an input.
template <class F>
void expect_input_error_only(F&& parse) {
  try {
    parse();
  } catch (const InputError&) {
    // Refused with FILE:LINE: the correct outcome for a bad input.
  }
}

/// The body of a text parser's target: the input as text, given to `parse`
/// (InputError is the expected way to refuse it). Returns libFuzzer's 0.
template <class F>
int parse_text(const std::uint8_t* data, std::size_t size, F&& parse) {
  const std::string text = text_of(data, size);
  expect_input_error_only([&] { parse(text); });
  return 0;
}

}  // namespace mrmha::fuzz
