// libFuzzer target: multi-level text scenes (multilevel::parse_scene_text).
#include "mrmha/multilevel/scene.h"

#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return mrmha::fuzz::parse_text(
      data, size, [](const std::string& text) { (void)mrmha::multilevel::parse_scene_text(text, "fuzz.txt"); });
}
