// libFuzzer target: scenario files (worlds/scenarios/*.yaml), which also load the world, the
// robot and every `set` override they name.
#include "tests/fuzz/fuzz_input.h"
#include "tools/lab/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      odolab::fuzz::WriteInput(odolab::fuzz::AsText(data, size), "scenario.yaml");
  odolab::fuzz::ExpectOnlyInputErrors([&] { odolab::tools::LoadScenario(path); });
  return 0;
}
