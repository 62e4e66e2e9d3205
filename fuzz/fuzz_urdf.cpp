// libFuzzer target: URDF text (robot::parse_urdf), meshes resolved against robots/ but not read
// (fuzz_mesh reads meshes).
#include "mrmha/robot/robot_model.h"

#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return mrmha::fuzz::parse_text(data, size, [](const std::string& text) {
    mrmha::robot::UrdfLoadOptions options;
    options.load_meshes = false;
    (void)mrmha::robot::parse_urdf(text, MRMHA_ROBOTS_DIR "/fuzz.urdf", options);
  });
}
