// libFuzzer target: footstep sets (footstep::parse_footstep_set).
#include "mrmha/footstep/footstep_set.h"

#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return mrmha::fuzz::parse_text(
      data, size, [](const std::string& text) { (void)mrmha::footstep::parse_footstep_set(text, "fuzz.yaml"); });
}
