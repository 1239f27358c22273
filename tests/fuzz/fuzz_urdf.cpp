// libFuzzer: URDF text read into the robot model (urdfdom, then fewgrasp's checks).
#include "fewgrasp/robot/robot_model.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  fewgrasp::fuzz::expectOnlyInputErrors([&] {
    fewgrasp::robot::RobotModel::fromUrdfString(xml, "fuzz.urdf", fewgrasp::robot::ChainNames{"base", "tool0", "tcp"});
  });
  return 0;
}
