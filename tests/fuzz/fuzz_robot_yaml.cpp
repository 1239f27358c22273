// libFuzzer: a robot YAML next to the shipped UR5 URDF (so `urdf: ur5.urdf` resolves).
#include "fewgrasp/robot/robot_config.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool urdf_copied = [] {
    std::filesystem::copy_file(fewgrasp::robot::RobotConfig::defaultUr5File().parent_path() / "ur5.urdf",
                               fewgrasp::fuzz::scratchDir() / "ur5.urdf", std::filesystem::copy_options::overwrite_existing);
    return true;
  }();
  (void)urdf_copied;
  const auto file = fewgrasp::fuzz::writeScratch("robot.yaml", data, size);
  fewgrasp::fuzz::expectOnlyInputErrors([&] { fewgrasp::robot::RobotConfig::load(file); });
  return 0;
}
