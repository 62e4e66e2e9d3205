// libFuzzer target: YAML scenes (world::parse_scene_text: parsing and every scene rule).
#include "mrmha/world/scene.h"

#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return mrmha::fuzz::parse_text(
      data, size, [](const std::string& text) { (void)mrmha::world::parse_scene_text(text, "fuzz.yaml"); });
}
