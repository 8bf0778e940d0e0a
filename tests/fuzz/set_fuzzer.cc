// libFuzzer target: --set KEY=VALUE overrides, parsed and applied to the shipped world and robot,
// then run: the model compiled and a simulator stepped for half a second of driving, so that a
// value the loader lets through but the physics cannot take is found (it must be bad input,
// never an exit-1 failure at the first step).
#include "sim/simulator.h"
#include "tests/fuzz/fuzz_input.h"
#include "tools/lab/run_setup.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(odolab::fuzz::AsText(data, size));
  odolab::fuzz::ExpectOnlyInputErrors([&] {
    const odolab::tools::Override o = odolab::tools::ParseOverride(text);
    const odolab::tools::RunSetup setup =
        odolab::tools::LoadRunSetup("turtlebot3_world", "waffle_pi", {o}, 1);
    odolab::sim::Simulator sim(setup.world, setup.robot, odolab::sim::SimOptions{}, setup.seed);
    for (int i = 0; i < 100; ++i) sim.Step({0.1, 0.2});
  });
  return 0;
}
