// libFuzzer target: the JSON writers (a run's `config`, a scan) fed any names, overrides and
// readings. The contract: text that is UTF-8 is always written, and reads back the same; text
// that is not is what the readers refuse before any output is written (base::FindNonUtf8), and
// only then may the writer throw.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>

#include "mapper/base/input_file.h"
#include "sim/robot_spec.h"
#include "sim/world_spec.h"
#include "tests/fuzz/fuzz_input.h"
#include "tools/cli/run_config.h"
#include "tools/cli/scan_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(odolab::fuzz::AsText(data, size));
  // Pieces split on '|': world name, robot name, an override's key and value; the rest as floats.
  std::string piece[4];
  std::size_t at = 0;
  for (std::string& p : piece) {
    const std::size_t bar = std::min(text.find('|', at), text.size());
    p = text.substr(std::min(at, text.size()), bar - std::min(at, text.size()));
    at = bar + 1;
  }
  odolab::sim::WorldSpec world;
  world.name = piece[0];
  odolab::sim::RobotSpec robot;
  robot.name = piece[1];
  const std::vector<odolab::tools::Override> overrides{{piece[2], piece[3]}};
  bool utf8 = true;
  for (const std::string& p : piece) utf8 = utf8 && !odolab::base::FindNonUtf8(p);

  odolab::base::LaserScan scan;
  for (std::size_t i = std::min(at, text.size()); i + sizeof(float) <= text.size();
       i += sizeof(float)) {
    float r = 0;
    std::memcpy(&r, text.data() + i, sizeof r);
    scan.ranges_m.push_back(r);
  }
  try {
    const nlohmann::json config = odolab::tools::RunConfigJson(world, robot, overrides, 7, 0.005);
    const std::string dumped = config.dump(2);
    if (nlohmann::json::parse(dumped) != config) std::abort();  // written, but not read back
    if (config["world"]["name"] != world.name) std::abort();
  } catch (const nlohmann::json::type_error&) {
    if (utf8) std::abort();  // UTF-8 text must always be written
  }
  // A scan's readings: any float, NaN and infinities included, is written as a number or null.
  const nlohmann::json line = odolab::tools::ScanToJson(scan, {});
  const nlohmann::json back = nlohmann::json::parse(line.dump());
  if (back["ranges"].size() != scan.ranges_m.size()) std::abort();
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const bool finite = std::isfinite(scan.ranges_m[i]);
    if (finite != back["ranges"][i].is_number()) std::abort();
  }
  return 0;
}
