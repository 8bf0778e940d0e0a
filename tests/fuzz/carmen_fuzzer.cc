// libFuzzer target: CARMEN laser logs (FLASER, RLASER, ROBOTLASER1, ODOM lines).
#include "mapper/carmen_log.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = odolab::fuzz::WriteInput(odolab::fuzz::AsText(data, size), "log.gfs");
  odolab::fuzz::ExpectOnlyInputErrors([&] { odolab::mapper::ReadCarmenLog(path); });
  return 0;
}
