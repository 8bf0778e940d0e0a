// `odolab sweep`: an experiment's bias across a grid of parameters (tools/lab/sweep.h) written
// out, shardable across machines (`--shard K/N`, then `odolab sweep merge`). Shard K of N runs
// the items with w % N == K; every item draws from its own seed, so the union of the shards'
// trials.csv is exactly an unsharded run's, and merge computes the same summary.
#ifndef ODOLAB_TOOLS_CLI_SWEEP_H_
#define ODOLAB_TOOLS_CLI_SWEEP_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "tools/lab/cancel.h"
#include "tools/lab/run_setup.h"
#include "tools/lab/sweep.h"

namespace odolab::tools {

struct SweepOptions {
  std::string experiment;  // radius | separation | umbmark
  std::string world = "calibration_hall";
  std::string robot = "waffle_pi";
  std::vector<SweepAxis> axes;
  std::vector<Override> overrides;  // applied before each grid point's values
  int trials = 5;
  std::uint64_t seed = 1;
  int jobs = 0;
  int shard = 0;  // K of --shard K/N
  int shards = 1;
  std::string out_dir;
  bool progress = false;  // a progress bar on 'log'
  const CancelToken* cancel = nullptr;
};

// Checks the sweep as RunSweep does before its first trial (the flags, the grid's size, every
// grid point's world, robot and values); throws base::InputError naming the flag or file.
void CheckSweep(const SweepOptions& options);

// Runs this shard's work items; writes DIR/trials.csv and DIR/sweep.json, and, for a whole run
// (one shard), the summary: DIR/sweep.csv, DIR/sweep.md, DIR/sweep.png. Returns sweep.json,
// with (one shard) "points": sweep.csv's rows as objects ({"point", "values": {key: value},
// "trials", "failed", "mean_m", ...; null for an empty cell}).
nlohmann::json RunSweep(const SweepOptions& options, std::ostream& log);

// Joins the parts written by the shards of one sweep into 'out_dir' (trials.csv, sweep.json and
// the summary files), as if one run had written them. Throws base::InputError if the parts do
// not belong together or leave trials out. Returns sweep.json with "points", as RunSweep.
nlohmann::json MergeSweep(const std::vector<std::string>& part_dirs, const std::string& out_dir,
                          std::ostream& log);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_CLI_SWEEP_H_
