// libFuzzer target: drive scripts (worlds/scripts/*.yaml).
#include "tests/fuzz/fuzz_input.h"
#include "tools/lab/drive_script.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      odolab::fuzz::WriteInput(odolab::fuzz::AsText(data, size), "script.yaml");
  odolab::fuzz::ExpectOnlyInputErrors([&] { odolab::tools::LoadDriveScript(path); });
  return 0;
}
