// libFuzzer target: multi-level text scenes (multilevel::parse_scene_text).
#include "mrmha/multilevel/scene.h"

#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = mrmha::fuzz::text_of(data, size);
  mrmha::fuzz::expect_input_error_only([&] { (void)mrmha::multilevel::parse_scene_text(text, "fuzz.txt"); });
  return 0;
}
