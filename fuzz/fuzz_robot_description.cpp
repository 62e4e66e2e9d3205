// libFuzzer target: robot descriptions (robot::parse_robot_description) against the
// test biped's URDF, loaded once.
#include "mrmha/robot/robot_description.h"
#include "mrmha/robot/robot_model.h"

#include "fuzz_common.h"

namespace {
const mrmha::robot::RobotModel& biped() {
  static const mrmha::robot::RobotModel model = mrmha::robot::load_urdf(MRMHA_ROBOTS_DIR "/test_biped.urdf");
  return model;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = mrmha::fuzz::text_of(data, size);
  const auto& model = biped();
  mrmha::fuzz::expect_input_error_only(
      [&] { (void)mrmha::robot::parse_robot_description(text, MRMHA_ROBOTS_DIR "/fuzz.yaml", model); });
  return 0;
}
