// libFuzzer target: pose files (robot::parse_pose_text) for the test biped, loaded once.
#include "mrmha/robot/pose_file.h"
#include "mrmha/robot/robot.h"

#include "fuzz_common.h"

namespace {
const mrmha::robot::Robot& biped() {
  static const mrmha::robot::Robot robot = mrmha::robot::load_robot(MRMHA_ROBOTS_DIR "/test_biped.yaml");
  return robot;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = mrmha::fuzz::text_of(data, size);
  const auto& robot = biped();
  mrmha::fuzz::expect_input_error_only([&] { (void)mrmha::robot::parse_pose_text(text, "fuzz.pose", robot); });
  return 0;
}
