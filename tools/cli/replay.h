// `odolab replay`: an occupancy map from a real laser log (CARMEN), scans placed at the log's
// laser poses.
#ifndef ODOLAB_TOOLS_CLI_REPLAY_H_
#define ODOLAB_TOOLS_CLI_REPLAY_H_

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "tools/lab/cancel.h"

namespace odolab::tools {

struct ReplayOptions {
  std::string log;
  std::string out_dir;
  double resolution_m = 0.05;
  std::string preset = "default";  // default | lab
  // Readings beyond this are cut to it and treated as no-returns (GMapping's maxUrange): the
  // long tail of an 80 m laser adds little but noise indoors.
  double usable_range_m = 30.0;
  // Whether a no-return (a reading at the log's maximum range: 81.83 in the Intel log) clears the
  // cells up to the usable range. Off: such a reading cannot tell "nothing there" from "no
  // reading". Readings cut to the usable range always clear up to it.
  bool clear_no_returns = false;
  const CancelToken* cancel = nullptr;  // stops the replay before the next scan
};

// Writes DIR/map.pgm + map.yaml (map_server), map.png (the lab's colours) and summary.json with
// {"scans", "bounds_m": [xmin, ymin, xmax, ymax] (the extent of the occupied cells),
// "bounds_m_1_to_99_percent" (the same between the 1st and 99th percentiles, robust to a few
// stray hits through windows), "grid_bounds_m" (the whole grid), "hit_consistency",
// "hit_consistency_tol1", ...}: the fraction of beam end points that land on an occupied cell of
// the final map, exactly and within one cell. Returns the summary. Throws base::InputError on a
// bad log or option.
nlohmann::json RunReplay(const ReplayOptions& options, std::ostream& log);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_CLI_REPLAY_H_
