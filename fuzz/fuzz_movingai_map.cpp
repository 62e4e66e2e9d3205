// libFuzzer target: Moving AI .map text (grid::parse_map_text).
#include "mrmha/grid/movingai.h"

#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = mrmha::fuzz::text_of(data, size);
  mrmha::fuzz::expect_input_error_only([&] { (void)mrmha::grid::parse_map_text(text, "fuzz.map"); });
  return 0;
}
