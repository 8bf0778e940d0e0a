// libFuzzer target: robot presets (worlds/robots/*.yaml).
#include "sim/robot_spec.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = odolab::fuzz::WriteInput(odolab::fuzz::AsText(data, size), "robot.yaml");
  odolab::fuzz::ExpectOnlyInputErrors([&] { odolab::sim::LoadRobotSpec(path); });
  return 0;
}
