// libFuzzer target: robot descriptions (robot::parse_robot_description) against the
// test biped's URDF, loaded once.
#include "mrmha/robot/robot_description.h"
#include "mrmha/robot/robot_model.h"

#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const mrmha::robot::RobotModel model = mrmha::robot::load_urdf(MRMHA_ROBOTS_DIR "/test_biped.urdf");
  return mrmha::fuzz::parse_text(data, size, [](const std::string& text) {
    (void)mrmha::robot::parse_robot_description(text, MRMHA_ROBOTS_DIR "/fuzz.yaml", model);
  });
}
