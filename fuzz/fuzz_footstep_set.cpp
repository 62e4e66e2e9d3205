// libFuzzer target: footstep sets (footstep::parse_footstep_set).
#include "mrmha/footstep/footstep_set.h"

#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = mrmha::fuzz::text_of(data, size);
  mrmha::fuzz::expect_input_error_only([&] { (void)mrmha::footstep::parse_footstep_set(text, "fuzz.yaml"); });
  return 0;
}
