// libFuzzer target: world files (worlds/*.yaml), parsed and built into geometry.
#include "sim/world_geometry.h"
#include "sim/world_spec.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = odolab::fuzz::WriteInput(odolab::fuzz::AsText(data, size), "world.yaml");
  odolab::fuzz::ExpectOnlyInputErrors([&] {
    const odolab::sim::WorldSpec world = odolab::sim::LoadWorldSpec(path);
    odolab::sim::BuildWorldGeometry(world);
  });
  return 0;
}
