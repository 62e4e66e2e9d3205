// libFuzzer target: pose files (robot::parse_pose_text) for the test biped, loaded once.
#include "mrmha/robot/pose_file.h"
#include "mrmha/robot/robot.h"

#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const mrmha::robot::Robot robot = mrmha::robot::load_robot(MRMHA_ROBOTS_DIR "/test_biped.yaml");
  return mrmha::fuzz::parse_text(
      data, size, [](const std::string& text) { (void)mrmha::robot::parse_pose_text(text, "fuzz.pose", robot); });
}
