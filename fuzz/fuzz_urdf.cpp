// libFuzzer target: URDF text (robot::parse_urdf), meshes resolved against robots/ but not read
// (fuzz_mesh reads meshes).
#include "mrmha/robot/robot_model.h"

#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = mrmha::fuzz::text_of(data, size);
  mrmha::robot::UrdfLoadOptions options;
  options.load_meshes = false;
  mrmha::fuzz::expect_input_error_only(
      [&] { (void)mrmha::robot::parse_urdf(text, MRMHA_ROBOTS_DIR "/fuzz.urdf", options); });
  return 0;
}
