// libFuzzer target: --set KEY=VALUE overrides, parsed and applied to the shipped world and robot.
#include "tests/fuzz/fuzz_input.h"
#include "tools/lab/run_setup.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(odolab::fuzz::AsText(data, size));
  odolab::fuzz::ExpectOnlyInputErrors([&] {
    const odolab::tools::Override o = odolab::tools::ParseOverride(text);
    odolab::tools::LoadRunSetup("turtlebot3_world", "waffle_pi", {o}, 1);
  });
  return 0;
}
