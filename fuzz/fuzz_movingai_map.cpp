// libFuzzer target: Moving AI .map text (grid::parse_map_text).
#include "mrmha/grid/movingai.h"

#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return mrmha::fuzz::parse_text(data, size,
                                 [](const std::string& text) { (void)mrmha::grid::parse_map_text(text, "fuzz.map"); });
}
