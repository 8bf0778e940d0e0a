// libFuzzer target: `odolab replay` past the parser: the CARMEN log's scans sized into a grid
// (mapper/grid_plan.h: any poses, 1e20 m apart or not), inserted, scored and written with the
// summary's JSON. The map may need at most 64 MB here (the fuzzer's memory is bounded); a
// larger one must be refused as bad input before anything is allocated.
#include <sstream>

#include "tests/fuzz/fuzz_input.h"
#include "tools/cli/replay.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  odolab::tools::ReplayOptions options;
  options.log = odolab::fuzz::WriteInput(odolab::fuzz::AsText(data, size), "replay.log");
  options.out_dir = (odolab::fuzz::ScratchDir() / "replay").string();
  options.resolution_m = 0.1;
  options.max_grid_bytes = 64.0 * (1 << 20);
  // The first byte picks the options that change the path through the replay.
  if (size > 0) {
    options.poses = (data[0] & 1) ? "odometry" : "log";
    options.clear_no_returns = (data[0] & 2) != 0;
    options.laser = (data[0] & 4) ? "FLASER" : "auto";
  }
  std::ostringstream log;
  odolab::fuzz::ExpectOnlyInputErrors([&] { odolab::tools::RunReplay(options, log); });
  return 0;
}
