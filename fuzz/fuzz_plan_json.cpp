// libFuzzer target: plan JSON as `mrmha track` reads it (cli::parse_plan_file, apps/plan_file.cpp).
// Its refusals are std::runtime_error naming the file (and the JSON path, or line and column); any other
// exception, a crash, a leak or a sanitizer report is a finding.
#include <stdexcept>

#include "../apps/plan_file.h"

#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = mrmha::fuzz::text_of(data, size);
  try {
    (void)mrmha::cli::parse_plan_file(text, "fuzz.json");
  } catch (const std::runtime_error&) {
    // Refused with the file's name: the correct outcome for a bad plan.
  }
  return 0;
}
